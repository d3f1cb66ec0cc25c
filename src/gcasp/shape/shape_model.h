// The generative shape model of one category, DualSDF-style (Hao et al.,
// CVPR 2020) as used by gCasp: a latent code z drives
//   g_f(z, x): the signed distance of point x (fine shape), and
//   g_c(z):    N_c spheres (centre, radius) whose union is the coarse shape;
//              sphere i is the same semantic part for every z.
// Everything here is in the category's NOCS frame (box diagonal 1, centred;
// see core/nocs.h). libtorch stays inside the .cc files of this folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gcasp/core/category.h"

namespace gcasp {

using LatentCode = Eigen::VectorXf;

// Network sizes. The defaults fit the 2-core CPU (docs/method.md, "Shape model").
struct ShapeModelArchitecture {
  // Dimension of z; >= 1.
  int latent_dim = 128;
  // Spheres of g_c (N_c): 64, 128, 256 (the paper's best) or 512.
  int num_spheres = 256;
  // g_f: hidden layers and their width; the input [z, x] enters again at
  // the middle layer (DeepSDF's skip). depth >= 2, width >= 8.
  int fine_depth = 6;
  int fine_width = 256;
  // g_c: hidden layers and width of the MLP z -> 4 N_c; depth >= 1.
  int coarse_depth = 2;
  int coarse_width = 256;

  // Throws std::invalid_argument naming the field.
  void Check() const;
  bool operator==(const ShapeModelArchitecture&) const = default;
};

struct Sphere {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();  // NOCS frame
  float radius = 0.0f;                               // NOCS units
};

// Where a model came from, saved next to its weights as manifest.json.
struct ShapeModelProvenance {
  // The exact command that trained it, and the one that made its data.
  std::string training_command;
  std::string data_command;
  uint64_t seed = 0;
  int epochs = 0;
  double training_seconds = 0.0;
  // Final mean losses of the last epoch, by term name.
  std::vector<std::pair<std::string, double>> final_losses;
  // Free text: machine, notes.
  std::string notes;
  // The weights' sha256 as checked by Load (empty for a fresh model; Save
  // writes the sha256 of what it saves).
  std::string weights_sha256;
};

class ShapeModel {
 public:
  // A freshly initialised model (deterministic for `seed`) with one
  // trainable latent per training shape id.
  ShapeModel(Category category, const ShapeModelArchitecture& architecture, std::vector<std::string> training_shape_ids,
             uint64_t seed);
  ~ShapeModel();
  ShapeModel(ShapeModel&&) noexcept;
  ShapeModel& operator=(ShapeModel&&) noexcept;

  // Loads <dir>/manifest.json and the weights it names. Throws
  // std::runtime_error naming the file when the manifest is missing or of
  // another format version, the weights' sha256 differs from the manifest's,
  // or a tensor's shape does not match the manifest's architecture.
  static ShapeModel Load(const std::filesystem::path& dir);
  // Writes <dir>/weights.safetensors and <dir>/manifest.json (with the
  // weights' sha256), each atomically.
  void Save(const std::filesystem::path& dir, const ShapeModelProvenance& provenance) const;

  Category category() const;
  const ShapeModelArchitecture& architecture() const;
  // Provenance as loaded (empty for a fresh model).
  const ShapeModelProvenance& provenance() const;

  // g_f: signed distances (NOCS units, negative inside) of `points` (3xN,
  // NOCS frame). Thread-compatible (const).
  Eigen::VectorXf Sdf(const LatentCode& z, const Eigen::Matrix3Xf& points) const;
  // g_f and its first derivatives at `points` (3xN, NOCS frame), for
  // optimisers of z and of the pose (refine/): sdf (N, NOCS units),
  // d_latent (L x N, d sdf / d z; or K x N, the derivatives along the
  // columns of `latent_directions` (L x K) where it is not empty),
  // d_point (3 x N, d sdf / d x: the surface normal direction near the
  // surface). Throws std::invalid_argument for directions of another
  // latent size. Thread-compatible (const).
  struct SdfDerivatives {
    Eigen::VectorXf sdf;
    Eigen::MatrixXf d_latent;
    Eigen::Matrix3Xf d_point;
  };
  SdfDerivatives SdfWithDerivatives(const LatentCode& z, const Eigen::Matrix3Xf& points,
                                    const Eigen::MatrixXf& latent_directions = {}) const;
  // g_c: the spheres, index i = semantic primitive i.
  std::vector<Sphere> Spheres(const LatentCode& z) const;
  // The smooth union of the spheres' signed distances (what g_c's loss fits).
  Eigen::VectorXf CoarseSdf(const LatentCode& z, const Eigen::Matrix3Xf& points) const;

  // The training shapes and their latent means (the auto-decoder's codes).
  const std::vector<std::string>& training_shape_ids() const;
  LatentCode TrainingLatent(int index) const;
  // Mean and covariance of the training latents: random plausible shapes
  // are drawn from this Gaussian.
  LatentCode LatentMean() const;
  Eigen::MatrixXf LatentCovariance() const;
  LatentCode Zero() const { return LatentCode::Zero(architecture().latent_dim); }

  // For the training and fitting code of this folder only.
  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  explicit ShapeModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The model directory of a category under a models root:
// <root>/<category name>.
std::filesystem::path ShapeModelDir(const std::filesystem::path& models_root, Category category);

// A random plausible shape: z drawn from the Gaussian of the training
// latents (LatentMean, LatentCovariance).
LatentCode SampleLatent(const ShapeModel& model, std::mt19937_64& rng);

}  // namespace gcasp
