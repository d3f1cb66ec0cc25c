#include "gcasp/estimate/object_estimator.h"

#include <chrono>
#include <random>
#include <stdexcept>

namespace gcasp {

void ObjectEstimateOptions::Check() const {
  primitives.Check();
  shape.Check();
  ransac.Check();
  if (!(inlier_threshold_relative > 0)) {
    throw std::invalid_argument("ObjectEstimateOptions.inlier_threshold_relative must be > 0");
  }
  mesh.Check();
}

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

ObjectEstimateOrReason EstimateObject(Category category, const SphereDecoder& decoder, const ShapeModel* model,
                                      const Eigen::Matrix3Xd& points_in_camera, const std::vector<int>& labels,
                                      const ObjectEstimateOptions& options, const std::vector<float>& confidences) {
  options.Check();
  ObjectEstimateOrReason out;
  PrimitivesOrReason primitives = CentralizePrimitives(points_in_camera, labels, options.primitives, confidences);
  if (!primitives.primitives) {
    out.reason = primitives.reason;
    return out;
  }
  ObjectEstimate e;
  e.category = category;
  e.primitives = std::move(*primitives.primitives);

  auto start = std::chrono::steady_clock::now();
  if (options.shape_source == ShapeSource::kOptimised) {
    const DescriptorShapeResult shape = FitLatentToPrimitives(decoder, e.primitives, options.shape);
    e.z = shape.z;
    e.canonical_centers = shape.canonical_centers;
    e.summary.shape = shape.summary;
  } else {
    if (model == nullptr) throw std::invalid_argument("EstimateObject: the mean or a random shape needs the model");
    if (options.shape_source == ShapeSource::kMean) {
      e.z = model->LatentMean();
      e.summary.shape.stop_reason = "mean shape (not optimised)";
    } else {
      std::mt19937_64 rng(options.random_shape_seed);
      e.z = SampleLatent(*model, rng);
      e.summary.shape.stop_reason = "random shape (not optimised)";
    }
    SphereDecoder::State state;
    e.canonical_centers = decoder.Centers(e.z, e.primitives.labels, &state).cast<double>();
  }
  e.summary.shape_seconds = Seconds(start);

  start = std::chrono::steady_clock::now();
  RansacSim3Options ransac = options.ransac;
  const Eigen::Vector3d mean = e.primitives.centers.rowwise().mean();
  const double spread = std::sqrt((e.primitives.centers.colwise() - mean).colwise().squaredNorm().mean());
  ransac.inlier_threshold = std::max(1e-6, options.inlier_threshold_relative * spread);
  const auto pose = EstimateSim3Ransac(e.canonical_centers, e.primitives.centers, ransac);
  e.summary.pose_seconds = Seconds(start);
  if (!pose) {
    out.reason = "RANSAC found no similarity with >= " + std::to_string(ransac.min_num_inliers) + " of " +
                 std::to_string(e.primitives.labels.size()) + " primitives within " +
                 std::to_string(ransac.inlier_threshold) + " m";
    return out;
  }
  e.camera_from_object = pose->target_from_source;
  e.summary.ransac_iterations = pose->num_iterations;
  e.summary.num_inliers = pose->num_inliers;
  e.summary.inlier_rmse_m = pose->inlier_rmse;
  e.score = static_cast<double>(pose->num_inliers) / static_cast<double>(e.primitives.labels.size());

  DecodeEstimateShape(decoder, options.decode_mesh ? model : nullptr, options.mesh, e);
  out.estimate = std::move(e);
  return out;
}

void DecodeEstimateShape(const SphereDecoder& decoder, const ShapeModel* model, const LatentMeshOptions& options,
                         ObjectEstimate& e) {
  const auto start = std::chrono::steady_clock::now();
  e.mesh = model != nullptr ? ExtractLatentMesh(*model, e.z, options).mesh : TriangleMesh{};
  Eigen::AlignedBox3d box;
  if (!e.mesh.Empty()) box = e.mesh.Bounds();
  if (box.isEmpty()) {
    for (const Sphere& s : decoder.Spheres(e.z)) {
      box.extend(s.center.cast<double>() - Eigen::Vector3d::Constant(s.radius));
      box.extend(s.center.cast<double>() + Eigen::Vector3d::Constant(s.radius));
    }
  }
  e.size = box.sizes();
  e.summary.mesh_seconds = Seconds(start);
}

}  // namespace gcasp
