#include "gcasp/qa/overlay.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "gcasp/scene/scene.h"

namespace gcasp {
namespace {

cv::Scalar ToScalar(const std::array<uint8_t, 3>& c) { return cv::Scalar(c[0], c[1], c[2]); }

void DrawSegment(cv::Mat& image, const Intrinsics& in, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 double near_m, const cv::Scalar& color, int thickness) {
  Eigen::Vector2d pa, pb;
  if (!ProjectSegment(in, a, b, near_m, &pa, &pb)) return;
  // Keep far-off endpoints within what OpenCV's fixed-point drawing handles.
  const double limit = 8.0 * std::max(in.width, in.height);
  if (pa.cwiseAbs().maxCoeff() > limit || pb.cwiseAbs().maxCoeff() > limit) {
    // Liang-Barsky against the square |x|, |y| <= limit.
    const Eigen::Vector2d d = pb - pa;
    double t0 = 0.0, t1 = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
      for (const double sign : {-1.0, 1.0}) {
        const double p = sign * d[axis], q = limit - sign * pa[axis];
        if (p == 0.0) {
          if (q < 0.0) return;
        } else if (p < 0.0) {
          t0 = std::max(t0, q / p);
        } else {
          t1 = std::min(t1, q / p);
        }
      }
    }
    if (t0 > t1) return;
    const Eigen::Vector2d a = pa;
    pa = a + t0 * d;
    pb = a + t1 * d;
  }
  constexpr int kShift = 4;  // sub-pixel precision
  auto fixed = [](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                     static_cast<int>(std::lround(p.y() * (1 << kShift))));
  };
  cv::line(image, fixed(pa), fixed(pb), color, thickness, cv::LINE_AA, kShift);
}

}  // namespace

void OverlayOptions::Check() const {
  if (!(mesh_opacity >= 0.0 && mesh_opacity <= 1.0)) {
    throw std::invalid_argument("OverlayOptions::mesh_opacity must be in [0, 1]");
  }
  if (!(std::isfinite(axis_length) && axis_length > 0.0)) {
    throw std::invalid_argument("OverlayOptions::axis_length must be finite and > 0");
  }
  if (!(std::isfinite(near_m) && near_m > 0.0)) {
    throw std::invalid_argument("OverlayOptions::near_m must be finite and > 0");
  }
}

bool ProjectSegment(const Intrinsics& in, Eigen::Vector3d a, Eigen::Vector3d b, double near_m, Eigen::Vector2d* pa,
                    Eigen::Vector2d* pb) {
  if (a.z() < near_m && b.z() < near_m) return false;
  if (a.z() < near_m) std::swap(a, b);
  if (b.z() < near_m) b = a + (b - a) * ((a.z() - near_m) / (a.z() - b.z()));
  *pa = in.Project(a);
  *pb = in.Project(b);
  return true;
}

cv::Mat RenderOverlay(const cv::Mat& color_rgb, const RenderedImages& rendered, const std::vector<ObjectPose>& objects,
                      const Intrinsics& intrinsics, const OverlayOptions& options) {
  options.Check();
  intrinsics.Check();
  const cv::Size size(intrinsics.width, intrinsics.height);
  if (!color_rgb.empty() && (color_rgb.type() != CV_8UC3 || color_rgb.size() != size)) {
    throw std::invalid_argument("RenderOverlay: colour image must be CV_8UC3 of the intrinsics' size");
  }
  if (rendered.ids.size() != size || rendered.color.size() != size) {
    throw std::invalid_argument("RenderOverlay: rendered ids and colour must be of the intrinsics' size");
  }
  cv::Mat image = color_rgb.empty() ? cv::Mat(size, CV_8UC3, cv::Scalar(0, 0, 0)) : color_rgb.clone();
  cv::Mat blended;
  cv::addWeighted(image, 1.0 - options.mesh_opacity, rendered.color, options.mesh_opacity, 0.0, blended);
  blended.copyTo(image, rendered.ids >= 0);

  const int thickness = std::max(1, intrinsics.width / 320);
  for (const ObjectPose& o : objects) {
    const Sim3d& T = o.camera_from_object;
    const cv::Scalar color = ToScalar(CategoryColor(o.category));
    if (options.draw_boxes && (o.nocs_size.array() > 0.0).all()) {
      Eigen::Vector3d corners[8];
      for (int i = 0; i < 8; ++i) {
        corners[i] =
            T * (0.5 * o.nocs_size.cwiseProduct(Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1)));
      }
      for (int i = 0; i < 8; ++i) {
        for (int bit : {1, 2, 4}) {
          if (!(i & bit))
            DrawSegment(image, intrinsics, corners[i], corners[i | bit], options.near_m, color, thickness);
        }
      }
    }
    if (options.draw_axes) {
      const Eigen::Vector3d origin = T.translation;
      const cv::Scalar axis_colors[3] = {cv::Scalar(230, 30, 30), cv::Scalar(30, 200, 30), cv::Scalar(40, 90, 255)};
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3d tip = T * (options.axis_length * Eigen::Vector3d::Unit(axis));
        DrawSegment(image, intrinsics, origin, tip, options.near_m, axis_colors[axis], thickness + 1);
      }
    }
    if (options.draw_labels && T.translation.z() > options.near_m) {
      // Above the box's highest projected corner (or its centre).
      Eigen::Vector2d anchor = intrinsics.Project(T.translation);
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c =
            T * (0.5 * o.nocs_size.cwiseProduct(Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1)));
        if (c.z() > options.near_m) {
          const Eigen::Vector2d p = intrinsics.Project(c);
          if (p.y() < anchor.y()) anchor = p;
        }
      }
      const std::string label = std::to_string(o.instance_id) + " " + std::string(Name(o.category));
      const double scale = 0.4 * std::max(1.0, intrinsics.width / 640.0);
      int baseline = 0;
      const cv::Size text = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
      cv::Point at(static_cast<int>(anchor.x()) - text.width / 2, static_cast<int>(anchor.y()) - 6);
      at.x = std::clamp(at.x, 2, std::max(2, intrinsics.width - text.width - 2));
      at.y = std::clamp(at.y, text.height + 2, intrinsics.height - 2);
      cv::rectangle(image, at + cv::Point(-2, baseline), at + cv::Point(text.width + 2, -text.height - 2),
                    cv::Scalar(0, 0, 0), cv::FILLED);
      cv::putText(image, label, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
    }
  }
  return image;
}

}  // namespace gcasp
