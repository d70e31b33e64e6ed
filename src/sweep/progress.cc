/// @file sweep/progress.cc

#include "suspsim/sweep/progress.h"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

namespace suspsim::sweep {
namespace {

constexpr int kBarWidth = 30;
constexpr double kBarRedraw_s = 0.1;

std::string Clock(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto s = static_cast<long>(std::lround(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

}  // namespace

ProgressMeter::ProgressMeter(long total, long already, Style style, std::FILE* out,
                             double plain_period_s)
    : total_(total),
      already_(already),
      style_(style),
      out_(out),
      plain_period_s_(plain_period_s),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
  if (style_ == Style::kBar) Draw(false);
}

ProgressMeter::Style ProgressMeter::StyleFor(std::FILE* out, bool quiet) {
  if (quiet) return Style::kQuiet;
  return isatty(fileno(out)) != 0 ? Style::kBar : Style::kLines;
}

std::string ProgressMeter::Line() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const long left = total_ - done_;
  const double eta = rate > 0.0 ? static_cast<double>(left) / rate : -1.0;
  return fmt::format("{}/{} runs, {:.2f} runs/s, elapsed {}, ETA {}", already_ + done_,
                     already_ + total_, rate, Clock(elapsed), left == 0 ? "0:00" : Clock(eta));
}

void ProgressMeter::Draw(bool final) {
  if (style_ == Style::kQuiet) return;
  if (style_ == Style::kBar) {
    const double fraction =
        total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
    const int filled = static_cast<int>(fraction * kBarWidth);
    fmt::print(out_, "\r[{}{}] {:3.0f}% {}\x1b[K{}",
               std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(kBarWidth - filled), '.'), 100.0 * fraction,
               Line(), final ? "\n" : "");
  } else {
    fmt::print(out_, "suspsim sweep: {}\n", Line());
  }
  std::fflush(out_);
  last_draw_ = std::chrono::steady_clock::now();
}

void ProgressMeter::Advance() {
  ++done_;
  if (style_ == Style::kQuiet || done_ == total_) return;  // Finish draws the last one
  const double since =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_draw_).count();
  if (since >= (style_ == Style::kBar ? kBarRedraw_s : plain_period_s_)) Draw(false);
}

void ProgressMeter::Finish() { Draw(true); }

}  // namespace suspsim::sweep
