#include "flag_names.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include "gcasp/core/interrupt.h"
#include "gcasp/core/logging.h"

namespace gcasp {

std::string WithFlagNames(std::string message, FlagNames names) {
  std::stable_sort(names.begin(), names.end(),
                   [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  for (const auto& [field, flag] : names) {
    for (size_t at = message.find(field); at != std::string::npos; at = message.find(field, at + flag.size())) {
      message.replace(at, field.size(), flag);
    }
  }
  return message;
}

std::function<int()> SayingFlagErrors(FlagNames names, std::function<int()> action) {
  return [names = std::move(names), action = std::move(action)]() -> int {
    try {
      return action();
    } catch (const std::invalid_argument& e) {
      LOG(ERROR) << WithFlagNames(e.what(), names);
      return kExitBadFlags;
    }
  };
}

namespace {

// write(2) of a literal: async-signal-safe, unlike the log.
void SayFromHandler(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

// Ends the process as the signal would have (status 128 + signal).
[[noreturn]] void DieOf(int signal_number) {
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
  _exit(128 + signal_number);
}

void StopBetweenFrames(int signal_number) {
  if (StopSignal() != 0) {
    SayFromHandler("\ngcasp: stopping now; what was written is complete, rerun the same command to resume\n");
    DieOf(signal_number);
  }
  RequestStop(signal_number);
  SayFromHandler("\ngcasp: stopping after the current frame (send the signal again to stop now)\n");
}

void SayAndDie(int signal_number) {
  SayFromHandler(signal_number == SIGINT ? "\ngcasp: interrupted (SIGINT); files written so far are complete\n"
                                         : "\ngcasp: terminated (SIGTERM); files written so far are complete\n");
  DieOf(signal_number);
}

}  // namespace

void SayWhenInterrupted() {
  std::signal(SIGINT, SayAndDie);
  std::signal(SIGTERM, SayAndDie);
}

void StopBetweenFramesOnSignals() {
  struct sigaction action {};
  action.sa_handler = StopBetweenFrames;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace gcasp
