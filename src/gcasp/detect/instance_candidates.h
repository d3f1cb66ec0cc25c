// Object candidates of a frame without instance masks: the pixels above the
// frame's support plane, split where the depth jumps, where two surfaces
// meet in a concave vertical seam (objects standing side by side) and, where
// asked, where the colour changes (objects of other colours touching).
//
// The plane is the largest of a few RANSAC planes (PCL) of the frame's
// depth that the camera sees from above (its normal has an image-up
// component), or a smaller one well above it: a table, not the wall behind
// it or the floor around it. Pixels higher above it than the sensor's
// noise, and lower than max_height_m, are object pixels (and the pixels
// next to them a little lower: an object's foot);
// neighbouring object pixels belong together unless the depth jumps
// between them or a concave seam runs between them, first away from the
// seams (so that objects touching where a seam ends come apart), then grown
// into the pixels next to them. Pieces too small to be
// an object that were cut off at a seam (a mug's handle) are merged back.
// Where no plane is found (a hand-held object, a shelf seen head-on), every
// valid pixel takes part and only depth jumps split: the table and the
// wall then come out as candidates too large to be objects.
//
// Candidates too small, too large, on the image border for most of their
// outline, off the plane's visible extent or floating above it are rejected
// with the reason; what is left goes on to the
// classifier (object_classifier.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "gcasp/core/frame.h"
#include "gcasp/refine/support_plane.h"

