#pragma once
// A progress line for long jobs: done/total, rate and ETA, redrawn in place on a
// terminal (at most twice a second) and printed as plain lines otherwise.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace hrlnav {

class ProgressLine {
 public:
  /// Redraws at most every `interval_s` seconds (default: 0.5 on a terminal, 10 in a log).
  ProgressLine(std::string label, long total, std::string unit, std::FILE* out = stderr, double interval_s = -1);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Counts `n` items finished before this job started (a resumed run): they show
  /// in done/total but not in the rate and ETA. Call before the first advance.
  void resume_from(long n);
  /// Adds `n` finished items (thread-safe).
  void advance(long n = 1);
  /// Prints the final line.
  void finish();

 private:
  void print(bool final_line);

  std::string label_;
  long total_;
  std::string unit_;
  std::FILE* out_;
  bool tty_;
  double interval_s_;
  long done_ = 0;
  long done_before_ = 0;  ///< from resume_from()
  long printed_ = -1;     ///< done_ at the last print
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::mutex mutex_;
};

}  // namespace hrlnav
