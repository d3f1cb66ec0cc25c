// Instance masks from a detector: COCO-format instance segmentation results,
// as detectron2 and mmdetection write them, put in place of a dataset's own
// masks (DetectionDataset), so that frames without annotations can be
// reconstructed.
//
// The file is either the results list
//   [{"image_id": 3, "category_id": 44, "score": 0.97,
//     "segmentation": {"size": [480, 640], "counts": "..."}}, ...]
// or an object with "annotations" (that list), and optionally "images"
// ([{"id": 3, "file_name": "0003_color.png"}, ...]) and "categories"
// ([{"id": 44, "name": "bottle"}, ...]). "segmentation" is RLE (compressed
// string or uncompressed list counts, column-major as in pycocotools) or
// polygons ([[x1, y1, x2, y2, ...], ...]).
//
// A detection belongs to a frame when its image's file name (its
// "file_name", or that of its image_id in "images") without extension and
// without a "_color" suffix equals the frame's name or, for a frame name
// without folders, its last component; or, without a file name, when its
// image_id equals the frame's name (as text or as a number: "0003" = 3).
// Its category is its category name ("category_name", or the name of its
// category_id in "categories", or the category_id itself as text), mapped by
// the category map when it has an entry; detections whose category is then
// not a NOCS class are left out (and counted).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "gcasp/core/category.h"
#include "gcasp/io/dataset.h"

namespace gcasp {

struct DetectionOptions {
  // The detector's results file.
  std::filesystem::path path;
  // Detector category (name or id as text) -> NOCS class name; empty: the
  // detector's names are taken as they are.
  std::map<std::string, std::string> category_map;
  // Detections scoring below this are left out; in [0, 1].
  double min_score = 0.5;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// One detection as read (its mask decoded when applied to a frame).
struct Detection {
  std::string image_key;  // file name stem or image id as text
  bool key_is_id = false;
  Category category = Category::kBottle;
  double score = 1.0;
  int width = 0, height = 0;  // of an RLE mask; 0 for polygons
  std::vector<uint32_t> rle_counts;
  std::vector<std::vector<double>> polygons;
};

// Decodes a COCO compressed RLE string into run lengths. Throws
// std::invalid_argument for a malformed string.
std::vector<uint32_t> DecodeCocoRleString(const std::string& counts);

// The detection's mask (CV_8UC1, 255 inside) at width x height. Throws
// std::invalid_argument when an RLE mask's size differs or its runs do not
// cover it exactly.
cv::Mat DetectionMask(const Detection& detection, int width, int height);

// A detection left out of the file because it is malformed (a polygon of
// two points, a score outside [0, 1], a bad RLE string, ...).
struct DroppedDetection {
  std::string image_key;  // as Detection's, empty when it could not be read
  bool key_is_id = false;
  std::string reason;  // "<file>: detection <i>: <problem>"
};

class Detections {
 public:
  // Reads and checks the file. Throws std::runtime_error naming the file when
  // it is not a detections file at all (not JSON, neither a list nor an
  // object with "annotations"); a malformed detection is dropped with its
  // reason (dropped(); its frame's problems say it too), so that one bad
  // entry does not take the others down. Unknown keys are warned about with
  // the nearest known one.
  static Detections Load(const DetectionOptions& options);

  // The detections of frame `frame_name` (above: how they are matched).
  std::vector<const Detection*> ForFrame(const std::string& frame_name) const;
  // Replaces the frame's masks and instances by its detections: ids 1, 2,
  // ... by decreasing score, a pixel of several masks to the highest score;
  // the imperfect masks are dropped. A frame without detections gets none
  // (and a problem saying so).
  void ApplyTo(FrameData& data) const;

  size_t size() const { return detections_.size(); }
  // Detections left out: below min_score, or of a category that is not a
  // NOCS class (by detector category).
  int num_below_score() const { return below_score_; }
  const std::map<std::string, int>& skipped_categories() const { return skipped_categories_; }
  const std::vector<DroppedDetection>& dropped() const { return dropped_; }
  // Unknown keys, each once with how often it occurs and the nearest known key.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The detector's categories left out as not NOCS classes, with how to map
  // them ("cup x3, 41 x1 (not NOCS classes; map them with --category-map
  // FROM=CLASS)"); empty when none were.
  std::string SkippedCategoriesHint() const;
  // The frame's detections (categories, scores and masks) as text for its
  // fingerprint (dataset.h).
  std::string FrameFingerprint(const std::string& frame_name) const;

 private:
  std::filesystem::path path_;
  std::vector<Detection> detections_;
  std::vector<DroppedDetection> dropped_;
  std::vector<std::string> warnings_;
  int below_score_ = 0;
  std::map<std::string, int> skipped_categories_;
};

// A dataset whose masks come from a detector's results.
class DetectionDataset : public Dataset {
 public:
  DetectionDataset(std::unique_ptr<Dataset> base, Detections detections);
  std::string Describe() const override;
  size_t NumFrames() const override { return base_->NumFrames(); }
  const std::string& FrameName(size_t index) const override { return base_->FrameName(index); }
  FrameData ReadFrame(size_t index) const override;
  std::string FrameFingerprint(size_t index) const override;
  const Detections& detections() const { return detections_; }

 private:
  std::unique_ptr<Dataset> base_;
  Detections detections_;
};

}  // namespace gcasp
