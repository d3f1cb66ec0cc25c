// Datasets of RGB-D frames: the NOCS layout and the generic capture folder
// behind one interface, so that every command runs on either.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "gcasp/core/frame.h"
#include "gcasp/core/sim3.h"

namespace gcasp {

// One frame as read, with whatever annotation the dataset has.
struct FrameData {
  RgbdFrame frame;
  // CV_32FC3 NOCS coordinate map, object coordinates + 0.5 in [0, 1]^3
  // (x, y, z order), 0 outside objects; empty when the dataset has none.
  cv::Mat nocs_coord;
  // CV_32SC1 instance ids of the imperfect masks (dilated, box-cropped: as a
  // detector's; gcasp's synthetic frames), empty when the dataset has none.
  cv::Mat imperfect_instance_ids;
  // Ground-truth objects (pose, size), empty when the dataset has none.
  std::vector<ObjectPose> ground_truth;
  // Problems with single instances that were dropped while the rest of the
  // frame was kept; each names the file and the problem.
  std::vector<std::string> problems;
  // Where the instance masks came from: "given" (the dataset's own),
  // "detections" (a detector's results) or "found" (detect/find_instances.h).
  std::string mask_source = "given";
  // Where the camera stood (rigid, metres) in the capture's world frame,
  // when the dataset says: capture.json's world_from_camera, or gcasp's
  // synthetic ground truth (camera_from_world). Frames of one capture or
  // scene folder share the world; nullopt when not known.
  std::optional<Sim3d> world_from_camera;
};

// What a NOCS-layout dataset reads besides colour, depth, masks and meta.
struct NocsReadOptions {
  // Use camera_full_depths/<split>/<scene>/<frame>_composed.png (CAMERA
  // frames composed with a real background) instead of _depth.png.
  bool use_composed_depth = false;
  // Also read _coord.png when present.
  bool read_coord = true;
  // Also read _mask_imperfect.png (gcasp's synthetic frames) when present.
  bool read_imperfect_mask = true;
};

class Dataset {
 public:
  virtual ~Dataset() = default;
  // "NOCS" or "capture", and the root folder.
  virtual std::string Describe() const = 0;
  virtual size_t NumFrames() const = 0;
  virtual const std::string& FrameName(size_t index) const = 0;
  // Reads one frame. Throws std::runtime_error naming the file and the
  // problem when the frame as a whole cannot be read; the caller can go on
  // with the next frame.
  virtual FrameData ReadFrame(size_t index) const = 0;
  // What the frame is made from, as text that changes when its input does:
  // the SHA-256 of each file it reads (with the file's name) and the
  // settings of the frame in the dataset's index. A file that cannot be
  // read shows as such (ReadFrame then says why). Reads every file once.
  virtual std::string FrameFingerprint(size_t index) const = 0;
};

// "<file name> <SHA-256 of its bytes>" for each file, one per line, or
// "<file name> missing" where it cannot be read.
std::string FilesFingerprint(const std::vector<std::filesystem::path>& files);

// Opens a folder: a capture folder (has capture.json) or a NOCS-layout root
// (has CAMERA/ or Real/ with *_meta.txt frames). Throws std::runtime_error
// naming the folder when it is neither. `nocs` says what a NOCS-layout
// dataset reads besides the frames.
std::unique_ptr<Dataset> OpenDataset(const std::filesystem::path& root, const NocsReadOptions& nocs = {});

}  // namespace gcasp
