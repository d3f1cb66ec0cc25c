#include "gcasp/core/logging.h"

namespace gcasp {

void InitLogging(const char* argv0, int verbosity) {
  static bool initialised = false;
  FLAGS_logtostderr = true;
  FLAGS_colorlogtostderr = true;
  FLAGS_v = verbosity;
  if (!initialised) {
    google::InitGoogleLogging(argv0);
    initialised = true;
  }
}

}  // namespace gcasp
