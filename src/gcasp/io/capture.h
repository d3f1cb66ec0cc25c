// A generic capture folder for users' own RGB-D data. Layout:
//   <root>/capture.json
//   <root>/<paths named in capture.json> (colour, depth and mask images)
// capture.json:
//   {
//     "intrinsics": {"width": 640, "height": 480,
//                    "fx": 591.0, "fy": 590.2, "cx": 322.5, "cy": 244.1},
//     "depth_scale_m": 0.001,        // metres per depth unit (uint16 PNG)
//     "mask_background": 0,          // mask value of "no instance"
//     "frames": [
//       {"name": "0000",
//        "color": "color/0000.png",  // 8-bit RGB/BGR PNG or JPEG; optional
//        "depth": "depth/0000.png",  // 16-bit single channel; 0 = invalid
//        "mask": "mask/0000.png",    // 8- or 16-bit single channel ids;
//                                    // optional (masks from a detector:
//                                    // detections.h)
//        "instances": [{"id": 1, "category": "mug"},
//                      {"id": 2, "category": "bowl"}],
//        "intrinsics": {...}         // optional per-frame override
//       }]
//   }
// Categories are the NOCS class names (bottle, bowl, camera, can, laptop, mug).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gcasp/core/camera.h"
#include "gcasp/io/dataset.h"

namespace gcasp {

class CaptureDataset : public Dataset {
 public:
  // Reads and checks capture.json (throws std::runtime_error naming the file
  // and field). Images are read per frame.
  explicit CaptureDataset(std::filesystem::path root);

  std::string Describe() const override;
  size_t NumFrames() const override { return frames_.size(); }
  const std::string& FrameName(size_t index) const override { return frames_.at(index).name; }
  FrameData ReadFrame(size_t index) const override;

  static constexpr const char* kIndexFile = "capture.json";

 private:
  struct FrameEntry {
    std::string name;
    Intrinsics intrinsics;
    std::filesystem::path color, depth, mask;
    // (id, category name) as written; names are checked when the frame is read
    // so that one bad instance does not take the frame down.
    std::vector<std::pair<int, std::string>> instances;
  };
  std::filesystem::path root_;
  double depth_scale_m_ = 0.001;
  int mask_background_ = 0;
  std::vector<FrameEntry> frames_;
};

}  // namespace gcasp
