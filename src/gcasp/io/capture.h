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
//        "intrinsics": {...},        // optional per-frame override
//        "world_from_camera": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]
//                                    // optional: the camera's pose in the
//                                    // capture's world (4x4 rows, rigid,
//                                    // metres), for gcasp reconstruct --fuse
//       }]
//   }
// Unknown keys are warned about with the nearest known one (a typo such as
// "depth_scale" would otherwise silently take the default). A frame's name
// must be a non-empty text; it becomes its output folder by
// FrameOutputPath (core/output_path.h). Intrinsics must fit the image: the
// principal point inside it, a field of view between about 6 and 160
// degrees, fx and fy within a factor of 2 of each other.
// Categories are the NOCS class names (bottle, bowl, camera, can, laptop, mug).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core/mat.hpp>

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
  // Throws std::runtime_error naming capture.json and the entry for a frame
  // whose entry is wrong (an instance id listed twice), and naming the key
  // to fix for depth whose median is outside kPlausibleDepthM (wrong
  // depth_scale_m).
  FrameData ReadFrame(size_t index) const override;
  // The frame's files and its entry in capture.json with the settings it
  // uses (depth_scale_m, mask_background, intrinsics).
  std::string FrameFingerprint(size_t index) const override;

  // Unknown keys of capture.json, each with the nearest known one; they are
  // also logged as warnings.
  const std::vector<std::string>& warnings() const { return warnings_; }

  static constexpr const char* kIndexFile = "capture.json";
  // The median depth of a frame, in metres, that an RGB-D sensor can give;
  // outside it the depth units are wrong.
  static constexpr double kPlausibleDepthM[2] = {0.05, 20.0};

 private:
  struct FrameEntry {
    std::string name;
    Intrinsics intrinsics;
    std::filesystem::path color, depth, mask;
    std::optional<Sim3d> world_from_camera;
    // (id, category name) as written; names are checked when the frame is read
    // so that one bad instance does not take the frame down.
    std::vector<std::pair<int, std::string>> instances;
    // What is wrong with the entry as a whole (ReadFrame throws it), or empty.
    std::string error;
    // The entry as written, for the fingerprint.
    std::string json;
  };
  FrameEntry ParseFrame(const nlohmann::json& frame, size_t index, const std::optional<Intrinsics>& default_intrinsics);
  void CheckDepthUnits(const FrameEntry& entry, const cv::Mat& depth_m) const;

  std::filesystem::path root_;
  double depth_scale_m_ = 0.001;
  int mask_background_ = 0;
  std::vector<FrameEntry> frames_;
  std::vector<std::string> warnings_;
};

}  // namespace gcasp
