#include "gcasp/motion/camera_motion.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "gcasp/geometry/similarity.h"

namespace gcasp {

void CameraMotionOptions::Check() const {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("CameraMotionOptions.") + what);
  };
  require(min_depth_m > 0 && max_depth_m > min_depth_m, "min_depth_m and max_depth_m must satisfy 0 < min < max");
  require(num_corners >= 10, "num_corners must be >= 10");
  require(track_pyramid_levels >= 0, "track_pyramid_levels must be >= 0");
  require(max_track_error_px > 0, "max_track_error_px must be > 0");
  require(match_ratio > 0 && match_ratio <= 1, "match_ratio must be in (0, 1]");
  require(start_inlier_m > 0, "start_inlier_m must be > 0");
  require(min_start_inliers >= 3, "min_start_inliers must be >= 3");
  require(depth_jump_m > 0, "depth_jump_m must be > 0");
  require(icp_iterations >= 1, "icp_iterations must be >= 1");
  require(icp_stride_px >= 1, "icp_stride_px must be >= 1");
  require(icp_end_distance_m > 0 && icp_start_distance_m >= icp_end_distance_m,
          "icp_start_distance_m and icp_end_distance_m must satisfy start >= end > 0");
  require(icp_max_normal_angle_deg > 0 && icp_max_normal_angle_deg <= 90,
          "icp_max_normal_angle_deg must be in (0, 90]");
  require(min_matched_share > 0 && min_matched_share <= 1, "min_matched_share must be in (0, 1]");
  require(max_step_translation_m > 0, "max_step_translation_m must be > 0");
  require(max_step_rotation_deg > 0, "max_step_rotation_deg must be > 0");
}

namespace {

double RotationDeg(const Eigen::Quaterniond& q) {
  return q.angularDistance(Eigen::Quaterniond::Identity()) * 180.0 / std::numbers::pi;
}

// A frame's depth as points and normals by pixel (camera frame; a normal
// is zero where the pixel has none), and its grey image.
struct Cloud {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> points, normals;
  cv::Mat grey, valid;  // CV_8UC1: the depth is in range

  const Eigen::Vector3f& Point(int u, int v) const { return points[static_cast<size_t>(v) * width + u]; }
  const Eigen::Vector3f& Normal(int u, int v) const { return normals[static_cast<size_t>(v) * width + u]; }
};

Cloud MakeCloud(const RgbdFrame& frame, const CameraMotionOptions& options) {
  if (frame.color.empty()) throw std::invalid_argument("EstimateCameraStep: frame " + frame.name + " has no colour");
  const Intrinsics& k = frame.intrinsics;
  Cloud c;
  c.width = k.width, c.height = k.height;
  cv::cvtColor(frame.color, c.grey, cv::COLOR_RGB2GRAY);
  c.valid = (frame.depth_m > options.min_depth_m) & (frame.depth_m < options.max_depth_m);
  // The sensor's noise smoothed away within surfaces, not across their
  // edges (KinectFusion's bilateral filter): the normals need it.
  cv::Mat depth;
  cv::bilateralFilter(frame.depth_m, depth, 5, options.depth_jump_m, 2.0);
  depth.setTo(0.0f, ~c.valid);
  const size_t n = static_cast<size_t>(k.width) * k.height;
  c.points.assign(n, Eigen::Vector3f::Zero());
  c.normals.assign(n, Eigen::Vector3f::Zero());
  std::vector<Eigen::Vector3f> smooth(n, Eigen::Vector3f::Zero());
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      if (!c.valid.at<uint8_t>(v, u)) continue;
      const Eigen::Vector3f ray(static_cast<float>((u - k.cx) / k.fx), static_cast<float>((v - k.cy) / k.fy), 1.0f);
      c.points[static_cast<size_t>(v) * k.width + u] = ray * frame.depth_m.at<float>(v, u);
      smooth[static_cast<size_t>(v) * k.width + u] = ray * depth.at<float>(v, u);
    }
  }
  const auto at = [&](int u, int v) -> const Eigen::Vector3f& { return smooth[static_cast<size_t>(v) * k.width + u]; };
  const float jump = static_cast<float>(options.depth_jump_m);
  for (int v = 1; v + 1 < k.height; ++v) {
    for (int u = 1; u + 1 < k.width; ++u) {
      const Eigen::Vector3f &p = at(u, v), &l = at(u - 1, v), &r = at(u + 1, v);
      const Eigen::Vector3f &t = at(u, v - 1), &b = at(u, v + 1);
      if (p.z() == 0 || l.z() == 0 || r.z() == 0 || t.z() == 0 || b.z() == 0) continue;
      if (std::abs(l.z() - p.z()) > jump || std::abs(r.z() - p.z()) > jump || std::abs(t.z() - p.z()) > jump ||
          std::abs(b.z() - p.z()) > jump) {
        continue;
      }
      Eigen::Vector3f normal = (r - l).cross(b - t);
      if (normal.squaredNorm() == 0) continue;
      normal.normalize();
      if (normal.dot(p) > 0) normal = -normal;  // toward the camera
      c.normals[static_cast<size_t>(v) * k.width + u] = normal;
    }
  }
  return c;
}

