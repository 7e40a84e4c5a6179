#include "hrlnav/core/progress.hpp"

#include <unistd.h>

namespace hrlnav {

ProgressLine::ProgressLine(std::string label, long total, std::string unit, std::FILE* out, double interval_s)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      out_(out),
      tty_(out != nullptr && ::isatty(::fileno(out)) != 0),
      interval_s_(interval_s >= 0 ? interval_s : (tty_ ? 0.5 : 10.0)),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::resume_from(long n) {
  const std::lock_guard lock(mutex_);
  done_ = done_before_ = n;
}

void ProgressLine::advance(long n) {
  const std::lock_guard lock(mutex_);
  done_ += n;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since >= interval_s_) {
    last_print_ = now;
    print(false);
  }
}

void ProgressLine::finish() {
  const std::lock_guard lock(mutex_);
  if (finished_ || out_ == nullptr) return;
  finished_ = true;
  // A plain log that already shows the final count gets no duplicate line; a
  // terminal still needs its newline.
  if (!tty_ && printed_ == done_) return;
  print(true);
}

void ProgressLine::print(bool final_line) {
  if (out_ == nullptr) return;
  printed_ = done_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_ - done_before_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  // A job that ends short of its total (interrupted) says so instead of "ETA 0 s".
  char tail[32] = "stopped";
  if (!final_line || done_ >= total_) std::snprintf(tail, sizeof tail, "ETA %.0f s", final_line ? 0.0 : eta);
  std::fprintf(out_, "%s[%s] %ld/%ld %s  %.2f %s/s  elapsed %.0f s  %s%s", tty_ ? "\r" : "", label_.c_str(), done_,
               total_, unit_.c_str(), rate, unit_.c_str(), elapsed, tail, tty_ && !final_line ? "   " : "\n");
  std::fflush(out_);
}

}  // namespace hrlnav
