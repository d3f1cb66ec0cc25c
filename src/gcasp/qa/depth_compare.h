// How well rendered objects explain an observation: depth agreement over
// each object's instance mask, silhouette overlap, and a colour-coded map of
// the depth residual for looking at.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "gcasp/core/category.h"
#include "gcasp/core/frame.h"

namespace gcasp {

// Agreement of one object (or, pooled, of a frame's objects).
//   Over the observed mask pixels with valid observed depth ("valid mask
//   pixels"): a pixel is compared when the render shows this object there;
//   depth_mae_m is the mean |rendered - observed| over compared pixels;
//   within_Xcm the share of valid mask pixels that are compared and within
//   X cm (a mask pixel the render misses counts as not within).
//   silhouette_iou: |render ∩ mask| / |render ∪ mask| over all pixels.
// Values without any pixel to average over are empty.
struct DepthAgreement {
  int32_t instance_id = kNoInstance;
  Category category = Category::kBottle;
  int num_mask_pixels = 0;
  int num_valid_mask_pixels = 0;
  int num_rendered_pixels = 0;
  int num_compared_pixels = 0;
  std::optional<double> depth_mae_m;
  std::optional<double> within_1cm, within_2cm, within_5cm;
  std::optional<double> silhouette_iou;
};

// Sums from which DepthAgreement is computed; adding them pools objects.
struct DepthAgreementSums {
  int64_t mask = 0, valid_mask = 0, rendered = 0, compared = 0;
  int64_t within_1cm = 0, within_2cm = 0, within_5cm = 0;
  int64_t intersection = 0, union_ = 0;
  double abs_error_sum_m = 0.0;

  DepthAgreementSums& operator+=(const DepthAgreementSums& other);
  DepthAgreement Finish(int32_t instance_id, Category category) const;
};

// Counts for one object: `rendered_ids == render_id` is where the render
// shows it, `mask` (CV_8UC1, non-zero) where the observation does.
// rendered_depth_m / observed_depth_m: CV_32FC1 metres, 0 = invalid.
// Throws std::invalid_argument on size or type mismatch.
DepthAgreementSums CountDepthAgreement(const cv::Mat& rendered_depth_m, const cv::Mat& rendered_ids, int render_id,
                                       const cv::Mat& observed_depth_m, const cv::Mat& mask);

struct ResidualMapOptions {
  // Residuals are coloured from -range (blue: render in front of the
  // observation) through white (0) to +range (red: render behind); metres, > 0.
  double range_m = 0.05;
  // Height of the legend strip added below the map, pixels; >= 0 (0: none).
  int legend_height = 56;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// The residual rendered - observed as an RGB picture (CV_8UC3) of the
// image's size plus a legend strip:
//   both valid          diverging blue-white-red by residual, clamped at +-range
//   rendered, observed invalid   magenta  ("no observed depth")
//   observed only       grey, darker farther ("not rendered")
//   neither             black
// `outline` (optional CV_8UC1): pixels drawn yellow, e.g. mask contours.
cv::Mat DepthResidualImage(const cv::Mat& rendered_depth_m, const cv::Mat& observed_depth_m,
                           const ResidualMapOptions& options = {}, const cv::Mat& outline = cv::Mat());

}  // namespace gcasp
