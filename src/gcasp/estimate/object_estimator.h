// Shape, pose and size of one object from its labelled points (gCasp):
// primitive centralisation, descriptor shape optimisation, then Umeyama
// inside RANSAC between g_c's optimised centres (canonical frame) and the
// observed centres (camera frame), and the NOCS box from the decoded shape.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gcasp/core/category.h"
#include "gcasp/core/sim3.h"
#include "gcasp/estimate/primitives.h"
#include "gcasp/estimate/shape_from_primitives.h"
#include "gcasp/geometry/similarity.h"
#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/shape/shape_mesh.h"
#include "gcasp/shape/shape_model.h"
#include "gcasp/shape/sphere_decoder.h"

namespace gcasp {

// Where the shape comes from (the paper's ablation, its Tables 2 and 4).
enum class ShapeSource {
  kOptimised,  // descriptor shape optimisation (the method)
  kMean,       // the mean of the training latents, no optimisation
  kRandom,     // a random latent of the training Gaussian, no optimisation
};

struct ObjectEstimateOptions {
  PrimitiveOptions primitives;
  ShapeSource shape_source = ShapeSource::kOptimised;
  // kRandom draws its latent with this seed (the model is needed).
  uint64_t random_shape_seed = 0;
  DescriptorShapeOptions shape;
  // RANSAC over primitive correspondences. Its inlier_threshold is set per
  // object to inlier_threshold_relative times the RMS distance of the
  // observed centres from their mean (metres vary with object size).
  RansacSim3Options ransac;
  double inlier_threshold_relative = 0.15;
  // Decode the mesh (for the NOCS box size and the scene); off: size from
  // g_c's spheres (centre +- radius), cheaper.
  bool decode_mesh = true;
  LatentMeshOptions mesh;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ObjectEstimateSummary {
  DescriptorShapeSummary shape;
  int ransac_iterations = 0;
  int num_inliers = 0;  // primitive correspondences
  double inlier_rmse_m = 0.0;
  double shape_seconds = 0.0, pose_seconds = 0.0, mesh_seconds = 0.0;
};

struct ObjectEstimate {
  Category category = Category::kBottle;
  // Share of the observed primitives that are RANSAC inliers, in [0, 1].
  double score = 0.0;
  // The NOCS frame of the object -> camera: scale = metric box diagonal.
  Sim3d camera_from_object;
  // NOCS box extents of the optimised shape (diagonal ~1).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  LatentCode z;
  ObservedPrimitives primitives;
  Eigen::Matrix3Xd canonical_centers;  // g_c(z)'s, for primitives.labels
  TriangleMesh mesh;                   // NOCS frame (empty unless decode_mesh)
  ObjectEstimateSummary summary;
};

struct ObjectEstimateOrReason {
  std::optional<ObjectEstimate> estimate;
  std::string reason;  // why there is none
};

// `decoder` is g_c of the category's model; `model` (may be null) decodes
// the mesh when options.decode_mesh and gives kMean/kRandom their latents
// (required there). `confidences` (one per label, or empty) weight the
// primitive centres (CentralizePrimitives). Throws std::invalid_argument for
// bad options or sizes; "no answer" with the reason for too few primitives
// or a failed RANSAC.
ObjectEstimateOrReason EstimateObject(Category category, const SphereDecoder& decoder, const ShapeModel* model,
                                      const Eigen::Matrix3Xd& points_in_camera, const std::vector<int>& labels,
                                      const ObjectEstimateOptions& options = {},
                                      const std::vector<float>& confidences = {});

// Decodes the shape of `estimate.z`: its mesh with `model` (null: none),
// its NOCS box size (the mesh's bounds, or g_c's spheres' without a mesh)
// and summary.mesh_seconds. For a z changed after EstimateObject.
void DecodeEstimateShape(const SphereDecoder& decoder, const ShapeModel* model, const LatentMeshOptions& options,
                         ObjectEstimate& estimate);

}  // namespace gcasp
