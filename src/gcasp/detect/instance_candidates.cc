#include "gcasp/detect/instance_candidates.h"

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gcasp {
namespace {

// Components below this many pixels are sensor specks, counted but not
// listed as rejected candidates.
constexpr int kSpeckPixels = 50;

void Require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("CandidateOptions.") + field + " must be " + what);
}

// Union-find over pixel indices, union by size.
class PixelSets {
 public:
  explicit PixelSets(int n) : parent_(static_cast<size_t>(n)), size_(static_cast<size_t>(n), 1) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int Find(int i) {
    while (parent_[static_cast<size_t>(i)] != i) {
      parent_[static_cast<size_t>(i)] = parent_[static_cast<size_t>(parent_[static_cast<size_t>(i)])];
      i = parent_[static_cast<size_t>(i)];
    }
    return i;
  }
  void Union(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return;
    if (size_[static_cast<size_t>(a)] < size_[static_cast<size_t>(b)]) std::swap(a, b);
    parent_[static_cast<size_t>(b)] = a;
    size_[static_cast<size_t>(a)] += size_[static_cast<size_t>(b)];
  }
  int Size(int i) { return size_[static_cast<size_t>(Find(i))]; }

 private:
  std::vector<int> parent_, size_;
};

// The chromaticity of the frame's colour, 100 (r, g) / (r + g + b)
// (CV_32FC2; shading scales r, g and b alike and leaves it), or empty where
// the frame has no colour or colour edges are off.
cv::Mat ChromaImage(const RgbdFrame& frame, double colour_edge) {
  if (frame.color.empty() || colour_edge <= 0) return {};
  cv::Mat chroma(frame.color.size(), CV_32FC2);
  for (int v = 0; v < chroma.rows; ++v) {
    for (int u = 0; u < chroma.cols; ++u) {
      const cv::Vec3b c = frame.color.at<cv::Vec3b>(v, u);
      const float sum = std::max(1.0f, static_cast<float>(c[0]) + c[1] + c[2]);
      chroma.at<cv::Vec2f>(v, u) = cv::Vec2f(100.0f * c[0] / sum, 100.0f * c[1] / sum);
    }
  }
  return chroma;
}

// The points of `depth_m` (CV_32FC3, camera frame; NaN where the depth is invalid).
cv::Mat PointImage(const RgbdFrame& frame, const cv::Mat& depth_m) {
  cv::Mat points(depth_m.size(), CV_32FC3, cv::Scalar::all(std::nanf("")));
  for (int v = 0; v < points.rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
    for (int u = 0; u < points.cols; ++u) {
      if (!(z[u] > 0.0f) || !std::isfinite(z[u])) continue;
      const Eigen::Vector3d x = frame.intrinsics.Unproject(u, v, z[u]);
      p[u] = cv::Vec3f(static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z()));
    }
  }
  return points;
}

bool Valid(const cv::Vec3f& p) { return std::isfinite(p[2]); }

// The depth with its small holes filled: an invalid pixel with at least
// min_valid valid pixels among the (2r+1)^2 around it takes their median
// (the sensor drops pixels at grazing angles one by one, which would part a
// surface into specks).
cv::Mat FillSmallHoles(const cv::Mat& depth_m, int r, int min_valid) {
  cv::Mat filled = depth_m.clone();
  std::vector<float> values;
  for (int v = 0; v < depth_m.rows; ++v) {
    for (int u = 0; u < depth_m.cols; ++u) {
      const float z = depth_m.at<float>(v, u);
      if (z > 0.0f && std::isfinite(z)) continue;
      values.clear();
      for (int dv = -r; dv <= r; ++dv) {
        for (int du = -r; du <= r; ++du) {
          const int y = v + dv, x = u + du;
          if (y < 0 || x < 0 || y >= depth_m.rows || x >= depth_m.cols) continue;
          const float d = depth_m.at<float>(y, x);
          if (d > 0.0f && std::isfinite(d)) values.push_back(d);
        }
      }
      if (static_cast<int>(values.size()) < min_valid) continue;
      std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
      filled.at<float>(v, u) = values[values.size() / 2];
    }
  }
  return filled;
}

// Unit normals towards the camera from the points smoothed over 5x5
// (valid points only) and differenced two pixels either side; NaN where
// any of those is missing.
cv::Mat NormalImage(const cv::Mat& points) {
  cv::Mat valid(points.size(), CV_32F), filled = points.clone();
  for (int v = 0; v < points.rows; ++v) {
    for (int u = 0; u < points.cols; ++u) {
      const bool ok = Valid(points.at<cv::Vec3f>(v, u));
      valid.at<float>(v, u) = ok ? 1.0f : 0.0f;
      if (!ok) filled.at<cv::Vec3f>(v, u) = cv::Vec3f(0, 0, 0);
    }
  }
  cv::Mat sum, weight;
  cv::boxFilter(filled, sum, -1, cv::Size(5, 5), cv::Point(-1, -1), false);
  cv::boxFilter(valid, weight, -1, cv::Size(5, 5), cv::Point(-1, -1), false);
  cv::Mat normals(points.size(), CV_32FC3, cv::Scalar::all(std::nanf("")));
  constexpr int k = 2;
  auto smoothed = [&](int v, int u) -> Eigen::Vector3f {
    const float w = weight.at<float>(v, u);
    if (w < 12.0f || !Valid(points.at<cv::Vec3f>(v, u))) return Eigen::Vector3f::Constant(std::nanf(""));
    const cv::Vec3f s = sum.at<cv::Vec3f>(v, u) / w;
    return {s[0], s[1], s[2]};
  };
  for (int v = k; v < points.rows - k; ++v) {
    for (int u = k; u < points.cols - k; ++u) {
      const Eigen::Vector3f du = smoothed(v, u + k) - smoothed(v, u - k);
      const Eigen::Vector3f dv = smoothed(v + k, u) - smoothed(v - k, u);
      Eigen::Vector3f n = du.cross(dv);
      const float norm = n.norm();
      if (!(norm > 0.0f)) continue;
      n /= norm;
      const cv::Vec3f& p = points.at<cv::Vec3f>(v, u);
      if (n.dot(Eigen::Vector3f(p[0], p[1], p[2])) > 0) n = -n;
      normals.at<cv::Vec3f>(v, u) = cv::Vec3f(n.x(), n.y(), n.z());
    }
  }
  return normals;
}

