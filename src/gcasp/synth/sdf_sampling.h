// Signed-distance samples of a mesh in the NOCS frame, for training the
// shape model: near-surface points at two scales and uniform points in the
// bounding sphere, as DualSDF (Hao et al., CVPR 2020). DualSDF normalises
// shapes into the unit sphere; the NOCS frame's bounding sphere has radius
// 0.5, so its variances 0.005 and 0.0005 become standard deviations
// sqrt(0.005) * 0.5 and sqrt(0.0005) * 0.5 here.
#pragma once

#include <cstdint>
#include <filesystem>

#include <Eigen/Core>

#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

enum class SignMethod {
  // Sign of (query - closest point) . pseudo-normal: exact for closed,
  // consistently oriented meshes, one closest-point query per sample.
  kPseudoNormal,
  // Majority of three ray-parity tests: robust for meshes that are not
  // watertight (user meshes such as ShapeNet's), ~4x slower.
  kRayParity,
};

struct SdfSamplingOptions {
  // Near-surface samples with the coarse (DualSDF variance 0.005) and fine
  // (0.0005) perturbations; each >= 0.
  int num_near_coarse = 65536;
  int num_near_fine = 65536;
  // Samples uniform in the ball of radius 0.5 * uniform_radius_scale; >= 0.
  int num_uniform = 32768;
  // Perturbation standard deviations, NOCS units; > 0.
  double sigma_coarse = 0.035355339059327376;  // sqrt(0.005) * 0.5
  double sigma_fine = 0.011180339887498949;    // sqrt(0.0005) * 0.5
  // Radius of the uniform ball relative to the bounding radius 0.5; > 0.
  double uniform_radius_scale = 1.0;
  SignMethod sign_method = SignMethod::kPseudoNormal;
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct SdfSamples {
  // 3xN sample positions (NOCS frame) and their signed distances (negative
  // inside), ordered: near coarse, near fine, uniform.
  Eigen::Matrix3Xf points;
  Eigen::VectorXf distances;
  int num_near_coarse = 0, num_near_fine = 0, num_uniform = 0;
};

// Samples `mesh_nocs` (a mesh in the NOCS frame). Throws
// std::invalid_argument for an empty mesh or bad options. Parallel (OpenMP).
SdfSamples SampleSdf(const TriangleMesh& mesh_nocs, const SdfSamplingOptions& options = {});

// Binary file: "GCSDF001", int32 num_near_coarse, num_near_fine,
// num_uniform, then N records of float32 x, y, z, distance (little-endian).
void WriteSdfSamples(const std::filesystem::path& path, const SdfSamples& samples);
// Throws std::runtime_error naming the file when it is not such a file.
SdfSamples ReadSdfSamples(const std::filesystem::path& path);

// Centres a user mesh's bounding box at the origin and scales its diagonal
// to 1 (the NOCS normalisation; axes are left as they are).
TriangleMesh NormalizeToNocs(const TriangleMesh& mesh);

}  // namespace gcasp
