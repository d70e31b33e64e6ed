#pragma once
/// @file csv_writer.h
/// Files written so that a failure never leaves a half-written one behind, and a CSV writer
/// that streams samples into such a file (a SampleConsumer of blocks.h) for any sample type:
/// memory does not grow with the horizon.

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "suspsim/base/blocks.h"

namespace suspsim {

/// A file could not be written (the CLI's exit code 4).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file written under a temporary name in its folder (PATH.tmpPID) and renamed onto PATH by
/// Commit(); destroyed without Commit (an error, an exception), it removes the temporary.
/// Throws OutputError naming the file when it cannot be opened, written or renamed.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(std::string_view bytes);
  /// Flushes, closes and renames the temporary onto the path.
  void Commit();
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  void Abandon() noexcept;
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::FILE* file_{nullptr};
};

/// Writes `content` to `path` through an AtomicFile.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

namespace detail {
/// Appends `value` as the CSV writers format numbers: printf's (and fmt's) "%.10g", ten
/// significant digits (the precision of every number suspsim writes to a trajectory file).
void AppendCsvNumber(std::string& out, double value);
}  // namespace detail

/// Streams samples as CSV rows: a header of column names, then one row per sample, numbers
/// with ten significant digits, through a buffer of about 1 MB into an AtomicFile. `Columns`
/// is the one declaration of a sample type's columns: an object with
///   void Begin(const StreamInfo&)                 (told the run's signal names, if it logs any)
///   template <class V> void Visit(const Sample&, V&& v) const
/// that calls v(name, value) once per column, in column order; the header is the names of a
/// visit of a default-constructed sample. Commit() after the run puts the file in place.
template <class Sample, class Columns>
class CsvWriter {
 public:
  CsvWriter(std::filesystem::path path, Columns columns)
      : file_(std::move(path)), columns_(std::move(columns)) {
    buffer_.reserve(kFlushBytes + 4096);
  }

  void Begin(const StreamInfo& info) {
    columns_.Begin(info);
    bool first = true;
    columns_.Visit(Sample{}, [&](std::string_view name, double) {
      if (!first) buffer_.push_back(',');
      buffer_.append(name);
      first = false;
    });
    buffer_.push_back('\n');
  }

  void Consume(const Sample& s) {
    bool first = true;
    columns_.Visit(s, [&](std::string_view, double value) {
      if (!first) buffer_.push_back(',');
      detail::AppendCsvNumber(buffer_, value);
      first = false;
    });
    buffer_.push_back('\n');
    if (buffer_.size() >= kFlushBytes) Flush();
  }

  /// Writes what is buffered and renames the file into place.
  void Commit() {
    Flush();
    file_.Commit();
  }

 private:
  static constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  void Flush() {
    file_.Write(buffer_);
    buffer_.clear();
  }

  AtomicFile file_;
  Columns columns_;
  std::string buffer_;
};

}  // namespace suspsim