// The pixels that may belong to an object: above the plane (lower than
// max_height_m), or every valid pixel without one.
cv::Mat ObjectPixels(const cv::Mat& points, const std::optional<SupportPlane>& plane, const CandidateOptions& o) {
  cv::Mat object(points.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < points.rows; ++v) {
    for (int u = 0; u < points.cols; ++u) {
      const cv::Vec3f& p = points.at<cv::Vec3f>(v, u);
      if (!Valid(p)) continue;
      if (!plane) {
        object.at<uchar>(v, u) = 2;
        continue;
      }
      // 2: above the noise (strong), 1: above weak_height_share of it (weak).
      const double height = plane->Height(Eigen::Vector3d(p[0], p[1], p[2]));
      const double low = o.min_height_m + o.height_quadratic * p[2] * p[2];
      if (height < o.max_height_m) object.at<uchar>(v, u) = height > low ? 2 : height > o.weak_height_share * low;
    }
  }
  // The weak pixels near a strong one join it (an object's foot, a closed laptop's lid).
  const int k = 2 * o.weak_reach_px + 1;
  cv::Mat near_strong;
  cv::dilate(object == 2, near_strong, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
  return ((object == 2) | ((object == 1) & near_strong)) / 255;
}

}  // namespace

void CandidateOptions::Check() const {
  Require(plane_stride_px >= 1, "plane_stride_px", ">= 1");
  Require(plane_inlier_distance_m > 0, "plane_inlier_distance_m", "> 0");
  Require(plane_max_iterations >= 1, "plane_max_iterations", ">= 1");
  Require(max_planes >= 1, "max_planes", ">= 1");
  Require(min_plane_share > 0 && min_plane_share <= 1, "min_plane_share", "in (0, 1]");
  Require(min_plane_up >= 0 && min_plane_up <= 1, "min_plane_up", "in [0, 1]");
  Require(min_table_rise_m > 0, "min_table_rise_m", "> 0");
  Require(min_height_m >= 0, "min_height_m", ">= 0");
  Require(height_quadratic >= 0, "height_quadratic", ">= 0");
  Require(max_height_m > min_height_m, "max_height_m", "> min_height_m");
  Require(weak_height_share >= 0 && weak_height_share <= 1, "weak_height_share", "in [0, 1]");
  Require(weak_reach_px >= 0, "weak_reach_px", ">= 0");
  Require(min_depth_jump_m > 0, "min_depth_jump_m", "> 0");
  Require(depth_jump_relative > 0, "depth_jump_relative", "> 0");
  Require(seam_offset_px >= 1, "seam_offset_px", ">= 1");
  Require(seam_angle_deg >= 0 && seam_angle_deg < 180, "seam_angle_deg", "in [0, 180)");
  Require(colour_edge >= 0, "colour_edge", ">= 0");
  Require(merge_below_px >= 0, "merge_below_px", ">= 0");
  Require(seam_zone_px >= 0, "seam_zone_px", ">= 0");
  Require(min_joined_border >= 0, "min_joined_border", ">= 0");
  Require(min_joined_share >= 0 && min_joined_share <= 1, "min_joined_share", "in [0, 1]");
  Require(min_pixels >= 1, "min_pixels", ">= 1");
  Require(min_extent_m > 0, "min_extent_m", "> 0");
  Require(max_extent_m > min_extent_m, "max_extent_m", "> min_extent_m");
  Require(max_border_share >= 0 && max_border_share <= 1, "max_border_share", "in [0, 1]");
  Require(plane_region_share > 0 && plane_region_share <= 1, "plane_region_share", "in (0, 1]");
  Require(max_off_plane_m >= 0, "max_off_plane_m", ">= 0");
  Require(max_base_height_m > 0, "max_base_height_m", "> 0");
}

namespace {

// Whether `higher` stands over `larger` as a table over the floor around
// it: parallel (within 10 degrees) and at least min_rise_m nearer the
// camera. A laptop's base over the table rises less.
bool TableOver(const SupportPlane& higher, const SupportPlane& larger, double min_rise_m) {
  return higher.normal_in_camera.dot(larger.normal_in_camera) > std::cos(10.0 * M_PI / 180.0) &&
         higher.offset_m + min_rise_m <= larger.offset_m;
}

}  // namespace

