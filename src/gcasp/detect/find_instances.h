// The instances of a frame without masks (`--instances found`): the object
// candidates of instance_candidates.h, each named by the object classifier;
// the candidates it names one of the six categories with enough probability
// become the frame's instances, in place of masks, for the same per-frame
// pipeline as given masks. The others are kept with the reason. Two
// neighbouring candidates, at most one of them taken or both taken as the
// same category, are joined where the classifier takes their union with
// more probability than either part (an object the candidates parted: a
// laptop's lid and base at the hinge). Objects of other colours touching
// where the depth runs on (a mug against a box) are parted by a second
// segmentation with colour edges, kept where the classifier takes more
// objects in it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gcasp/detect/classifier_examples.h"
#include "gcasp/detect/instance_candidates.h"
#include "gcasp/detect/object_classifier.h"
#include "gcasp/io/dataset.h"

namespace gcasp {

struct FindInstancesOptions {
  CandidateOptions candidates;
  // A candidate becomes an instance when its most probable class is a
  // category with at least this probability; in [0, 1].
  double min_score = 0.35;
  // Join neighbouring candidates by the classifier (above), where they lie
  // within two pixels of each other, at depths at most max_join_gap_m
  // apart, along at least min_join_border_px pixels; >= 1, > 0.
  bool join_by_class = true;
  int min_join_border_px = 20;
  double max_join_gap_m = 0.1;
  // The frame is segmented a second time with colour edges of this
  // strength (CandidateOptions::colour_edge; candidates.colour_edge is
  // for the first), and in each candidate of the first the segmentation
  // whose candidates the classifier takes more of is kept: objects of other
  // colours touching come apart, an object's parts of other colours (a
  // camera's lens) stay together; 0: one segmentation only; >= 0.
  double colour_split_edge = 12.0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct FoundInstance {
  // The instance's id in FoundInstances::ids and its candidate.
  Candidate candidate;
  Category category = Category::kBottle;
  // The category's calibrated probability.
  double score = 0.0;
  ClassScores scores;
};

struct ClassifiedCandidate {
  RejectedCandidate candidate;
  // Empty for a candidate rejected before the classifier.
  std::optional<ClassScores> scores;
};

struct FoundInstances {
  std::optional<SupportPlane> plane;
  std::string plane_reason;
  // CV_32SC1: the instance id of each pixel of an accepted candidate, else kNoInstance.
  cv::Mat ids;
  std::vector<FoundInstance> instances;
  // Rejected by size, extent or border, or by the classifier, with the reason.
  std::vector<ClassifiedCandidate> rejected;
  double candidates_ms = 0.0, classify_ms = 0.0;
};

// The instances of the frame's candidates (FindCandidates' result): the
// second half of FindInstances. Throws std::invalid_argument for bad options.
FoundInstances ClassifyCandidates(const RgbdFrame& frame, const CandidateSegmentation& candidates,
                                  const ObjectClassifier& classifier, const FindInstancesOptions& options);

// The instances of the frame's candidates (pair.plain) and, where the pair
// has them, of its candidates split at colour edges too: in each plain
// candidate the answer with more instances. Throws std::invalid_argument
// for bad options.
FoundInstances ClassifyCandidatePair(const RgbdFrame& frame, const CandidatePair& pair,
                                     const ObjectClassifier& classifier, const FindInstancesOptions& options);
// Throws std::invalid_argument for bad options or a frame that fails Check().
FoundInstances FindInstances(const RgbdFrame& frame, const ObjectClassifier& classifier,
                             const FindInstancesOptions& options);

// The frame's instance masks and instances replaced by the found ones, its
// mask_source "found" (the ground truth, where the data has it, is kept;
// imperfect masks dropped).
void UseFoundInstances(const FoundInstances& found, FrameData& data);

// What each found instance covers in `frame`'s masks (by index into
// found.instances), matched as MatchCandidates matches candidates.
std::vector<CandidateMatch> MatchFoundInstances(const FoundInstances& found, const RgbdFrame& frame, double min_iou);

// Every candidate as an instance named by the object of `frame`'s masks it
// covers at min_iou (a bottle where it covers none): the candidates alone,
// for measuring them.
FoundInstances NameCandidatesByTruth(const RgbdFrame& frame, const CandidateOptions& options, double min_iou);

// How well instances are found in frames with ground-truth masks.
struct InstanceFindingOptions {
  FindInstancesOptions find;
  // Objects with at least this many visible pixels count for recall; >= 1.
  int min_visible_pixels = 400;
  // A found instance covers a true one at this mask IoU (as classifier_examples.h); in (0, 1].
  double min_iou = 0.5;
  int max_frames = 0;
  void Check() const;
};

// Why an object was missed, judged by the frame's candidates before the
// classifier: none holds most of the object's pixels (too low above the
// plane, or rejected for size, extent or border); one holds most of it but
// with as much else (merged with a neighbour); several share it (split);
// or one covers it at min_iou and the classifier did not take it.
enum class MissReason { kUncovered, kMerged, kSplit, kByClassifier };
inline constexpr int kNumMissReasons = 4;
// "uncovered", "merged", "split", "by_classifier".
const char* Name(MissReason reason);

struct MissedObject {
  std::string frame;
  int32_t instance_id = 0;
  Category category = Category::kBottle;
  int visible_pixels = 0;
  MissReason reason = MissReason::kUncovered;
};

struct InstanceFindingSummary {
  int num_frames = 0;
  // Category objects with min_visible_pixels, and those a found instance covers.
  int num_objects = 0, num_recalled = 0;
  // Found instances, those covering a category object, and of those the ones with its category.
  int num_found = 0, num_matched = 0, num_right_category = 0;
  // Found instances covering no category object.
  int num_false = 0;
  // Frames without a plane.
  int num_without_plane = 0;
  // Every missed object, and their number by reason.
  std::vector<MissedObject> missed;
  std::array<int, kNumMissReasons> missed_by_reason{};
  // Objects and recalled objects by category (index Id(category) - 1).
  std::array<int, kNumCategories> objects_by_category{}, recalled_by_category{};
  double candidates_ms = 0.0, classify_ms = 0.0;  // mean per frame
  double recall() const { return num_objects ? static_cast<double>(num_recalled) / num_objects : 0.0; }
  double category_accuracy() const { return num_matched ? static_cast<double>(num_right_category) / num_matched : 0.0; }
  double false_per_frame() const { return num_frames ? static_cast<double>(num_false) / num_frames : 0.0; }
};

// With a null classifier every candidate is taken, with the category of the
// object it covers: the candidates' own recall and false objects.
InstanceFindingSummary EvaluateInstanceFinding(const Dataset& dataset, const ObjectClassifier* classifier,
                                               const InstanceFindingOptions& options);

}  // namespace gcasp
