// The one logging front end: glog. Use LOG(INFO|WARNING|ERROR) for messages
// and CHECK*() for broken invariants (they abort). Bad input throws instead.
#pragma once

#include <glog/logging.h>

namespace gcasp {

// Initialises glog to log to stderr. Call once from main().
// verbosity: 0 = INFO and above, 1 = also VLOG(1), ...
void InitLogging(const char* argv0, int verbosity = 0);

}  // namespace gcasp
