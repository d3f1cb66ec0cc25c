#include "gcasp/qa/segmentation_pictures.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "gcasp/core/backproject.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/segment/primitive_labels.h"

namespace gcasp {

TrainingCurve ReadTrainingCurve(const std::filesystem::path& log, const std::string& name) {
  std::ifstream in(log);
  if (!in) throw std::runtime_error(log.string() + ": cannot open the training log");
  TrainingCurve curve;
  curve.name = name;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      const double hours = j.at("seconds").get<double>() / 3600.0;
      curve.loss.emplace_back(hours, j.at("loss").get<double>());
      if (j.contains("held_out")) curve.accuracy.emplace_back(hours, j["held_out"].at("accuracy").get<double>());
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(log.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return curve;
}

namespace {

const cv::Scalar kCurveColors[] = {{200, 90, 30}, {40, 130, 240}, {60, 170, 60}, {160, 60, 180}, {30, 30, 200}};

// One panel: every curve's loss or held-out accuracy, axes from zero.
cv::Mat PlotPanel(const std::vector<TrainingCurve>& curves, bool accuracy, const std::string& title) {
  const int width = 640, height = 420, left = 60, right = 20, top = 40, bottom = 50;
  cv::Mat panel(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double max_x = 1e-6, max_y = accuracy ? 1.0 : 1e-6;
  for (const TrainingCurve& c : curves) {
    for (const auto& [x, y] : accuracy ? c.accuracy : c.loss) {
      max_x = std::max(max_x, x);
      if (!accuracy) max_y = std::max(max_y, y);
    }
  }
  auto to_pixel = [&](double x, double y) {
    return cv::Point(left + static_cast<int>((width - left - right) * x / max_x),
                     height - bottom - static_cast<int>((height - top - bottom) * y / max_y));
  };
  cv::rectangle(panel, to_pixel(0, 0), to_pixel(max_x, max_y), cv::Scalar(0, 0, 0), 1);
  for (int tick = 0; tick <= 4; ++tick) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.2f", max_y * tick / 4);
    cv::putText(panel, text, to_pixel(0, max_y * tick / 4) + cv::Point(-55, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0));
    std::snprintf(text, sizeof(text), "%.2f h", max_x * tick / 4);
    cv::putText(panel, text, to_pixel(max_x * tick / 4, 0) + cv::Point(-15, 20), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0));
  }
  cv::putText(panel, title, cv::Point(left, 25), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1);
  for (size_t i = 0; i < curves.size(); ++i) {
    const cv::Scalar color = kCurveColors[i % std::size(kCurveColors)];
    const auto& series = accuracy ? curves[i].accuracy : curves[i].loss;
    for (size_t k = 1; k < series.size(); ++k) {
      cv::line(panel, to_pixel(series[k - 1].first, series[k - 1].second), to_pixel(series[k].first, series[k].second),
               color, 2, cv::LINE_AA);
    }
    for (const auto& [x, y] : series) {
      if (accuracy) cv::circle(panel, to_pixel(x, y), 3, color, -1, cv::LINE_AA);
    }
    cv::putText(panel, curves[i].name, cv::Point(width - 180, top + 20 + 18 * static_cast<int>(i)),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, color, 1, cv::LINE_AA);
  }
  return panel;
}

}  // namespace

cv::Mat PlotTrainingCurves(const std::vector<TrainingCurve>& curves) {
  cv::Mat both;
  cv::hconcat(PlotPanel(curves, false, "training loss (cross-entropy) vs wall time"),
              PlotPanel(curves, true, "held-out per-point accuracy vs wall time"), both);
  return both;
}

cv::Scalar LabelColor(int label) {
  if (label == kDustLabel) return {150, 150, 150};
  // Golden-ratio hues; saturation and value alternate so neighbours differ.
  const double hue = std::fmod(label * 0.61803398875, 1.0) * 180.0;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, label % 2 ? 255 : 170, label % 3 ? 255 : 190)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

cv::Mat DrawPointLabels(const cv::Mat& image_bgr, const Intrinsics& intrinsics,
                        const Eigen::Matrix3Xd& points_in_camera, const std::vector<int>& labels, int radius) {
  if (labels.size() != static_cast<size_t>(points_in_camera.cols())) {
    throw std::invalid_argument("DrawPointLabels: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(points_in_camera.cols()) + " points");
  }
  cv::Mat out = image_bgr.clone();
  for (Eigen::Index i = 0; i < points_in_camera.cols(); ++i) {
    const Eigen::Vector3d p = points_in_camera.col(i);
    if (!(p.z() > 0)) continue;
    const Eigen::Vector2d uv = intrinsics.Project(p);
    const cv::Point pixel(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
    cv::circle(out, pixel, radius, LabelColor(labels[static_cast<size_t>(i)]), -1);
  }
  return out;
}

cv::Mat DrawFrameSegmentation(const FrameData& data, const SegmentationModel& model) {
  const RgbdFrame& frame = data.frame;
  cv::Mat image;
  if (frame.color.empty()) {
    image = cv::Mat(frame.intrinsics.height, frame.intrinsics.width, CV_8UC3, cv::Scalar(60, 60, 60));
  } else {
    cv::cvtColor(frame.color, image, cv::COLOR_RGB2BGR);
    image = image * 0.6;  // dimmed, so the labels stand out
  }
  const cv::Mat& ids = data.imperfect_instance_ids.empty() ? frame.instance_ids : data.imperfect_instance_ids;
  for (const InstanceAnnotation& instance : frame.instances) {
    const cv::Mat mask = ids == instance.instance_id;
    const BackprojectedPoints points = BackprojectDepth(frame.depth_m, frame.intrinsics, mask);
    if (points.points_in_camera.cols() == 0) continue;
    const PointLabels labels = model.Segment(instance.category, points.points_in_camera);
    Eigen::Matrix3Xd sampled(3, static_cast<Eigen::Index>(labels.labels.size()));
    for (size_t i = 0; i < labels.labels.size(); ++i) {
      sampled.col(static_cast<Eigen::Index>(i)) = points.points_in_camera.col(labels.source_index[i]);
    }
    image = DrawPointLabels(image, frame.intrinsics, sampled, labels.labels);
    const Eigen::Vector2i corner = points.pixels.front();
    cv::putText(image, std::string(Name(instance.category)), cv::Point(corner.x(), std::max(12, corner.y() - 4)),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return image;
}

size_t WriteSegmentationPictures(const Dataset& dataset, const SegmentationModel& model,
                                 const std::filesystem::path& out_dir, size_t max_frames) {
  const size_t n = max_frames > 0 ? std::min(max_frames, dataset.NumFrames()) : dataset.NumFrames();
  size_t drawn = 0;
  for (size_t f = 0; f < n; ++f) {
    try {
      std::string name = dataset.FrameName(f);
      std::replace(name.begin(), name.end(), '/', '_');
      WriteImageAtomically(out_dir / (name + "_labels.png"), DrawFrameSegmentation(dataset.ReadFrame(f), model));
      ++drawn;
    } catch (const FileWriteError&) {
      throw;  // a full disk fails every later frame too
    } catch (const std::runtime_error& e) {
      LOG(ERROR) << dataset.FrameName(f) << ": " << e.what();
    }
  }
  return drawn;
}

}  // namespace gcasp