// The keypoint's 3D point: the four pixels around it (each with a normal:
// no silhouette among them) interpolated bilinearly.
std::optional<Eigen::Vector3d> Lift(const Cloud& c, const cv::Point2f& pixel) {
  const int u = static_cast<int>(std::floor(pixel.x)), v = static_cast<int>(std::floor(pixel.y));
  if (u < 0 || v < 0 || u + 1 >= c.width || v + 1 >= c.height) return std::nullopt;
  const double fu = pixel.x - u, fv = pixel.y - v;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int dv = 0; dv < 2; ++dv) {
    for (int du = 0; du < 2; ++du) {
      if (c.Normal(u + du, v + dv).isZero()) return std::nullopt;
      p += (du ? fu : 1 - fu) * (dv ? fv : 1 - fv) * c.Point(u + du, v + dv).cast<double>();
    }
  }
  return p;
}

// A rigid motion by RANSAC over 3D correspondences, and its inlier count.
struct Start {
  Sim3d b_from_a;
  int inliers = 0;
};

std::optional<Start> FitStart(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                              const CameraMotionOptions& options, const std::string& what, std::string* reason) {
  if (static_cast<int>(from.size()) < options.min_start_inliers) {
    *reason = std::to_string(from.size()) + " " + what + " with depth";
    return std::nullopt;
  }
  Eigen::Matrix3Xd source(3, from.size()), target(3, to.size());
  for (size_t i = 0; i < from.size(); ++i) source.col(i) = from[i], target.col(i) = to[i];
  RansacSim3Options ransac;
  ransac.inlier_threshold = options.start_inlier_m;
  ransac.min_num_inliers = options.min_start_inliers;
  ransac.with_scale = false;
  const std::optional<RansacSim3Result> fit = EstimateSim3Ransac(source, target, ransac);
  if (!fit) {
    *reason = "fewer than " + std::to_string(options.min_start_inliers) + " of " + std::to_string(from.size()) + " " +
              what + " agree on a motion";
    return std::nullopt;
  }
  return Start{fit->target_from_source, fit->num_inliers};
}

// Corners of a's image tracked into b's (pyramidal Lucas-Kanade, kept
// where tracking back lands within max_track_error_px), lifted to 3D.
std::optional<Start> TrackedStart(const Cloud& a, const Cloud& b, const CameraMotionOptions& options,
                                  std::string* reason) {
  std::vector<cv::Point2f> corners, tracked, back;
  cv::goodFeaturesToTrack(a.grey, corners, options.num_corners, 0.001, 5, a.valid);
  std::vector<Eigen::Vector3d> from, to;
  if (!corners.empty()) {
    std::vector<uchar> found, found_back;
    std::vector<float> error;
    const cv::Size window(21, 21);
    cv::calcOpticalFlowPyrLK(a.grey, b.grey, corners, tracked, found, error, window, options.track_pyramid_levels);
    cv::calcOpticalFlowPyrLK(b.grey, a.grey, tracked, back, found_back, error, window, options.track_pyramid_levels);
    for (size_t i = 0; i < corners.size(); ++i) {
      if (!found[i] || !found_back[i] || cv::norm(back[i] - corners[i]) > options.max_track_error_px) continue;
      const auto p = Lift(a, corners[i]), q = Lift(b, tracked[i]);
      if (p && q) from.push_back(*p), to.push_back(*q);
    }
  }
  return FitStart(from, to, options, "tracked corners", reason);
}

