// Pictures for looking at the segmentation network: its training curves,
// and its labels drawn on the observed points of a frame.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>
#include <utility>
#include <vector>

#include "gcasp/core/camera.h"
#include "gcasp/io/dataset.h"
#include "gcasp/segment/segmentation_model.h"

namespace gcasp {

// One training run: the steps' mean loss and the held-out accuracy against
// wall time (hours).
struct TrainingCurve {
  std::string name;
  std::vector<std::pair<double, double>> loss, accuracy;
};

// Reads a training log (gcasp train segment --log: JSON lines with
// "seconds", "loss" and, after epochs, "held_out"."accuracy"). Throws
// std::runtime_error naming the file and line.
TrainingCurve ReadTrainingCurve(const std::filesystem::path& log, const std::string& name);

// Two panels side by side (BGR): loss and held-out accuracy against hours,
// a colour and a legend entry per curve.
cv::Mat PlotTrainingCurves(const std::vector<TrainingCurve>& curves);

// The colour (BGR) of a primitive label: a fixed palette over the indices,
// so the same primitive has the same colour in every picture; dust grey.
cv::Scalar LabelColor(int label);

// Draws points (3xN, camera frame) over a copy of `image_bgr` as dots in the
// colour of their labels (N values).
cv::Mat DrawPointLabels(const cv::Mat& image_bgr, const Intrinsics& intrinsics,
                        const Eigen::Matrix3Xd& points_in_camera, const std::vector<int>& labels, int radius = 2);

// A frame's colour image (grey when it has none) with the network's labels
// on each annotated instance's points (its mask's; the imperfect mask where
// the frame has one, as a detector's would be), and the instance's category
// written beside it.
cv::Mat DrawFrameSegmentation(const FrameData& data, const SegmentationModel& model);

// DrawFrameSegmentation of the first `max_frames` frames of `dataset` (0:
// all) as `out_dir`/<frame name, '/' as '_'>_labels.png. A frame that cannot
// be read or drawn is logged and skipped; a picture that cannot be written
// throws FileWriteError. Returns the number drawn.
size_t WriteSegmentationPictures(const Dataset& dataset, const SegmentationModel& model,
                                 const std::filesystem::path& out_dir, size_t max_frames = 0);

}  // namespace gcasp
