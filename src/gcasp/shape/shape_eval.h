// Measuring a trained shape model: reconstruction chamfer distances of
// training shapes (from their own latents), held-out shapes and real objects
// (by latent fitting), the mean shape's, and the semantic consistency of
// g_c's spheres across shapes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/shape/latent_fit.h"
#include "gcasp/shape/shape_mesh.h"
#include "gcasp/shape/shape_model.h"

namespace gcasp {

struct ShapeEvalOptions {
  LatentMeshOptions mesh;
  LatentFitOptions fit;
  // Surface points per shape for the chamfer distance; >= 100.
  int chamfer_points = 10000;
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ShapeReconstruction {
  std::string name;
  // Chamfer distance (SPD convention: sum of the two mean squared nearest
  // distances, NOCS units squared) of the decoded mesh to the reference.
  double chamfer = 0.0;
  // The fit's summary (empty for a training latent or the mean shape).
  LatentFitSummary fit;
  LatentCode z;
  TriangleMesh mesh;  // decoded, NOCS frame
  // Empty when it worked; else why not (e.g. the decoded mesh is empty).
  std::string error;
};

// The SPD chamfer distance between two surfaces, sampled uniformly by area.
double SurfaceChamfer(const TriangleMesh& a, const TriangleMesh& b, int num_points, uint64_t seed);

// Decodes z and compares its mesh with `reference` (NOCS frame).
ShapeReconstruction CompareWithReference(const ShapeModel& model, const LatentCode& z, const TriangleMesh& reference,
                                         const ShapeEvalOptions& options);

// Fits z to `samples` (signed distances, or surface points with distance 0)
// and compares the decoded mesh with `reference`.
ShapeReconstruction FitAndCompare(const ShapeModel& model, const Eigen::Matrix3Xf& points,
                                  const Eigen::VectorXf& distances, const TriangleMesh& reference,
                                  const ShapeEvalOptions& options);

struct SphereConsistency {
  int num_shapes = 0;
  // Per sphere index: RMS distance of its centre from its mean over the
  // shapes (NOCS units: relative to the shape's box diagonal).
  std::vector<double> spread;
  double median_spread = 0.0;
  // The median over shapes of the mean distance between a sphere and its
  // nearest other sphere in the same shape: the spread's natural scale.
  double median_neighbour_distance = 0.0;
  // Over ordered pairs of shapes (a, b) and indices i: the share for which
  // sphere i of b is the nearest of b's spheres to sphere i of a (chance:
  // about 1 / N_c), and the share for which it is among the 5 nearest.
  double identity_share = 0.0;
  double identity_share_top5 = 0.0;
};

// Measures the consistency of sphere indices over `latents`.
SphereConsistency MeasureSphereConsistency(const ShapeModel& model, const std::vector<LatentCode>& latents);

}  // namespace gcasp