// ORB features of both images matched (Lowe's ratio test), lifted to 3D:
// what a turn too large for tracking leaves.
std::optional<Start> MatchedStart(const Cloud& a, const Cloud& b, const CameraMotionOptions& options,
                                  std::string* reason) {
  const cv::Ptr<cv::ORB> orb = cv::ORB::create(options.num_corners, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 10);
  std::vector<cv::KeyPoint> key_a, key_b;
  cv::Mat desc_a, desc_b;
  orb->detectAndCompute(a.grey, a.valid, key_a, desc_a);
  orb->detectAndCompute(b.grey, b.valid, key_b, desc_b);
  std::vector<Eigen::Vector3d> from, to;
  if (!desc_a.empty() && !desc_b.empty()) {
    std::vector<std::vector<cv::DMatch>> matches;
    cv::BFMatcher(cv::NORM_HAMMING).knnMatch(desc_a, desc_b, matches, 2);
    for (const auto& m : matches) {
      if (m.size() < 2 || m[0].distance > options.match_ratio * m[1].distance) continue;
      const auto p = Lift(a, key_a[m[0].queryIdx].pt), q = Lift(b, key_b[m[0].trainIdx].pt);
      if (p && q) from.push_back(*p), to.push_back(*q);
    }
  }
  return FitStart(from, to, options, "matched features", reason);
}

// One Gauss-Newton step of projective point-to-plane ICP: a's sampled
// points moved by `b_from_a`, matched to b's point and normal at the pixel
// they project to within `distance`; the step left-multiplies b_from_a.
// Returns the number of matches.
int IcpStep(const Cloud& a, const Cloud& b, const Intrinsics& k, const CameraMotionOptions& options, double distance,
            Sim3d& b_from_a) {
  const Eigen::Matrix3f rotation = b_from_a.RotationMatrix().cast<float>();
  const Eigen::Vector3f translation = b_from_a.translation.cast<float>();
  const float max_cos = static_cast<float>(std::cos(options.icp_max_normal_angle_deg * std::numbers::pi / 180.0));
  Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  int matches = 0;
  for (int v = 1; v + 1 < a.height; v += options.icp_stride_px) {
    for (int u = 1; u + 1 < a.width; u += options.icp_stride_px) {
      const Eigen::Vector3f& na = a.Normal(u, v);
      if (na.isZero()) continue;
      const Eigen::Vector3f q = rotation * a.Point(u, v) + translation;
      if (q.z() <= 0) continue;
      const int ub = static_cast<int>(std::lround(k.fx * q.x() / q.z() + k.cx));
      const int vb = static_cast<int>(std::lround(k.fy * q.y() / q.z() + k.cy));
      if (ub < 0 || vb < 0 || ub >= b.width || vb >= b.height) continue;
      const Eigen::Vector3f& nb = b.Normal(ub, vb);
      if (nb.isZero() || nb.dot(rotation * na) < max_cos) continue;
      const Eigen::Vector3f d = q - b.Point(ub, vb);
      if (d.norm() > distance) continue;
      const double r = nb.dot(d);
      Eigen::Matrix<double, 6, 1> j;
      j << q.cross(nb).cast<double>(), nb.cast<double>();
      h.noalias() += j * j.transpose();
      g.noalias() += r * j;
      ++matches;
    }
  }
  if (matches < 6) return matches;
  const Eigen::Matrix<double, 6, 1> step = -h.ldlt().solve(g);
  const Eigen::Vector3d omega = step.head<3>();
  const Eigen::Quaterniond turn = omega.norm() > 0
                                      ? Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm(), omega.normalized()))
                                      : Eigen::Quaterniond::Identity();
  b_from_a = Sim3d(1.0, turn, step.tail<3>()) * b_from_a;
  return matches;
}

// ICP from `start`; the share of a's sampled points with a normal that it
// matches at the end distance.
Sim3d Icp(const Cloud& a, const Cloud& b, const Intrinsics& k, const CameraMotionOptions& options, const Sim3d& start,
          double* matched_share) {
  Sim3d b_from_a = start;
  const int n = options.icp_iterations;
  for (int i = 0; i < n; ++i) {
    // The distance shrinks over the first half of the steps, then stays.
    const double t = n > 1 ? std::min(1.0, 2.0 * i / (n - 1)) : 1.0;
    IcpStep(a, b, k, options,
            options.icp_start_distance_m * std::pow(options.icp_end_distance_m / options.icp_start_distance_m, t),
            b_from_a);
  }
  int sampled = 0;
  for (int v = 1; v + 1 < a.height; v += options.icp_stride_px) {
    for (int u = 1; u + 1 < a.width; u += options.icp_stride_px) sampled += !a.Normal(u, v).isZero();
  }
  Sim3d unchanged = b_from_a;
  const int matched = IcpStep(a, b, k, options, options.icp_end_distance_m, unchanged);
  *matched_share = sampled > 0 ? static_cast<double>(matched) / sampled : 0.0;
  return b_from_a;
}

}  // namespace