SupportPlaneOrReason FindFramePlane(const RgbdFrame& frame, const CandidateOptions& options) {
  options.Check();
  // RANSAC's degenerate samples are expected on a whole frame's depth; PCL would print each.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int v = 0; v < frame.depth_m.rows; v += options.plane_stride_px) {
    for (int u = 0; u < frame.depth_m.cols; u += options.plane_stride_px) {
      const float z = frame.depth_m.at<float>(v, u);
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const Eigen::Vector3f p = frame.intrinsics.Unproject(u, v, z).cast<float>();
      cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
  const size_t total = cloud->size();
  if (total < 100) return {std::nullopt, std::to_string(total) + " depth points in the frame"};
  std::optional<SupportPlane> best;
  std::string seen;
  for (int k = 0; k < options.max_planes && cloud->size() >= 100; ++k) {
    // PCL seeds its generators with a constant; one thread: the same plane on every machine.
    auto model = pcl::make_shared<pcl::SampleConsensusModelPlane<pcl::PointXYZ>>(cloud);
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, options.plane_inlier_distance_m);
    ransac.setMaxIterations(options.plane_max_iterations);
    ransac.setNumberOfThreads(1);
    if (!ransac.computeModel()) break;
    pcl::Indices inliers;
    Eigen::VectorXf coefficients, refined;
    ransac.getInliers(inliers);
    ransac.getModelCoefficients(coefficients);
    model->optimizeModelCoefficients(inliers, coefficients, refined);
    model->selectWithinDistance(refined, options.plane_inlier_distance_m, inliers);
    const double share = static_cast<double>(inliers.size()) / static_cast<double>(total);
    if (share < options.min_plane_share) break;
    const double norm = refined.head<3>().norm();
    const double sign = refined(3) >= 0 ? 1.0 : -1.0;  // the camera's side is the positive one
    SupportPlane plane;
    plane.normal_in_camera = sign * refined.head<3>().cast<double>() / norm;
    plane.offset_m = sign * refined(3) / norm;
    plane.num_inliers = static_cast<int>(inliers.size());
    const double up = -plane.normal_in_camera.y();
    seen += (seen.empty() ? "" : ", ") + std::to_string(static_cast<int>(std::lround(100 * share))) + " % with up " +
            std::to_string(up).substr(0, 4);
    if (up >= options.min_plane_up && (!best || TableOver(plane, *best, options.min_table_rise_m))) best = plane;
    // The next plane among the points this one left.
    std::vector<char> inlier(cloud->size(), 0);
    for (const pcl::index_t i : inliers) inlier[static_cast<size_t>(i)] = 1;
    auto rest = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (size_t i = 0; i < cloud->size(); ++i)
      if (!inlier[i]) rest->push_back((*cloud)[i]);
    cloud = rest;
  }
  if (!best) {
    return {std::nullopt, seen.empty()
                              ? "no plane holds " + std::to_string(std::lround(100 * options.min_plane_share)) +
                                    " % of the frame's depth"
                              : "no plane seen from above (planes: " + seen + ")"};
  }
  return {best, ""};
}

namespace {

// Whether object pixels run from pa to pb (along `step`) without a depth jump.
bool OneSurface(const cv::Mat& points, const cv::Mat& object, cv::Point pa, cv::Point pb, cv::Point step, double jump_m,
                double jump_relative) {
  for (cv::Point p = pa; p != pb; p += step) {
    const float z = points.at<cv::Vec3f>(p)[2], z_next = points.at<cv::Vec3f>(p + step)[2];
    if (!object.at<uchar>(p + step) || std::abs(z_next - z) > std::max(jump_m, jump_relative * z)) return false;
  }
  return true;
}

// Whether a concave vertical seam runs between pixel a and its neighbour b
// (one step along `step`): the normals `offset` pixels out on either side,
// on object pixels reached without a depth jump, turn towards each other by
// more than the angle, across a horizontal step.
bool ConcaveSeam(const cv::Mat& points, const cv::Mat& object, const cv::Mat& normals, const Eigen::Vector3d& up,
                 cv::Point a, cv::Point step, int offset, double min_cos_turn, double jump_m, double jump_relative) {
  const cv::Point pa = a - offset * step, pb = a + (offset + 1) * step;
  const cv::Rect image(0, 0, points.cols, points.rows);
  if (!image.contains(pa) || !image.contains(pb) || !object.at<uchar>(pa) || !object.at<uchar>(pb)) return false;
  const cv::Vec3f na = normals.at<cv::Vec3f>(pa), nb = normals.at<cv::Vec3f>(pb);
  if (!std::isfinite(na[0]) || !std::isfinite(nb[0])) return false;
  if (na.dot(nb) > min_cos_turn) return false;
  const cv::Vec3f d = points.at<cv::Vec3f>(pb) - points.at<cv::Vec3f>(pa);
  const double length = cv::norm(d);
  if (!(length > 0)) return false;
  if (std::abs(up.dot(Eigen::Vector3d(d[0], d[1], d[2])) / length) > 0.5) return false;  // a horizontal seam
  if ((nb - na).dot(d) >= 0) return false;  // convex surfaces turn away from each other, concave ones towards
  return OneSurface(points, object, pa, pb, step, jump_m, jump_relative);
}

// The chromaticity (ChromaImage) change across the link from pixel a to
// a + step: between the pixels `offset` out on either side, past the
// blended pixels of an edge; -1 where either is no object pixel or a depth
// jump lies between them.
double ChromaChange(const cv::Mat& points, const cv::Mat& object, const cv::Mat& chroma, cv::Point a, cv::Point step,
                    int offset, double jump_m, double jump_relative) {
  const cv::Point pa = a - offset * step, pb = a + (offset + 1) * step;
  const cv::Rect image(0, 0, points.cols, points.rows);
  if (!image.contains(pa) || !image.contains(pb) || !object.at<uchar>(pa) || !object.at<uchar>(pb)) return -1;
  if (!OneSurface(points, object, pa, pb, step, jump_m, jump_relative)) return -1;
  return cv::norm(chroma.at<cv::Vec2f>(pa) - chroma.at<cv::Vec2f>(pb));
}

// Whether a colour edge runs between pixel a and a + step: the
// chromaticity changes by more than min_change across the link (two pixels
// out on either side), and changes more between a and a + step than between the
// pixels just before and just after (the edge is one link thick, where the
// colour changes fastest).
bool ColourEdge(const cv::Mat& points, const cv::Mat& object, const cv::Mat& chroma, cv::Point a, cv::Point step,
                double min_change, double jump_m, double jump_relative) {
  constexpr int kOffset = 2;
  if (ChromaChange(points, object, chroma, a, step, kOffset, jump_m, jump_relative) <= min_change) return false;
  const auto change = [&](cv::Point p) {  // between p and p + step, 0 off the object
    const cv::Point q = p + step;
    const cv::Rect image(0, 0, object.cols, object.rows);
    if (!image.contains(p) || !image.contains(q) || !object.at<uchar>(p) || !object.at<uchar>(q)) return 0.0;
    return cv::norm(chroma.at<cv::Vec2f>(p) - chroma.at<cv::Vec2f>(q));
  };
  const double here = change(a);
  return here >= change(a - step) && here > change(a + step);
}

// How two neighbouring object pixels relate. A colour edge parts as a seam
// does, but makes no seam zone (LabelObjectPixels): it is one link thick.
enum class Link { kJoined, kDepthJump, kSeam, kColourEdge };

// The links between neighbouring object pixels: joined where depth is
// continuous and neither a concave vertical seam nor a colour edge runs
// between them.
class PixelLinks {
 public:
  PixelLinks(const cv::Mat& points, const cv::Mat& object, const cv::Mat& normals,
             const std::optional<SupportPlane>& plane, const CandidateOptions& o)
      : points_(points),
        object_(object),
        normals_(normals),
        o_(o),
        use_seams_(plane && o.seam_angle_deg > 0 && !normals.empty()),
        min_cos_(std::cos(o.seam_angle_deg * M_PI / 180.0)),
        up_(plane ? plane->normal_in_camera : Eigen::Vector3d::Zero()) {
    // Every stage asks for the links to the right and below, some several
    // times: they are computed once.
    right_ = cv::Mat(object.size(), CV_8U, cv::Scalar(0));
    down_ = cv::Mat(object.size(), CV_8U, cv::Scalar(0));
    ForEachLink([&](cv::Point a, cv::Point step, uchar& link) { link = static_cast<uchar>(Compute(a, step)); });
  }

