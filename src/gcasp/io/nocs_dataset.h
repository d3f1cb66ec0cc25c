// The NOCS dataset (Wang et al., CVPR 2019) in its own folder layout:
//   <root>/CAMERA/{train,val}/<scene>/<frame>_{color,depth,mask,coord}.png, _meta.txt
//   <root>/Real/{train,test}/<scene>/<frame>_...
//   <root>/camera_full_depths/{train,val}/<scene>/<frame>_composed.png
//   <root>/gts/{val,real_test}/results_<split>_<scene>_<frame>.json
// A frame is named by its path below the root without the suffix, e.g.
// "CAMERA/val/00000/0000" or "Real/train/scene_1/0000".
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/io/dataset.h"

namespace gcasp {

// One line of a _meta.txt: CAMERA "inst_id class_id synset model_id",
// REAL "inst_id class_id model_name". class_id 0 marks a distractor.
struct NocsMetaEntry {
  int instance_id = 0;
  int class_id = 0;
  // "synset/model_id" (CAMERA) or the model name (REAL).
  std::string model;
};

// Reads a meta file. Lines that cannot be parsed, and lines with a class id
// outside 0..6, are skipped with a message in `problems` naming the file and
// line. Throws std::runtime_error when the file cannot be read.
std::vector<NocsMetaEntry> ReadNocsMeta(const std::filesystem::path& path, std::vector<std::string>* problems);

// Depth in metres (CV_32FC1, 0 = invalid) from either encoding: 16-bit
// single channel millimetres (REAL, composed CAMERA depth), or CAMERA's
// 8-bit 3/4-channel encoding, millimetres = G * 256 + R (OpenCV's BGR
// order: channel 1 * 256 + channel 2), whose background value 32001 mm
// means "no surface" and becomes 0. Throws naming the file on other types
// or a size other than width x height.
cv::Mat ReadNocsDepth(const std::filesystem::path& path, int width, int height);

// Instance ids (CV_32SC1) from a mask PNG (channel 2 when it has several,
// as the NOCS code); 255 (background) becomes kNoInstance.
cv::Mat ReadNocsMask(const std::filesystem::path& path, int width, int height);

// NOCS coordinates (CV_32FC3, [0, 1]^3) from a coord PNG: BGR to RGB,
// /255, z -> 1 - z (the NOCS code's convention). Pixels without an object
// (all channels 0 in the file) become 0.
cv::Mat ReadNocsCoord(const std::filesystem::path& path, int width, int height);

// The writing side of the three encodings above: instance ids (CV_32SC1,
// kNoInstance = none; ids must be < 255) to a CV_8UC1 mask with 255 as
// background, and NOCS coordinates (CV_32FC3 in [0, 1]^3, 0 = none) to the
// coord PNG's CV_8UC3 BGR with z -> 1 - z (black where there is none).
cv::Mat EncodeNocsMask(const cv::Mat& instance_ids);
cv::Mat EncodeNocsCoord(const cv::Mat& nocs_coord);

// The annotation split of a frame: "<split>" for CAMERA frames,
// "real_<split>" for Real ones (the gts/ and obj_models/ folder names).
std::string NocsAnnotationSplit(const std::string& frame_name);
// <root>/gts/<annotation split>/results_<annotation split>_<scene>_<frame>.json
std::filesystem::path NocsGroundTruthPath(const std::filesystem::path& root, const std::string& frame_name);

// The ground truth of a frame from its gts/ JSON (NocsGroundTruthPath): one pose per entry, for the instance
// that "instance_ids" or "obj_list" names, or else (NOCS order) the annotated instances of `meta` present in
// `ids_in_mask`, by id; the model named by `frame`'s instance. Entries with an unknown class id or an invalid
// pose are dropped with a message in `problems` naming the file. Throws std::runtime_error naming the file
// when it cannot be read, is not JSON or is malformed (missing fields, lengths that differ, non-integer ids).
std::vector<ObjectPose> ReadNocsGroundTruth(const std::filesystem::path& gt_path,
                                            const std::vector<NocsMetaEntry>& meta, const std::set<int>& ids_in_mask,
                                            const RgbdFrame& frame, std::vector<std::string>* problems);

// The camera's pose in its scene folder's world (the inverse of the ground
// truth's camera_from_world, which gcasp's synthetic frames write), or
// nullopt when the file has none. Throws std::runtime_error naming the file
// when it is not a rigid 4x4.
std::optional<Sim3d> ReadNocsWorldFromCamera(const std::filesystem::path& gt_path);

// NocsReadOptions: dataset.h.
class NocsDataset : public Dataset {
 public:
  // Lists every frame below root/CAMERA and root/Real (sorted). Throws if the
  // root has neither.
  explicit NocsDataset(std::filesystem::path root, NocsReadOptions options = {});

  std::string Describe() const override;
  size_t NumFrames() const override { return frames_.size(); }
  const std::string& FrameName(size_t index) const override { return frames_.at(index); }
  FrameData ReadFrame(size_t index) const override;
  // Reads a frame by name (need not be listed).
  FrameData ReadFrame(const std::string& name) const;
  // Its colour, depth, mask, meta, coord and ground-truth files.
  std::string FrameFingerprint(size_t index) const override;

  // The intrinsics of a frame: CAMERA or REAL by the first path component.
  static Intrinsics IntrinsicsFor(const std::string& frame_name);
  // The ground-truth JSON path of a frame (may not exist).
  std::filesystem::path GroundTruthPath(const std::string& frame_name) const;

 private:
  std::filesystem::path root_;
  NocsReadOptions options_;
  std::vector<std::string> frames_;
};

}  // namespace gcasp
