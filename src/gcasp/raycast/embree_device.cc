#include "gcasp/raycast/embree_device.h"

#include "gcasp/core/logging.h"

namespace gcasp {

RTCDevice EmbreeDevice() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    CHECK(d != nullptr) << "Embree: rtcNewDevice failed (error " << rtcGetDeviceError(nullptr) << ")";
    return d;
  }();
  return device;
}

}  // namespace gcasp