  // Joined links across which a colour edge runs (ColourEdge; `chroma`
  // as ChromaImage) become colour edges.
  void AddColourEdges(const cv::Mat& chroma, double min_change) {
    ForEachLink([&](cv::Point a, cv::Point step, uchar& link) {
      if (static_cast<Link>(link) == Link::kJoined &&
          ColourEdge(points_, object_, chroma, a, step, min_change, o_.min_depth_jump_m, o_.depth_jump_relative)) {
        link = static_cast<uchar>(Link::kColourEdge);
      }
    });
  }

  // a and b = a + step (one of the four neighbours) are object pixels.
  Link Between(cv::Point a, cv::Point step) const {
    if (step == cv::Point(1, 0)) return static_cast<Link>(right_.at<uchar>(a));
    if (step == cv::Point(0, 1)) return static_cast<Link>(down_.at<uchar>(a));
    if (step == cv::Point(-1, 0)) return static_cast<Link>(right_.at<uchar>(a + step));
    return static_cast<Link>(down_.at<uchar>(a + step));
  }

 private:
  // Calls f(a, step, link) for the link from every object pixel a to its
  // object neighbour to the right and below.
  template <typename F>
  void ForEachLink(const F& f) {
    for (int v = 0; v < object_.rows; ++v) {
      for (int u = 0; u < object_.cols; ++u) {
        if (!object_.at<uchar>(v, u)) continue;
        if (u + 1 < object_.cols && object_.at<uchar>(v, u + 1))
          f(cv::Point(u, v), cv::Point(1, 0), right_.at<uchar>(v, u));
        if (v + 1 < object_.rows && object_.at<uchar>(v + 1, u))
          f(cv::Point(u, v), cv::Point(0, 1), down_.at<uchar>(v, u));
      }
    }
  }

  Link Compute(cv::Point a, cv::Point step) const {
    const cv::Point b = a + step;
    const float z = points_.at<cv::Vec3f>(a)[2];
    if (std::abs(points_.at<cv::Vec3f>(b)[2] - z) > std::max(o_.min_depth_jump_m, o_.depth_jump_relative * z)) {
      return Link::kDepthJump;
    }
    if (use_seams_ && ConcaveSeam(points_, object_, normals_, up_, a, step, o_.seam_offset_px, min_cos_,
                                  o_.min_depth_jump_m, o_.depth_jump_relative)) {
      return Link::kSeam;
    }
    return Link::kJoined;
  }

