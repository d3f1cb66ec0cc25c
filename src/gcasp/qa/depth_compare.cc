#include "gcasp/qa/depth_compare.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace gcasp {
namespace {

void CheckImage(const cv::Mat& image, const cv::Mat& like, int type, const char* name) {
  if (image.type() != type || image.size() != like.size()) {
    throw std::invalid_argument(std::string(name) + " must be " + cv::typeToString(type) + " of " +
                                std::to_string(like.cols) + "x" + std::to_string(like.rows) + ", got " +
                                cv::typeToString(image.type()) + " of " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows));
  }
}

bool Valid(float depth) { return std::isfinite(depth) && depth > 0.0f; }

// Diverging blue - white - red, t in [0, 1] (0.5 = white).
cv::Vec3b Diverging(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const cv::Vec3d blue(33, 102, 172), white(247, 247, 247), red(178, 24, 43);
  const cv::Vec3d c = t < 0.5 ? blue + (white - blue) * (t / 0.5) : white + (red - white) * ((t - 0.5) / 0.5);
  return cv::Vec3b(cv::saturate_cast<uint8_t>(c[0]), cv::saturate_cast<uint8_t>(c[1]),
                   cv::saturate_cast<uint8_t>(c[2]));
}

const cv::Vec3b kMagenta(230, 0, 230);
const cv::Vec3b kYellow(255, 220, 0);

void PutText(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.4) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

cv::Mat Legend(int width, int height, double range_m) {
  cv::Mat legend(height, width, CV_8UC3, cv::Scalar(32, 32, 32));
  if (height < 30) return legend;
  const int margin = 10, bar_top = 6, bar_height = std::max(8, height / 4);
  const int bar_width = std::max(20, width / 2 - 2 * margin);
  for (int x = 0; x < bar_width; ++x) {
    const cv::Vec3b c = Diverging(x / double(bar_width - 1));
    cv::line(legend, {margin + x, bar_top}, {margin + x, bar_top + bar_height}, cv::Scalar(c[0], c[1], c[2]));
  }
  char label[64];
  const int text_y = bar_top + bar_height + 14;
  std::snprintf(label, sizeof(label), "-%.0f cm", 100 * range_m);
  PutText(legend, label, {margin, text_y});
  PutText(legend, "0", {margin + bar_width / 2 - 3, text_y});
  std::snprintf(label, sizeof(label), "+%.0f cm", 100 * range_m);
  PutText(legend, label, {margin + bar_width - 40, text_y});
  PutText(legend, "render - observed", {margin, std::min(height - 4, text_y + 14)}, 0.35);
  // Swatches for the other classes.
  int x = margin + bar_width + 16;
  auto swatch = [&](cv::Scalar color, const char* text) {
    cv::rectangle(legend, {x, bar_top}, {x + 12, bar_top + 12}, color, cv::FILLED);
    cv::rectangle(legend, {x, bar_top}, {x + 12, bar_top + 12}, cv::Scalar(200, 200, 200));
    PutText(legend, text, {x + 16, bar_top + 11}, 0.35);
    x += 16 + 7 * static_cast<int>(std::string(text).size()) + 10;
  };
  swatch(cv::Scalar(kMagenta[0], kMagenta[1], kMagenta[2]), "no observed depth");
  swatch(cv::Scalar(150, 150, 150), "not rendered");
  x = margin + bar_width + 16;
  cv::rectangle(legend, {x, bar_top + 20}, {x + 12, bar_top + 32}, cv::Scalar(kYellow[0], kYellow[1], kYellow[2]),
                cv::FILLED);
  PutText(legend, "mask outline", {x + 16, bar_top + 31}, 0.35);
  return legend;
}

}  // namespace

DepthAgreementSums& DepthAgreementSums::operator+=(const DepthAgreementSums& o) {
  mask += o.mask;
  valid_mask += o.valid_mask;
  rendered += o.rendered;
  compared += o.compared;
  within_1cm += o.within_1cm;
  within_2cm += o.within_2cm;
  within_5cm += o.within_5cm;
  intersection += o.intersection;
  union_ += o.union_;
  abs_error_sum_m += o.abs_error_sum_m;
  return *this;
}

DepthAgreement DepthAgreementSums::Finish(int32_t instance_id, Category category) const {
  DepthAgreement a;
  a.instance_id = instance_id;
  a.category = category;
  a.num_mask_pixels = static_cast<int>(mask);
  a.num_valid_mask_pixels = static_cast<int>(valid_mask);
  a.num_rendered_pixels = static_cast<int>(rendered);
  a.num_compared_pixels = static_cast<int>(compared);
  if (compared > 0) a.depth_mae_m = abs_error_sum_m / compared;
  if (valid_mask > 0) {
    a.within_1cm = double(within_1cm) / valid_mask;
    a.within_2cm = double(within_2cm) / valid_mask;
    a.within_5cm = double(within_5cm) / valid_mask;
  }
  if (union_ > 0) a.silhouette_iou = double(intersection) / union_;
  return a;
}

