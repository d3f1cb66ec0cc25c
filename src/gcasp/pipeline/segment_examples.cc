#include "gcasp/pipeline/segment_examples.h"

#include <numbers>
#include <stdexcept>

#include "gcasp/core/logging.h"
#include "gcasp/segment/primitive_labels.h"

namespace gcasp {

void SegmentExampleOptions::Check() const {
  dataset.Check();
  if (yaw_steps < 1) throw std::invalid_argument("SegmentExampleOptions.yaw_steps must be >= 1");
  if (min_object_points < 1) throw std::invalid_argument("SegmentExampleOptions.min_object_points must be >= 1");
}

SegmentExampleResult MakeSegmentExamples(const SegmentExampleOptions& options) {
  options.Check();
  DatasetEstimateOptions dataset = options.dataset;
  dataset.measure_shape = false;               // no chamfer distances: only z* is needed
  dataset.refine = RefineMode::kNone;          // nothing is estimated: no depth frames kept
  dataset.find_support_planes = true;          // the up direction of gravity-frame networks
  dataset.instances = InstanceSource::kGiven;  // labels come from the ground truth's own masks
  const DatasetObservations observations = ReadDatasetObservations(dataset);
  SegmentExampleResult result;
  result.problems = observations.problems;
  SegmentExamples& out = result.examples;
  out.yaw_steps = options.yaw_steps;
  out.num_primitives = -1;
  for (const auto& [category, model] : observations.models->shapes()) {
    out.shape_models_sha256[category] = model->model.provenance().weights_sha256;
    if (out.num_primitives >= 0 && model->decoder.num_spheres() != out.num_primitives) {
      throw std::runtime_error("MakeSegmentExamples: the shape models have different sphere counts");
    }
    out.num_primitives = model->decoder.num_spheres();
  }
  for (const ObservedObject& object : observations.objects) {
    if (object.oracle_shape < 0) continue;  // its reason is among the problems
    const ObjectPose& gt = object.ground_truth;
    const std::string name =
        observations.frame_names[object.frame_index] + " instance " + std::to_string(gt.instance_id);
    int on = 0;
    for (char c : object.points.on_object) on += c != 0;
    if (on < options.min_object_points) {
      result.problems.push_back(name + ": " + std::to_string(on) + " points on the object (left out)");
      continue;
    }
    const auto& spheres = observations.oracle_shapes[static_cast<size_t>(object.oracle_shape)].spheres;
    Eigen::Matrix3Xd centers(3, static_cast<Eigen::Index>(spheres.size()));
    for (size_t i = 0; i < spheres.size(); ++i)
      centers.col(static_cast<Eigen::Index>(i)) = spheres[i].center.cast<double>();
    SegmentExample e;
    e.frame = observations.frame_names[object.frame_index];
    e.instance_id = gt.instance_id;
    e.category = gt.category;
    e.symmetric = IsSymmetricAboutY(gt.category, gt.handle_visible);
    e.points_in_camera = object.points.points_in_camera.cast<float>();
    if (object.support_plane) e.up_in_camera = object.support_plane->normal_in_camera.normalized().cast<float>();
    e.labels.resize(options.yaw_steps, object.points.points_in_camera.cols());
    for (int k = 0; k < options.yaw_steps; ++k) {
      const double yaw = 2.0 * std::numbers::pi * k / options.yaw_steps;
      const std::vector<int> labels = NearestPrimitiveLabels(object.points.points_in_camera, object.points.on_object,
                                                             gt.camera_from_object, centers, yaw);
      for (size_t p = 0; p < labels.size(); ++p)
        e.labels(k, static_cast<Eigen::Index>(p)) = static_cast<int16_t>(labels[p]);
    }
    out.examples.push_back(std::move(e));
  }
  LOG(INFO) << "segmentation examples: " << out.examples.size() << " objects from " << observations.frame_names.size()
            << " frames";
  return result;
}

}  // namespace gcasp
