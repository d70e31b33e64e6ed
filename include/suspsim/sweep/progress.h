#pragma once
/// @file sweep/progress.h
/// Progress of a study on stderr: on a terminal a bar redrawn in place with the rate and the
/// ETA; otherwise a plain line every `plain_period_s` and at the end; nothing when quiet.

#include <chrono>
#include <cstdio>
#include <string>

namespace suspsim::sweep {

class ProgressMeter {
 public:
  enum class Style { kBar, kLines, kQuiet };
  /// `total` runs to do in this session; `already` done before it (resume), shown in the count.
  ProgressMeter(long total, long already, Style style, std::FILE* out = stderr,
                double plain_period_s = 5.0);
  /// kBar when `out` is a terminal, else kLines; kQuiet when `quiet`.
  static Style StyleFor(std::FILE* out, bool quiet);
  /// One more run done.
  void Advance();
  /// The last line (and a newline after a bar).
  void Finish();
  /// "12/100 runs, 3.4 runs/s, ETA 0:26" (for tests).
  std::string Line() const;

 private:
  void Draw(bool final);
  long total_, already_, done_{0};
  Style style_;
  std::FILE* out_;
  double plain_period_s_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace suspsim::sweep
