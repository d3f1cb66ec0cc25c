#include "gcasp/core/interrupt.h"

#include <atomic>

namespace gcasp {
namespace {
// Lock-free, so that a signal handler may store to it.
std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);
}  // namespace

void RequestStop(int signal_number) { stop_signal.store(signal_number, std::memory_order_relaxed); }

int StopSignal() { return stop_signal.load(std::memory_order_relaxed); }

void ClearStopRequest() { stop_signal.store(0, std::memory_order_relaxed); }

}  // namespace gcasp
