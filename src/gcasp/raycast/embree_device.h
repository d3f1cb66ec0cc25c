// The process's Embree device, shared by the raycast module's structures
// (internal to src/gcasp/raycast: nothing outside it includes Embree).
#pragma once

#include <embree3/rtcore.h>

namespace gcasp {

// Created on first use; thread-safe (scenes and BVHs may share it).
RTCDevice EmbreeDevice();

}  // namespace gcasp