namespace gcasp {

struct CandidateOptions {
  // The frame's plane: every plane_stride_px-th pixel in each direction; >= 1.
  int plane_stride_px = 4;
  // RANSAC's inlier distance, metres; > 0.
  double plane_inlier_distance_m = 0.01;
  // RANSAC's hypotheses per plane; >= 1.
  int plane_max_iterations = 300;
  // Planes looked for, each among the points the ones before left; >= 1.
  int max_planes = 3;
  // A plane must hold this share of the sampled points; in (0, 1].
  double min_plane_share = 0.1;
  // ... and be seen from above: its normal's image-up component (-y in the
  // camera frame) at least this; in [0, 1].
  double min_plane_up = 0.2;
  // A smaller plane parallel to the largest and at least this much higher
  // is the support instead (a table over the floor that a far camera sees
  // more of; a laptop's base over the table rises less); > 0.
  double min_table_rise_m = 0.2;
  // Object pixels lie higher above the plane than min_height_m +
  // height_quadratic * depth^2 (the sensor's noise grows with depth^2),
  // metres, and lower than max_height_m; >= 0, >= 0, > min_height_m.
  double min_height_m = 0.005;
  double height_quadratic = 0.004;
  double max_height_m = 0.7;
  // Pixels lower than that but higher than weak_height_share of it, within
  // weak_reach_px of a pixel above it, are object pixels too: an object's
  // foot and thin objects (a closed laptop) are kept whole without the
  // table's noise making objects of its own (1: off); in [0, 1], >= 0.
  double weak_height_share = 0.3;
  int weak_reach_px = 3;
  // Fill the depth's small holes (an invalid pixel with 8 valid ones among
  // the 5x5 around it takes their median) before segmenting.
  bool fill_holes = false;
  // Neighbours are apart where their depths differ by more than
  // max(min_depth_jump_m, depth_jump_relative * depth); > 0.
  double min_depth_jump_m = 0.008;
  double depth_jump_relative = 0.025;
  // A concave seam splits where the normals on either side, seam_offset_px
  // pixels from it, turn by more than seam_angle_deg (with a plane only;
  // 0 turns seams off); seam_offset_px >= 1, seam_angle_deg in [0, 180).
  int seam_offset_px = 4;
  double seam_angle_deg = 40.0;
  // A colour edge splits like a seam: where the chromaticity
  // 100 (r, g) / (r + g + b) two pixels out on either side, on object
  // pixels reached without a depth jump, differs by more than colour_edge
  // (shading scales r, g and b alike: one object's shaded sides keep their
  // chromaticity), at the link where it changes fastest (one link thick);
  // 0 turns colour edges off, as does a frame without colour; >= 0.
  // (FindInstancesOptions::colour_split_edge turns them on for its second
  // segmentation.)
  double colour_edge = 0.0;
  // Sets are first made of the object pixels farther than seam_zone_px
  // from a seam, then grown into the rest: objects that also touch where
  // their seam ends (two cans' lids) come apart; >= 0.
  int seam_zone_px = 3;
  // Two sets whose shared border has at least min_joined_border joined
  // links, and at least min_joined_share of its links joined (not seams),
  // are one: a seam that does not run all along a border does not part it;
  // >= 0, in [0, 1].
  int min_joined_border = 6;
  double min_joined_share = 0.2;
  // A piece with fewer pixels than this is merged into the neighbouring
  // piece it shares most border without a depth jump with; >= 0.
  int merge_below_px = 600;
  // Candidates with fewer pixels, a smaller or larger extent (the diagonal
  // of their points' 2nd-98th percentile box, metres) or more of their
  // outline on the image border are rejected; >= 1, > 0, > min, in [0, 1].
  int min_pixels = 150;
  double min_extent_m = 0.03;
  double max_extent_m = 0.75;
  double max_border_share = 0.5;
  // ... or whose median point, seen from above, lies farther than this
  // beyond the plane's visible extent (below): the room behind a table,
  // chairs seen over its far edge; >= 0.
  double max_off_plane_m = 0.1;
  // ... or whose lowest points (2nd percentile) stand higher above the
  // plane than this: things behind the table seen over its edge (objects
  // stacked on others too); > 0.
  double max_base_height_m = 0.3;
  // The plane's visible extent is the convex hull of the largest connected
  // region of its pixels and of every other region at least
  // plane_region_share as large (a table parted by a laptop or a bottle
  // lying across it), not of the thin lines where walls behind cross the
  // plane's height; in (0, 1].
  double plane_region_share = 0.1;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct Candidate {
  // The candidate's value in CandidateSegmentation::ids; >= 1.
  int32_t id = 0;
  int num_pixels = 0;
  cv::Rect box;
  // Diagonal of the points' percentile box (in the plane's frame where
  // there is a plane), metres.
  double extent_m = 0.0;
  // Share of the outline's pixels on the image border (border_pixels of
  // outline_pixels): how much of the object the image may have cut off.
  double border_share = 0.0;
  int outline_pixels = 0;
  int border_pixels = 0;
};

struct RejectedCandidate {
  int num_pixels = 0;
  cv::Rect box;
  double extent_m = 0.0;
  std::string reason;
};

struct CandidateSegmentation {
  // The frame's support plane, or why there is none.
  std::optional<SupportPlane> plane;
  std::string plane_reason;
  // CV_32SC1: the candidate id of each pixel, kNoInstance elsewhere (also on
  // the rejected candidates' pixels).
  cv::Mat ids;
  std::vector<Candidate> candidates;
  std::vector<RejectedCandidate> rejected;
};

// The frame's support plane seen from above, or why there is none.
SupportPlaneOrReason FindFramePlane(const RgbdFrame& frame, const CandidateOptions& options = {});

// A set's outline: its pixels with a 4-neighbour outside it or on the edge
// of `mask` (CV_8U, nonzero inside; a view of part of an image counts its
// own edge as the image border), and how many of them lie on that edge.
struct OutlineCount {
  int outline_pixels = 0;
  int border_pixels = 0;
  double BorderShare() const { return outline_pixels > 0 ? static_cast<double>(border_pixels) / outline_pixels : 0.0; }
};
// `pixels` are the set's (x, y) in `mask`, each nonzero there.
OutlineCount CountOutline(const cv::Mat& mask, const std::vector<cv::Point>& pixels);

// The extent of a candidate's points (Candidate::extent_m).
double CandidateExtent(const Eigen::Matrix3Xd& points_in_camera, const std::optional<SupportPlane>& plane);

// Candidates of the frame (its masks, if any, are not looked at). Throws
// std::invalid_argument for bad options or a frame that fails Check().
CandidateSegmentation FindCandidates(const RgbdFrame& frame, const CandidateOptions& options = {});

// The frame's candidates (FindCandidates with `options`) and, where the
// frame has colour and colour_edge > 0, its candidates with colour edges of
// that strength as well (empty otherwise): one plane and one set of depth
// links for both. Throws as FindCandidates, and for colour_edge < 0.
struct CandidatePair {
  CandidateSegmentation plain;
  std::optional<CandidateSegmentation> colour_split;
};
CandidatePair FindCandidatesAndColourSplit(const RgbdFrame& frame, const CandidateOptions& options, double colour_edge);

// Pairs of candidate indices (of `ids`, CV_32SC1 candidate ids) whose
// pixels lie within two pixels of each other along a row or a column, with
// the number of such pixel pairs whose depths differ by at most max_gap_m
// (the parts of one object touch in 3D; an object and what stands behind
// it do not).
std::map<std::pair<size_t, size_t>, int> NeighbouringCandidates(const cv::Mat& ids, const cv::Mat& depth_m,
                                                                double max_gap_m);

// The candidates of `split` (CandidatePair::colour_split) that differ from
// those of `plain`: the ones in a plain candidate the split parted or
// trimmed, renumbered from 1 (their pixels only in ids). The others would
// be classified as the plain ones are.
CandidateSegmentation CandidatesChangedBy(const CandidateSegmentation& split, const CandidateSegmentation& plain);

}  // namespace gcasp
