#include "gcasp/core/logging.h"

#include <unistd.h>

namespace gcasp {

void InitLogging(const char* argv0, int verbosity) {
  static bool initialised = false;
  FLAGS_logtostderr = true;
  // Colours only on a terminal: a log file or pipe would get the escape codes.
  FLAGS_colorlogtostderr = ::isatty(STDERR_FILENO) == 1;
  FLAGS_v = verbosity;
  if (!initialised) {
    google::InitGoogleLogging(argv0);
    initialised = true;
  }
}

}  // namespace gcasp