  const cv::Mat &points_, &object_, &normals_;
  const CandidateOptions& o_;
  bool use_seams_;
  double min_cos_;
  Eigen::Vector3d up_;
  cv::Mat right_, down_;  // the Link to (u + 1, v) and to (u, v + 1), 0 where either is no object pixel
};

// The pixels either side of a concave vertical seam (CV_8U, 1 there).
cv::Mat SeamPixels(const cv::Mat& object, const PixelLinks& links) {
  cv::Mat seam(object.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < object.rows; ++v) {
    for (int u = 0; u < object.cols; ++u) {
      if (!object.at<uchar>(v, u)) continue;
      for (const cv::Point step : {cv::Point(1, 0), cv::Point(0, 1)}) {
        const cv::Point b(u + step.x, v + step.y);
        if (b.x >= object.cols || b.y >= object.rows || !object.at<uchar>(b)) continue;
        if (links.Between({u, v}, step) == Link::kSeam) seam.at<uchar>(v, u) = seam.at<uchar>(b) = 1;
      }
    }
  }
  return seam;
}

// The pixel sets of `core` (object pixels away from seams): joined where linked.
void JoinCore(const cv::Mat& core, const PixelLinks& links, PixelSets& sets) {
  const int w = core.cols;
  for (int v = 0; v < core.rows; ++v) {
    for (int u = 0; u < w; ++u) {
      if (!core.at<uchar>(v, u)) continue;
      for (const cv::Point step : {cv::Point(1, 0), cv::Point(0, 1)}) {
        const cv::Point b(u + step.x, v + step.y);
        if (b.x >= w || b.y >= core.rows || !core.at<uchar>(b)) continue;
        if (links.Between({u, v}, step) == Link::kJoined) sets.Union(v * w + u, b.y * w + b.x);
      }
    }
  }
}

// Grows the core's sets into the other object pixels along joined links,
// breadth first (a pixel goes to the set that reaches it first); `label`
// holds each pixel's set root or -1.
void GrowIntoRim(const cv::Mat& object, const PixelLinks& links, std::vector<int>& label) {
  const int w = object.cols, h = object.rows;
  std::vector<int> queue;
  for (int i = 0; i < w * h; ++i)
    if (label[static_cast<size_t>(i)] >= 0) queue.push_back(i);
  for (size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const cv::Point a(i % w, i / w);
    for (const cv::Point step : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)}) {
      const cv::Point b = a + step;
      if (b.x < 0 || b.y < 0 || b.x >= w || b.y >= h || !object.at<uchar>(b)) continue;
      const int j = b.y * w + b.x;
      if (label[static_cast<size_t>(j)] >= 0 || links.Between(a, step) != Link::kJoined) continue;
      label[static_cast<size_t>(j)] = label[static_cast<size_t>(i)];
      queue.push_back(j);
    }
  }
}

// Links between every two neighbouring sets: joined ones and seams.
struct SharedBorder {
  int joined = 0, seam = 0;
};
std::map<std::pair<int, int>, SharedBorder> SharedBorders(const cv::Mat& object, const PixelLinks& links,
                                                          const std::vector<int>& label) {
  const int w = object.cols, h = object.rows;
  std::map<std::pair<int, int>, SharedBorder> shared;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int a = label[static_cast<size_t>(v * w + u)];
      if (a < 0) continue;
      for (const cv::Point step : {cv::Point(1, 0), cv::Point(0, 1)}) {
        const cv::Point p(u + step.x, v + step.y);
        if (p.x >= w || p.y >= h) continue;
        const int b = label[static_cast<size_t>(p.y * w + p.x)];
        if (b < 0 || b == a) continue;
        const Link link = links.Between({u, v}, step);
        if (link == Link::kDepthJump) continue;
        SharedBorder& border = shared[{std::min(a, b), std::max(a, b)}];
        (link == Link::kJoined ? border.joined : border.seam) += 1;
      }
    }
  }
  return shared;
}

// Merges each set smaller than merge_below_px into the neighbour it shares
// most border with (pieces between seams), smallest first; `label` holds
// each pixel's set or -1.
void MergeSmallPieces(const cv::Mat& object, const PixelLinks& links, const CandidateOptions& o,
                      std::vector<int>& label) {
  std::map<int, int> size;
  for (const int l : label)
    if (l >= 0) ++size[l];
  const auto shared = SharedBorders(object, links, label);
  PixelSets sets(object.cols * object.rows);  // over the sets' ids (pixel indices of their roots)
  std::vector<int> roots;
  for (const auto& [root, count] : size) roots.push_back(root);
  std::sort(roots.begin(), roots.end(),
            [&](int a, int b) { return size[a] < size[b] || (size[a] == size[b] && a < b); });
  for (const int root : roots) {
    if (size[root] >= o.merge_below_px) break;
    if (sets.Find(root) != root) continue;  // already merged into by a smaller one: it is part of that now
    std::map<int, int> contact;
    for (const auto& [pair, border] : shared) {
      const int a = sets.Find(pair.first), b = sets.Find(pair.second);
      if (a == b || (a != root && b != root)) continue;
      contact[a == root ? b : a] += border.joined + border.seam;
    }
    if (contact.empty()) continue;
    const auto best = std::max_element(contact.begin(), contact.end(), [](const auto& x, const auto& y) {
      return x.second < y.second || (x.second == y.second && x.first > y.first);
    });
    sets.Union(root, best->first);
  }
  for (int& l : label)
    if (l >= 0) l = sets.Find(l);
}

// Joins sets that a seam does not truly part: those whose shared border is
// mostly joined links (a bottle's neck, whose sides meet the shoulder in a
// seam and whose front runs smoothly onto it).
void JoinUnpartedPieces(const cv::Mat& object, const PixelLinks& links, const CandidateOptions& o,
                        std::vector<int>& label) {
  PixelSets sets(object.cols * object.rows);
  for (const auto& [pair, border] : SharedBorders(object, links, label)) {
    if (border.joined >= o.min_joined_border && border.joined >= o.min_joined_share * (border.joined + border.seam)) {
      sets.Union(pair.first, pair.second);
    }
  }
  for (int& l : label)
    if (l >= 0) l = sets.Find(l);
}

// The diagonal of the 2nd-98th percentile box of points (3xN) along the axes.
double PercentileExtent(const Eigen::Matrix3Xd& points, const Eigen::Matrix3d& axes) {
  const Eigen::Matrix3Xd local = axes * points;
  const Eigen::Index n = local.cols();
  double squared = 0.0;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> values(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) values[static_cast<size_t>(i)] = local(k, i);
    const auto at = [&](double q) {
      const auto it = values.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(n - 1));
      std::nth_element(values.begin(), it, values.end());
      return *it;
    };
    const double low = at(0.02), high = at(0.98);
    squared += (high - low) * (high - low);
  }
  return std::sqrt(squared);
}

