#include "gcasp/core/progress.h"

#include <unistd.h>

#include <cstdio>

#include "gcasp/core/logging.h"

namespace gcasp {

Progress::Progress(std::string label, size_t total, double log_interval_s)
    : label_(std::move(label)),
      total_(total),
      log_interval_s_(log_interval_s),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (!finished_) Draw(true);
}

void Progress::Advance(size_t n, const std::string& status) {
  done_ += n;
  status_ = status;
  const auto now = std::chrono::steady_clock::now();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  const bool complete = done_ >= total_;
  if (complete) {
    Draw(true);
  } else if (terminal_ ? since_draw > 0.1 : since_draw > log_interval_s_) {
    Draw(false);
  }
}

void Progress::Draw(bool final) {
  last_draw_ = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(last_draw_ - start_).count();
  const double fraction = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
  const double eta = done_ > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(filled, '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r%s [%s] %zu/%zu %.0fs eta %.0fs %s\033[K", label_.c_str(), bar.c_str(), done_, total_,
                 elapsed, eta, status_.c_str());
    if (final) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  } else {
    LOG(INFO) << label_ << ": " << done_ << "/" << total_ << " (" << elapsed << " s elapsed, eta " << eta << " s) "
              << status_;
  }
  if (final) finished_ = true;
}

}  // namespace gcasp
