#include "gcasp/qa/inspect.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "gcasp/core/backproject.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/nocs.h"
#include "gcasp/core/output_path.h"
#include "gcasp/core/progress.h"
#include "gcasp/core/statistics.h"
#include "gcasp/mesh/mesh_io.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

using nlohmann::json;

// A distinct colour per instance index (RGB).
cv::Vec3b InstanceColor(size_t index) {
  static const cv::Vec3b kPalette[] = {{230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},  {245, 130, 48},
                                       {145, 30, 180}, {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {250, 190, 212}};
  return kPalette[index % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

// The instance's points with the colour of their pixels.
void WritePointCloud(const fs::path& path, const BackprojectedPoints& points, const cv::Mat& color) {
  Eigen::Matrix<uint8_t, 3, Eigen::Dynamic> colors(3, points.points_in_camera.cols());
  for (Eigen::Index i = 0; i < colors.cols(); ++i) {
    const Eigen::Vector2i& px = points.pixels[i];
    const cv::Vec3b rgb = color.empty() ? cv::Vec3b(200, 200, 200) : color.at<cv::Vec3b>(px.y(), px.x());
    colors.col(i) << rgb[0], rgb[1], rgb[2];
  }
  WritePointCloudPly(path, points.points_in_camera, colors);
}

cv::Mat MakeOverlay(const RgbdFrame& frame, const std::vector<InstanceReport>& reports) {
  cv::Mat rgb = frame.color.empty() ? cv::Mat(frame.depth_m.size(), CV_8UC3, cv::Scalar::all(64)) : frame.color.clone();
  cv::Mat tinted = rgb.clone();
  for (size_t k = 0; k < frame.instances.size(); ++k) {
    const cv::Vec3b c = InstanceColor(k);
    tinted.setTo(cv::Scalar(c[0], c[1], c[2]), frame.InstanceMask(frame.instances[k].instance_id));
  }
  cv::Mat overlay;
  cv::addWeighted(rgb, 0.5, tinted, 0.5, 0.0, overlay);
  for (size_t k = 0; k < frame.instances.size(); ++k) {
    const InstanceAnnotation& instance = frame.instances[k];
    const cv::Rect box = cv::boundingRect(frame.InstanceMask(instance.instance_id));
    const cv::Vec3b c = InstanceColor(k);
    const cv::Scalar color(c[0], c[1], c[2]);
    cv::rectangle(overlay, box, color, 2);
    std::string label = std::to_string(instance.instance_id) + " " + std::string(Name(instance.category));
    if (k < reports.size()) label += " n=" + std::to_string(reports[k].num_valid_points);
    const cv::Point origin(box.x, std::max(12, box.y - 4));
    cv::putText(overlay, label, origin, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3);
    cv::putText(overlay, label, origin, cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1);
  }
  cv::Mat bgr;
  cv::cvtColor(overlay, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

json ToJson(const InstanceReport& r) {
  json j = {{"instance_id", r.instance_id},
            {"category", std::string(Name(r.category))},
            {"num_mask_pixels", r.num_mask_pixels},
            {"num_valid_points", r.num_valid_points},
            {"depth_min_m", r.depth_min_m},
            {"depth_median_m", r.depth_median_m},
            {"depth_max_m", r.depth_max_m},
            {"centroid_in_camera_m", {r.centroid_in_camera.x(), r.centroid_in_camera.y(), r.centroid_in_camera.z()}},
            {"extent_in_camera_m", {r.extent_in_camera.x(), r.extent_in_camera.y(), r.extent_in_camera.z()}},
            {"too_few_points", r.too_few_points}};
  if (r.gt_coord_depth_median_m) j["gt_coord_depth_median_m"] = *r.gt_coord_depth_median_m;
  return j;
}

json ToJson(const FrameReport& r) {
  json j = {{"name", r.name}, {"ok", r.ok}};
  if (!r.ok) {
    j["error"] = r.error;
    return j;
  }
  j["problems"] = r.problems;
  j["valid_depth_fraction"] = r.valid_depth_fraction;
  j["num_ground_truth"] = r.num_ground_truth;
  j["instances"] = json::array();
  for (const InstanceReport& instance : r.instances) j["instances"].push_back(ToJson(instance));
  return j;
}

FrameReport InspectFrame(const FrameData& data, const InspectOptions& options) {
  const RgbdFrame& frame = data.frame;
  FrameReport report;
  report.name = frame.name;
  report.ok = true;
  report.problems = data.problems;
  report.num_ground_truth = static_cast<int>(data.ground_truth.size());
  report.valid_depth_fraction = static_cast<double>(cv::countNonZero(frame.depth_m > 0.0f)) / frame.depth_m.total();
  const fs::path frame_dir = options.output_dir / FrameOutputPath(frame.name);
  for (const InstanceAnnotation& instance : frame.instances) {
    InstanceReport r;
    r.instance_id = instance.instance_id;
    r.category = instance.category;
    const BackprojectedPoints points = BackprojectInstance(frame, instance.instance_id);
    r.num_valid_points = static_cast<int>(points.points_in_camera.cols());
    r.num_mask_pixels = r.num_valid_points + points.num_invalid;
    r.too_few_points = r.num_valid_points < options.min_valid_points;
    if (r.num_valid_points > 0) {
      const Eigen::VectorXd z = points.points_in_camera.row(2).transpose();
      r.depth_min_m = z.minCoeff();
      r.depth_max_m = z.maxCoeff();
      r.depth_median_m = Median(std::vector<double>(z.data(), z.data() + z.size()));
      r.centroid_in_camera = points.points_in_camera.rowwise().mean();
      r.extent_in_camera = points.points_in_camera.rowwise().maxCoeff() - points.points_in_camera.rowwise().minCoeff();
      if (options.write_point_clouds) {
        WritePointCloud(
            frame_dir / "objects" /
                (std::to_string(instance.instance_id) + "_" + std::string(Name(instance.category)) + ".ply"),
            points, frame.color);
      }
    }
    for (const ObjectPose& gt : data.ground_truth) {
      if (gt.instance_id != instance.instance_id) continue;
      const std::vector<double> residuals = CoordDepthResiduals(data, gt);
      if (!residuals.empty()) r.gt_coord_depth_median_m = Median(residuals);
    }
    if (r.too_few_points) {
      report.problems.push_back("instance " + std::to_string(r.instance_id) + " (" + std::string(Name(r.category)) +
                                ") has only " + std::to_string(r.num_valid_points) + " valid depth points");
    }
    report.instances.push_back(r);
  }
  if (options.write_overlay) {
    WriteImageAtomically(frame_dir / "overlay.png", MakeOverlay(frame, report.instances));
  }
  WriteTextAtomically(frame_dir / "report.json", ToJson(report).dump(2) + "\n");
  return report;
}

}  // namespace

void InspectOptions::Check() const {
  if (output_dir.empty()) throw std::invalid_argument("InspectOptions.output_dir is empty");
  if (min_valid_points < 0) throw std::invalid_argument("InspectOptions.min_valid_points must be >= 0");
  if (max_frames < 0) throw std::invalid_argument("InspectOptions.max_frames must be >= 0");
}

std::vector<double> CoordDepthResiduals(const FrameData& data, const ObjectPose& ground_truth) {
  std::vector<double> residuals;
  if (data.nocs_coord.empty()) return residuals;
  const RgbdFrame& frame = data.frame;
  const BackprojectedPoints points = BackprojectInstance(frame, ground_truth.instance_id);
  for (Eigen::Index i = 0; i < points.points_in_camera.cols(); ++i) {
    const Eigen::Vector2i& px = points.pixels[i];
    const cv::Vec3f c = data.nocs_coord.at<cv::Vec3f>(px.y(), px.x());
    if (c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.0f) continue;  // no coordinate
    const Eigen::Vector3d in_object = ObjectFromNocsColor(Eigen::Vector3d(c[0], c[1], c[2]));
    residuals.push_back((ground_truth.camera_from_object * in_object - points.points_in_camera.col(i)).norm());
  }
  return residuals;
}

InspectSummary InspectDataset(const Dataset& dataset, const InspectOptions& options) {
  options.Check();
  InspectSummary summary;
  size_t num_frames = dataset.NumFrames();
  if (options.max_frames > 0) num_frames = std::min<size_t>(num_frames, options.max_frames);
  Progress progress("inspect", num_frames);
  for (size_t i = 0; i < num_frames; ++i) {
    FrameReport report;
    try {
      report = InspectFrame(dataset.ReadFrame(i), options);
      summary.num_instances += static_cast<int>(report.instances.size());
    } catch (const std::exception& e) {
      report.name = dataset.FrameName(i);
      report.ok = false;
      report.error = e.what();
      ++summary.num_failed_frames;
      LOG(ERROR) << "frame " << report.name << ": " << e.what();
    }
    summary.frames.push_back(std::move(report));
    progress.Advance(1, summary.frames.back().name);
  }
  json all = {{"dataset", dataset.Describe()},
              {"num_frames", summary.frames.size()},
              {"num_failed_frames", summary.num_failed_frames},
              {"num_instances", summary.num_instances},
              {"frames", json::array()}};
  for (const FrameReport& report : summary.frames) all["frames"].push_back(ToJson(report));
  WriteTextAtomically(options.output_dir / "report.json", all.dump(2) + "\n");
  return summary;
}

}  // namespace gcasp