DepthAgreementSums CountDepthAgreement(const cv::Mat& rendered_depth_m, const cv::Mat& rendered_ids, int render_id,
                                       const cv::Mat& observed_depth_m, const cv::Mat& mask) {
  CheckImage(rendered_ids, rendered_depth_m, CV_32SC1, "rendered_ids");
  CheckImage(rendered_depth_m, rendered_depth_m, CV_32FC1, "rendered_depth_m");
  CheckImage(observed_depth_m, rendered_depth_m, CV_32FC1, "observed_depth_m");
  CheckImage(mask, rendered_depth_m, CV_8UC1, "mask");
  DepthAgreementSums s;
  for (int v = 0; v < mask.rows; ++v) {
    const float* rd = rendered_depth_m.ptr<float>(v);
    const int32_t* ri = rendered_ids.ptr<int32_t>(v);
    const float* od = observed_depth_m.ptr<float>(v);
    const uint8_t* m = mask.ptr<uint8_t>(v);
    for (int u = 0; u < mask.cols; ++u) {
      const bool in_mask = m[u] != 0;
      const bool in_render = ri[u] == render_id && Valid(rd[u]);
      s.mask += in_mask;
      s.rendered += in_render;
      s.intersection += in_mask && in_render;
      s.union_ += in_mask || in_render;
      if (!in_mask || !Valid(od[u])) continue;
      ++s.valid_mask;
      if (!in_render) continue;
      ++s.compared;
      const double e = std::abs(double(rd[u]) - double(od[u]));
      s.abs_error_sum_m += e;
      s.within_1cm += e <= 0.01;
      s.within_2cm += e <= 0.02;
      s.within_5cm += e <= 0.05;
    }
  }
  return s;
}

void ResidualMapOptions::Check() const {
  if (!(std::isfinite(range_m) && range_m > 0.0)) {
    throw std::invalid_argument("ResidualMapOptions::range_m must be finite and > 0");
  }
  if (legend_height < 0) throw std::invalid_argument("ResidualMapOptions::legend_height must be >= 0");
}

cv::Mat DepthResidualImage(const cv::Mat& rendered_depth_m, const cv::Mat& observed_depth_m,
                           const ResidualMapOptions& options, const cv::Mat& outline) {
  options.Check();
  CheckImage(rendered_depth_m, rendered_depth_m, CV_32FC1, "rendered_depth_m");
  CheckImage(observed_depth_m, rendered_depth_m, CV_32FC1, "observed_depth_m");
  if (!outline.empty()) CheckImage(outline, rendered_depth_m, CV_8UC1, "outline");
  const int w = rendered_depth_m.cols, h = rendered_depth_m.rows;
  // Grey levels for observed-only depth: nearest light, farthest dark.
  double lo = 0, hi = 1;
  cv::minMaxLoc(observed_depth_m, nullptr, &hi, nullptr, nullptr, observed_depth_m > 0);
  cv::minMaxLoc(observed_depth_m, &lo, nullptr, nullptr, nullptr, observed_depth_m > 0);
  if (!(hi > lo)) hi = lo + 1.0;
  cv::Mat image(h + options.legend_height, w, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < h; ++v) {
    const float* r = rendered_depth_m.ptr<float>(v);
    const float* o = observed_depth_m.ptr<float>(v);
    cv::Vec3b* out = image.ptr<cv::Vec3b>(v);
    for (int u = 0; u < w; ++u) {
      const bool rv = Valid(r[u]), ov = Valid(o[u]);
      if (rv && ov) {
        out[u] = Diverging(0.5 + 0.5 * (double(r[u]) - double(o[u])) / options.range_m);
      } else if (rv) {
        out[u] = kMagenta;
      } else if (ov) {
        const auto g = static_cast<uint8_t>(170 - 110 * (o[u] - lo) / (hi - lo));
        out[u] = cv::Vec3b(g, g, g);
      }
      if (!outline.empty() && outline.at<uint8_t>(v, u) != 0) out[u] = kYellow;
    }
  }
  if (options.legend_height > 0)
    Legend(w, options.legend_height, options.range_m).copyTo(image.rowRange(h, h + options.legend_height));
  return image;
}

}  // namespace gcasp
