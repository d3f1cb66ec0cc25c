// Progress of long work: a bar redrawn in place when stderr is a terminal,
// else a log line every `log_interval_s` seconds (and at the end).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace gcasp {

class Progress {
 public:
  Progress(std::string label, size_t total, double log_interval_s = 10.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Marks `n` more items done; `status` is shown after the counts.
  void Advance(size_t n = 1, const std::string& status = "");
  size_t done() const { return done_; }

 private:
  void Draw(bool final);

  std::string label_;
  size_t total_;
  size_t done_ = 0;
  double log_interval_s_;
  bool terminal_;
  bool finished_ = false;
  std::string status_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace gcasp
