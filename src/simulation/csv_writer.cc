#include "suspsim/simulation/csv_writer.h"

#include <array>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

#include "format_g10.h"

namespace suspsim {

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  tmp_ = path_;
  tmp_ += fmt::format(".tmp{}", static_cast<long>(::getpid()));
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (file_ == nullptr) {
    throw OutputError(fmt::format("{}: cannot open for writing", tmp_.string()));
  }
}

AtomicFile::~AtomicFile() { Abandon(); }

void AtomicFile::Abandon() noexcept {
  if (file_ == nullptr) return;
  std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::Write(std::string_view bytes) {
  if (file_ == nullptr) throw std::logic_error("AtomicFile: write after commit");
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    Abandon();
    throw OutputError(fmt::format("{}: write failed", tmp_.string()));
  }
}

void AtomicFile::Commit() {
  if (file_ == nullptr) throw std::logic_error("AtomicFile: committed twice");
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  std::error_code ec;
  if (!flushed || !closed) {
    std::filesystem::remove(tmp_, ec);
    throw OutputError(fmt::format("{}: write failed", tmp_.string()));
  }
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    throw OutputError(fmt::format("{}: cannot rename into place", path_.string()));
  }
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  file.Write(content);
  file.Commit();
}

namespace detail {

// AppendG10 writes what std::to_chars with a precision of 10 writes, so printf's %.10g (and
// fmt's "{:.10g}") byte for byte, about 4.5 times as fast (format_g10.h proves its rounding and
// hands the undecidable near-ties to std::to_chars)
char* WriteCsvNumber(char* out, double value) noexcept { return AppendG10(out, value); }

void AppendCsvNumber(std::string& out, double value) {
  std::array<char, kCsvNumberRoom> digits;  // "-1.234567891e-308" is 17; scratch up to 24
  const char* end = WriteCsvNumber(digits.data(), value);
  out.append(digits.data(), static_cast<std::size_t>(end - digits.data()));
}

}  // namespace detail
}  // namespace suspsim
