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
/// The same number written at `out`, which must have room for kCsvNumberRoom characters
/// (scratch may be written past the returned end, within that room); returns its end.
inline constexpr std::size_t kCsvNumberRoom = 32;
char* WriteCsvNumber(char* out, double value) noexcept;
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
      : file_(std::move(path)), columns_(std::move(columns)) {}

  void Begin(const StreamInfo& info) {
    columns_.Begin(info);
    std::string header;
    std::size_t num_columns = 0;
    columns_.Visit(Sample{}, [&](std::string_view name, double) {
      if (num_columns > 0) header.push_back(',');
      header.append(name);
      ++num_columns;
    });
    header.push_back('\n');
    // Rows are written straight into the buffer: room for the longest one after kFlushBytes.
    const std::size_t row_room = num_columns * (detail::kCsvNumberRoom + 1) + 1;
    buffer_.assign(kFlushBytes + row_room + header.size(), '\0');
    header.copy(buffer_.data(), header.size());
    used_ = header.size();
  }

  void Consume(const Sample& s) {
    if (buffer_.empty()) throw std::logic_error("CsvWriter: a sample before Begin");
    char* const row = buffer_.data() + used_;
    char* p = row;
    columns_.Visit(s, [&p](std::string_view, double value) {
      p = detail::WriteCsvNumber(p, value);
      *p++ = ',';
    });
    if (p == row) return;  // no column
    p[-1] = '\n';
    used_ += static_cast<std::size_t>(p - row);
    if (used_ >= kFlushBytes) Flush();
  }

  /// Writes what is buffered and renames the file into place.
  void Commit() {
    Flush();
    file_.Commit();
  }

 private:
  static constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  void Flush() {
    file_.Write(std::string_view(buffer_.data(), used_));
    used_ = 0;
  }

  AtomicFile file_;
  Columns columns_;
  std::vector<char> buffer_;  ///< sized in Begin
  std::size_t used_{0};
};

}  // namespace suspsim
