// Training and held-out examples of the object classifier: the candidates
// that FindCandidates finds in frames with ground-truth masks, each named
// by the instance it covers (a category, or none: a distractor, background,
// two objects in one candidate, a piece of one), as the classifier will
// meet them. Stored in a safetensors file (core/tensor_file.h): "points"
// [M, P, 3] camera-frame points (P drawn from each candidate's), "up" [M, 4]
// (the plane's normal and 1, or zeros), "labels" [M] (class indices of
// object_classifier.h), "border" [M] (the share of the outline on the image
// border; files without it: 0), with the frames' names and the command in
// its metadata.
//
// The instance finding also classifies unions of neighbouring candidates and
// the candidates of a second segmentation at colour edges: a share of the
// neighbouring pairs and the colour split's own candidates can be examples
// too (options below).
//
// Objects cut by the image border are rarer in frames than whole ones, and
// the classifier must learn that such a cut one is still an object (while
// a piece the candidates parted from an object is not): a share of the
// candidates also gives a cut copy, the candidate's pixels on one side of
// an image row or column as if the image ended there, with its border
// share counted at that edge, under the candidate's own label.
//
// Matching, also what the instance evaluation (find_instances.h) counts: a
// candidate covers the instance whose exact mask it overlaps most, when
// their intersection over union is at least min_iou.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gcasp/detect/instance_candidates.h"
#include "gcasp/io/dataset.h"

namespace gcasp {

struct ClassifierExample {
  std::string frame;
  int label = 0;                      // class index
  Eigen::Matrix3Xf points_in_camera;  // 3 x P
  Eigen::Vector3f up = Eigen::Vector3f::Zero();
  bool has_up = false;
  // Share of the candidate's outline on the image border.
  float border_share = 0.0f;
};

struct ClassifierExamples {
  std::string data_command;
  std::vector<ClassifierExample> examples;
};

// Writes atomically (every example must have the same P). Throws
// FileWriteError or std::invalid_argument for unequal point counts.
void WriteClassifierExamples(const std::filesystem::path& path, const ClassifierExamples& examples);
// Throws std::runtime_error naming the file and the problem.
ClassifierExamples ReadClassifierExamples(const std::filesystem::path& path);

// What a candidate covers: an instance id of the frame's exact mask (or
// kNoInstance) and the intersection over union with it.
struct CandidateMatch {
  int32_t instance_id = kNoInstance;
  double iou = 0.0;
};
// One per candidate of `found` (by index), against `frame`'s instance ids.
std::vector<CandidateMatch> MatchCandidates(const CandidateSegmentation& found, const RgbdFrame& frame, double min_iou);

struct ClassifierExampleOptions {
  CandidateOptions candidates;
  // Points kept per candidate (drawn); >= 16.
  int points_per_example = 1024;
  // Matching's threshold; in (0, 1].
  double min_iou = 0.5;
  // At most this many frames (0: all); >= 0.
  int max_frames = 0;
  // Share of the candidates that also give a copy cut at an image row or
  // column (see above), keeping between min_cut_keep and max_cut_keep of
  // its pixels (drawn uniformly); a copy that FindCandidates would reject
  // (too small, too much of it on the border) is not made; in [0, 1],
  // 0 < min_cut_keep <= max_cut_keep < 1.
  double cut_share = 0.0;
  double min_cut_keep = 0.35;
  double max_cut_keep = 0.9;
  // Share of the pairs of neighbouring candidates (as the instance finding
  // joins them: NeighbouringCandidates within union_max_gap_m along at
  // least union_min_border_px pixels) that also give their union, labelled
  // as a candidate is (a laptop's lid and base: a laptop; two objects:
  // none); in [0, 1], > 0, >= 1.
  double union_share = 0.0;
  double union_max_gap_m = 0.1;
  int union_min_border_px = 20;
  // The frame is also segmented with colour edges of this strength, and
  // the candidates that differ from the plain ones give examples too (as
  // FindInstancesOptions::colour_split_edge has the classifier meet them);
  // 0: none; >= 0.
  double colour_split_edge = 0.0;
  // Seeds the points' draw and the cuts (with the frame's name).
  uint64_t seed = 0;
  // Recorded in the file.
  std::string data_command;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// The examples of a dataset with instance masks and categories (synthetic
// frames), frames in parallel; a frame that cannot be read is logged and
// left out.
ClassifierExamples MakeClassifierExamples(const Dataset& dataset, const ClassifierExampleOptions& options);

}  // namespace gcasp