// Rows: two horizontal axes and the plane's normal (the camera's axes without a plane).
Eigen::Matrix3d ExtentAxes(const std::optional<SupportPlane>& plane) {
  if (!plane) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d n = plane->normal_in_camera;
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  Eigen::Matrix3d axes;
  axes.row(0) = a.transpose();
  axes.row(1) = b.transpose();
  axes.row(2) = n.transpose();
  return axes;
}

// The outline of the plane's visible extent in its own 2D frame (the rows
// 0 and 1 of `axes`): the convex hull of the largest connected region of
// its pixels (every plane_stride_px-th) and of the regions at least
// plane_region_share as large, not of the lines where walls and cupboards
// far behind cross the plane's height.
std::vector<cv::Point2f> PlaneHull(const cv::Mat& points, const SupportPlane& plane, const Eigen::Matrix3d& axes,
                                   const CandidateOptions& o) {
  const int stride = o.plane_stride_px;
  cv::Mat on_plane((points.rows + stride - 1) / stride, (points.cols + stride - 1) / stride, CV_8U, cv::Scalar(0));
  for (int v = 0; v < points.rows; v += stride) {
    for (int u = 0; u < points.cols; u += stride) {
      const cv::Vec3f& p = points.at<cv::Vec3f>(v, u);
      if (Valid(p) && std::abs(plane.Height(Eigen::Vector3d(p[0], p[1], p[2]))) <= o.plane_inlier_distance_m)
        on_plane.at<uchar>(v / stride, u / stride) = 1;
    }
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(on_plane, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int k = 1; k < n; ++k)
    if (largest == 0 || stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = k;
  // Other large regions are the table too, parted by an object lying across it.
  std::vector<char> in_hull(static_cast<size_t>(n), 0);
  for (int k = 1; k < n && largest > 0; ++k) {
    in_hull[static_cast<size_t>(k)] =
        stats.at<int>(k, cv::CC_STAT_AREA) >= o.plane_region_share * stats.at<int>(largest, cv::CC_STAT_AREA);
  }
  std::vector<cv::Point2f> region, hull;
  for (int v = 0; v < labels.rows && largest > 0; ++v) {
    for (int u = 0; u < labels.cols; ++u) {
      if (!in_hull[static_cast<size_t>(labels.at<int32_t>(v, u))]) continue;
      const cv::Vec3f& p = points.at<cv::Vec3f>(v * stride, u * stride);
      const Eigen::Vector3d local = axes * Eigen::Vector3d(p[0], p[1], p[2]);
      region.emplace_back(static_cast<float>(local.x()), static_cast<float>(local.y()));
    }
  }
  if (region.size() >= 3) cv::convexHull(region, hull);
  return hull;
}

// How far outside the hull the candidate's median point stands, metres
// (negative inside).
double OutsideHull(const std::vector<cv::Point2f>& hull, const Eigen::Matrix3Xd& points, const Eigen::Matrix3d& axes) {
  if (hull.size() < 3) return 0.0;
  const Eigen::Matrix3Xd local = axes * points;
  std::vector<double> a, b;
  for (Eigen::Index i = 0; i < local.cols(); ++i) {
    a.push_back(local(0, i));
    b.push_back(local(1, i));
  }
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const cv::Point2f centre(static_cast<float>(median(a)), static_cast<float>(median(b)));
  return -cv::pointPolygonTest(hull, centre, true);
}

// The height above the plane of the candidate's lowest points (their 2nd
// percentile), metres; 0 without a plane.
double BaseHeight(const std::optional<SupportPlane>& plane, const Eigen::Matrix3Xd& points) {
  if (!plane || points.cols() == 0) return 0.0;
  std::vector<double> heights(static_cast<size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) heights[static_cast<size_t>(i)] = plane->Height(points.col(i));
  const auto at = heights.begin() + static_cast<std::ptrdiff_t>(0.02 * static_cast<double>(heights.size() - 1));
  std::nth_element(heights.begin(), at, heights.end());
  return *at;
}

// Every object pixel's set (the index of its root pixel, -1 for other
// pixels): joined away from seams, grown into the pixels next to them,
// small pieces merged and pieces a seam does not part joined.
std::vector<int> LabelObjectPixels(const cv::Mat& object, const cv::Mat& normals, const PixelLinks& links,
                                   const CandidateOptions& options) {
  const int w = object.cols, h = object.rows;
  // The core: object pixels away from seams, so that objects that touch
  // where the seam ends (two cans' lids) come apart too.
  cv::Mat core = object.clone();
  if (options.seam_zone_px > 0 && !normals.empty()) {
    cv::Mat zone;
    const int k = 2 * options.seam_zone_px + 1;
    cv::dilate(SeamPixels(object, links), zone, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
    core.setTo(0, zone);
  }
  PixelSets sets(w * h);
  JoinCore(core, links, sets);
  std::vector<int> label(static_cast<size_t>(w * h), -1);
  for (int i = 0; i < w * h; ++i)
    if (core.at<uchar>(i / w, i % w)) label[static_cast<size_t>(i)] = sets.Find(i);
  GrowIntoRim(object, links, label);
  MergeSmallPieces(object, links, options, label);
  JoinUnpartedPieces(object, links, options, label);
  return label;
}

// The pixels of each set of at least kSpeckPixels, in raster order of their first pixel.
std::vector<std::vector<int>> SetPixels(const std::vector<int>& label) {
  std::map<int, int> size;
  for (const int l : label)
    if (l >= 0) ++size[l];
  std::map<int, int> order;  // root -> index
  std::vector<std::vector<int>> pixels;
  for (size_t i = 0; i < label.size(); ++i) {
    const int root = label[i];
    if (root < 0 || size[root] < kSpeckPixels) continue;
    const auto [it, added] = order.emplace(root, static_cast<int>(pixels.size()));
    if (added) pixels.emplace_back();
    pixels[static_cast<size_t>(it->second)].push_back(static_cast<int>(i));
  }
  return pixels;
}

// What is known of one set before it is kept or rejected.
struct MeasuredSet {
  Eigen::Matrix3Xd points_in_camera;
  cv::Rect box;
  double extent_m = 0.0;
  OutlineCount outline;
};

MeasuredSet MeasureSet(const std::vector<int>& set, const cv::Mat& points, const Eigen::Matrix3d& axes) {
  const int w = points.cols;
  MeasuredSet m;
  m.points_in_camera.resize(3, static_cast<Eigen::Index>(set.size()));
  cv::Mat mask(points.size(), CV_8U, cv::Scalar(0));
  std::vector<cv::Point> pixels;
  pixels.reserve(set.size());
  for (size_t k = 0; k < set.size(); ++k) {
    const cv::Vec3f& p = points.at<cv::Vec3f>(set[k] / w, set[k] % w);
    m.points_in_camera.col(static_cast<Eigen::Index>(k)) = Eigen::Vector3d(p[0], p[1], p[2]);
    mask.at<uchar>(set[k] / w, set[k] % w) = 1;
    pixels.emplace_back(set[k] % w, set[k] / w);
  }
  m.extent_m = PercentileExtent(m.points_in_camera, axes);
  m.outline = CountOutline(mask, pixels);
  m.box = cv::boundingRect(mask);
  return m;
}

std::string Metres(double value) { return std::to_string(value).substr(0, 5) + " m"; }

// Why a set is no candidate ("" when it is one).
std::string RejectionReason(const MeasuredSet& m, int num_pixels, const std::optional<SupportPlane>& plane,
                            const std::vector<cv::Point2f>& hull, const Eigen::Matrix3d& axes,
                            const CandidateOptions& o) {
  if (num_pixels < o.min_pixels) {
    return std::to_string(num_pixels) + " pixels (fewer than " + std::to_string(o.min_pixels) + ")";
  }
  if (m.extent_m < o.min_extent_m)
    return "extent " + Metres(m.extent_m) + " (smaller than " + Metres(o.min_extent_m) + ")";
  if (m.extent_m > o.max_extent_m)
    return "extent " + Metres(m.extent_m) + " (larger than " + Metres(o.max_extent_m) + ")";
  if (m.outline.BorderShare() > o.max_border_share) {
    return std::to_string(std::lround(100 * m.outline.BorderShare())) + " % of the outline on the image border";
  }
  if (const double outside = OutsideHull(hull, m.points_in_camera, axes); outside > o.max_off_plane_m) {
    return "not on the plane: " + Metres(outside) + " beyond its visible extent";
  }
  if (const double base = BaseHeight(plane, m.points_in_camera); base > o.max_base_height_m) {
    return "its lowest points " + Metres(base) + " above the plane (higher than " + Metres(o.max_base_height_m) + ")";
  }
  return "";
}

}  // namespace

OutlineCount CountOutline(const cv::Mat& mask, const std::vector<cv::Point>& pixels) {
  const int w = mask.cols, h = mask.rows;
  OutlineCount count;
  for (const cv::Point& p : pixels) {
    const int u = p.x, v = p.y;
    const bool border = u == 0 || v == 0 || u == w - 1 || v == h - 1;
    count.outline_pixels += border || !mask.at<uchar>(v, u - 1) || !mask.at<uchar>(v, u + 1) ||
                            !mask.at<uchar>(v - 1, u) || !mask.at<uchar>(v + 1, u);
    count.border_pixels += border;
  }
  return count;
}

double CandidateExtent(const Eigen::Matrix3Xd& points_in_camera, const std::optional<SupportPlane>& plane) {
  return PercentileExtent(points_in_camera, ExtentAxes(plane));
}

namespace {

// What both of FindCandidatesAndColourSplit's segmentations share.
struct PreparedFrame {
  std::optional<SupportPlane> plane;
  std::string plane_reason;
  cv::Mat points, object, normals;
  Eigen::Matrix3d axes;
  std::vector<cv::Point2f> hull;
};

PreparedFrame PrepareFrame(const RgbdFrame& frame, const CandidateOptions& options) {
  options.Check();
  frame.Check();
  PreparedFrame f;
  SupportPlaneOrReason plane = FindFramePlane(frame, options);
  f.plane = plane.plane;
  f.plane_reason = plane.reason;
  // Holes filled for the segmentation only: the masks keep the filled
  // pixels, which have no depth for the estimator (it skips them).
  f.points = PointImage(frame, options.fill_holes ? FillSmallHoles(frame.depth_m, 2, 16) : frame.depth_m);
  f.object = ObjectPixels(f.points, f.plane, options);
  if (f.plane && options.seam_angle_deg > 0) f.normals = NormalImage(f.points);
  f.axes = ExtentAxes(f.plane);
  if (f.plane) f.hull = PlaneHull(f.points, *f.plane, f.axes, options);
  return f;
}

// The candidates of the object pixels joined by `links`.
CandidateSegmentation Segment(const PreparedFrame& f, const PixelLinks& links, const CandidateOptions& options) {
  CandidateSegmentation out;
  out.plane = f.plane;
  out.plane_reason = f.plane_reason;
  const std::vector<std::vector<int>> pixels = SetPixels(LabelObjectPixels(f.object, f.normals, links, options));
  out.ids = cv::Mat(f.points.size(), CV_32SC1, cv::Scalar(kNoInstance));
  for (const std::vector<int>& set : pixels) {
    const MeasuredSet m = MeasureSet(set, f.points, f.axes);
    const int n = static_cast<int>(set.size());
    const std::string reason = RejectionReason(m, n, f.plane, f.hull, f.axes, options);
    if (!reason.empty()) {
      out.rejected.push_back({n, m.box, m.extent_m, reason});
      continue;
    }
    Candidate c;
    c.id = static_cast<int32_t>(out.candidates.size()) + 1;
    c.num_pixels = n;
    c.box = m.box;
    c.extent_m = m.extent_m;
    c.border_share = m.outline.BorderShare();
    c.outline_pixels = m.outline.outline_pixels;
    c.border_pixels = m.outline.border_pixels;
    for (const int i : set) out.ids.at<int32_t>(i / f.points.cols, i % f.points.cols) = c.id;
    out.candidates.push_back(c);
  }
  return out;
}

}  // namespace

CandidateSegmentation FindCandidates(const RgbdFrame& frame, const CandidateOptions& options) {
  return FindCandidatesAndColourSplit(frame, options, 0.0).plain;
}

CandidatePair FindCandidatesAndColourSplit(const RgbdFrame& frame, const CandidateOptions& options,
                                           double colour_edge) {
  if (!(colour_edge >= 0)) throw std::invalid_argument("FindCandidatesAndColourSplit: colour_edge must be >= 0");
  const PreparedFrame f = PrepareFrame(frame, options);
  PixelLinks links(f.points, f.object, f.normals, f.plane, options);
  // The chromaticity does not depend on the threshold: one image for both.
  const cv::Mat chroma = ChromaImage(frame, std::max(options.colour_edge, colour_edge));
  if (options.colour_edge > 0 && !chroma.empty()) links.AddColourEdges(chroma, options.colour_edge);
  CandidatePair pair;
  pair.plain = Segment(f, links, options);
  if (colour_edge <= 0 || chroma.empty()) return pair;
  links.AddColourEdges(chroma, colour_edge);
  pair.colour_split = Segment(f, links, options);
  return pair;
}

std::map<std::pair<size_t, size_t>, int> NeighbouringCandidates(const cv::Mat& ids, const cv::Mat& depth_m,
                                                                double max_gap_m) {
  std::map<std::pair<size_t, size_t>, int> shared;
  const auto add = [&](int32_t a, int32_t b, float za, float zb) {
    if (a == kNoInstance || b == kNoInstance || a == b || !(std::abs(za - zb) <= max_gap_m)) return;
    const size_t i = static_cast<size_t>(std::min(a, b) - 1), j = static_cast<size_t>(std::max(a, b) - 1);
    ++shared[{i, j}];
  };
  for (int v = 0; v < ids.rows; ++v) {
    for (int u = 0; u < ids.cols; ++u) {
      const int32_t a = ids.at<int32_t>(v, u);
      if (a == kNoInstance) continue;
      const float z = depth_m.at<float>(v, u);
      for (int d = 1; d <= 2; ++d) {
        if (u + d < ids.cols) add(a, ids.at<int32_t>(v, u + d), z, depth_m.at<float>(v, u + d));
        if (v + d < ids.rows) add(a, ids.at<int32_t>(v + d, u), z, depth_m.at<float>(v + d, u));
      }
    }
  }
  return shared;
}

CandidateSegmentation CandidatesChangedBy(const CandidateSegmentation& split, const CandidateSegmentation& c) {
  std::vector<std::map<int32_t, int>> in_plain(c.candidates.size());  // split ids and pixels in each plain candidate
  for (int v = 0; v < c.ids.rows; ++v) {
    for (int u = 0; u < c.ids.cols; ++u) {
      const int32_t k = c.ids.at<int32_t>(v, u);
      if (k != kNoInstance) ++in_plain[static_cast<size_t>(k - 1)][split.ids.at<int32_t>(v, u)];
    }
  }
  std::vector<bool> same(split.candidates.size() + 1, false);
  for (size_t k = 0; k < c.candidates.size(); ++k) {
    const auto& ids = in_plain[k];
    if (ids.size() != 1 || ids.begin()->first == kNoInstance) continue;
    const int32_t id = ids.begin()->first;
    same[static_cast<size_t>(id)] =
        split.candidates[static_cast<size_t>(id - 1)].num_pixels == c.candidates[k].num_pixels;
  }
  CandidateSegmentation out;
  out.plane = split.plane;
  out.plane_reason = split.plane_reason;
  std::vector<int32_t> new_id(split.candidates.size() + 1, kNoInstance);
  for (const Candidate& candidate : split.candidates) {
    if (same[static_cast<size_t>(candidate.id)]) continue;
    out.candidates.push_back(candidate);
    out.candidates.back().id = new_id[static_cast<size_t>(candidate.id)] = static_cast<int32_t>(out.candidates.size());
  }
  out.ids = cv::Mat(split.ids.size(), CV_32SC1, cv::Scalar(kNoInstance));
  for (int v = 0; v < split.ids.rows; ++v) {
    for (int u = 0; u < split.ids.cols; ++u) {
      const int32_t id = split.ids.at<int32_t>(v, u);
      if (id != kNoInstance) out.ids.at<int32_t>(v, u) = new_id[static_cast<size_t>(id)];
    }
  }
  return out;
}

}  // namespace gcasp
