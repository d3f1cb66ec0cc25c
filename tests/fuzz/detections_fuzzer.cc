// A detector's COCO results file (io/detections.h): loaded, then applied to a 32x24 frame named "0000" (the
// masks of the detections that match it decoded and painted).
#include <cstdint>
#include <opencv2/core.hpp>

#include "fuzz_util.h"
#include "gcasp/io/detections.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = gcasp::fuzz::ScratchDir() / "detections.json";
  gcasp::fuzz::WriteFile(path, gcasp::fuzz::AsText(data, size));
  gcasp::DetectionOptions options;
  options.path = path;
  options.category_map = {{"44", "bottle"}, {"cup", "mug"}};
  options.min_score = 0.3;
  try {
    const gcasp::Detections detections = gcasp::Detections::Load(options);
    gcasp::FrameData frame;
    frame.frame.name = "0000";
    frame.frame.intrinsics = {.width = 32, .height = 24, .fx = 30, .fy = 30, .cx = 16, .cy = 12};
    detections.ApplyTo(frame);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, path);
  }
  return 0;
}