namespace {

void CheckPair(const RgbdFrame& from, const RgbdFrame& to) {
  if (from.depth_m.size() != to.depth_m.size() || !(from.intrinsics == to.intrinsics)) {
    throw std::invalid_argument("EstimateCameraStep: frames " + from.name + " and " + to.name +
                                " differ in size or intrinsics");
  }
}

// EstimateCameraStep on the two frames' clouds (a path makes each once).
std::optional<Sim3d> StepBetween(const Cloud& a, const Cloud& b, const Intrinsics& k,
                                 const CameraMotionOptions& options, const std::optional<Sim3d>& fallback,
                                 std::string* reason) {
  // The start with more inliers of the two; without one, the fallback.
  std::string tracking, matching;
  const std::optional<Start> tracked = TrackedStart(a, b, options, &tracking);
  const std::optional<Start> matched = MatchedStart(a, b, options, &matching);
  std::optional<Sim3d> start = fallback;
  if (tracked || matched) {
    start = (!matched || (tracked && tracked->inliers >= matched->inliers) ? *tracked : *matched).b_from_a;
  }
  const std::string why = tracked || matched ? "" : " (tracking: " + tracking + "; matching: " + matching + ")";
  if (!start) {
    if (reason) *reason = "no start for ICP" + why;
    return std::nullopt;
  }
  double matched_share = 0.0;
  const Sim3d step = Icp(a, b, k, options, *start, &matched_share);
  std::string failure;
  if (matched_share < options.min_matched_share) {
    failure = "ICP matched " + std::to_string(static_cast<int>(std::lround(100 * matched_share))) +
              " % of the depth within " + std::to_string(options.icp_end_distance_m) + " m";
  } else if (step.translation.norm() > options.max_step_translation_m ||
             RotationDeg(step.rotation) > options.max_step_rotation_deg) {
    failure = "the camera would have moved " + std::to_string(step.translation.norm()) + " m and turned " +
              std::to_string(RotationDeg(step.rotation)) + " degrees";
  }
  if (!failure.empty()) {
    if (reason) *reason = failure + why;
    return std::nullopt;
  }
  return step;
}

}  // namespace

std::optional<Sim3d> EstimateCameraStep(const RgbdFrame& from, const RgbdFrame& to, const CameraMotionOptions& options,
                                        const std::optional<Sim3d>& fallback, std::string* reason) {
  options.Check();
  CheckPair(from, to);
  const Cloud a = MakeCloud(from, options), b = MakeCloud(to, options);
  return StepBetween(a, b, from.intrinsics, options, fallback, reason);
}

CameraPath EstimateCameraPath(const std::vector<const RgbdFrame*>& frames, const CameraMotionOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  CameraPath path;
  path.world_from_camera.resize(frames.size());
  if (frames.empty()) return path;
  path.world_from_camera[0] = Sim3d();
  size_t last = 0;                  // the last frame placed
  std::optional<Cloud> last_cloud;  // its cloud
  std::optional<Sim3d> velocity;    // its step from the one placed before it
  for (size_t k = 1; k < frames.size(); ++k) {
    CheckPair(*frames[last], *frames[k]);
    if (!last_cloud) last_cloud = MakeCloud(*frames[last], options);
    Cloud cloud = MakeCloud(*frames[k], options);
    std::string reason;
    const std::optional<Sim3d> step =
        StepBetween(*last_cloud, cloud, frames[last]->intrinsics, options, velocity, &reason);
    if (!step) {
      path.problems.push_back(frames[k]->name + ": not placed from " + frames[last]->name + ": " + reason);
      continue;
    }
    // p_k = step * p_last: world_from_k = world_from_last * step^-1.
    path.world_from_camera[k] = *path.world_from_camera[last] * step->Inverse();
    velocity = k == last + 1 ? step : std::nullopt;
    last = k;
    last_cloud = std::move(cloud);
  }
  path.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return path;
}

}  // namespace gcasp
