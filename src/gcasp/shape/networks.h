// Internal to src/gcasp/shape: the libtorch networks behind ShapeModel.
// Includes torch (slow to parse): never include it from a public header.
//
// Units: the networks work in DualSDF's unit-sphere normalisation, twice the
// NOCS frame (NOCS's bounding ball has radius 0.5), so that the paper's
// constants (truncation 0.1, shell 0.02, smooth-minimum sharpness) apply as
// published. ShapeModel converts at its boundary (kNetworkFromNocs).
#pragma once

#include <torch/torch.h>

#include "gcasp/shape/shape_model.h"
#include "gcasp/shape/torch_threads.h"

namespace gcasp {

inline constexpr float kNetworkFromNocs = 2.0f;

// g_f: an MLP on [z, x] with ReLUs, the input entering again at the middle
// layer. The latent and point parts of the layers that see the input are
// separate linear maps, so that a single z ([1, L]) broadcasts over many
// points without being copied (inference) and per-point z ([M, L]) works
// the same (training).
class FineDecoderImpl : public torch::nn::Module {
 public:
  FineDecoderImpl(int latent_dim, int width, int depth);
  // z: [M, L] or [1, L]; x: [M, 3] (network units) -> [M] distances.
  torch::Tensor forward(const torch::Tensor& z, const torch::Tensor& x);
  // forward without gradients (inference mode), the width x width layers
  // on oneDNN (mkldnn_linear) where libtorch has it: ~1.8x the throughput
  // of OpenBLAS's sgemm under this workplace's OPENBLAS_CORETYPE=Haswell,
  // about equal to its AVX-512 kernel; the same values to ~1e-6.
  torch::Tensor Infer(const torch::Tensor& z, const torch::Tensor& x);
  // Distances with their derivatives by the chain rule written out (no
  // autograd graph), for one z ([1, L]) shared by all points x ([M, 3]):
  // z's part of the layers that see it is computed once, not per point.
  // d_latent: [M, L] d distance / d z, or [M, K] along the columns of
  // `latent_directions` ([L, K]) where it is defined; d_point: [M, 3].
  struct Derivatives {
    torch::Tensor distance, d_latent, d_point;
  };
  Derivatives InferWithDerivatives(const torch::Tensor& z, const torch::Tensor& x,
                                   const torch::Tensor& latent_directions);

  int skip_layer = 0;
  torch::nn::Linear first_z{nullptr}, first_x{nullptr};
  torch::nn::Linear skip_h{nullptr}, skip_z{nullptr}, skip_x{nullptr};
  torch::nn::ModuleList hidden;  // the other width -> width layers
  torch::nn::Linear out{nullptr};
};
TORCH_MODULE(FineDecoder);

// g_c: z [B, L] -> spheres [B, N, 4] (centre xyz, radius > 0; network units).
class CoarseDecoderImpl : public torch::nn::Module {
 public:
  CoarseDecoderImpl(int latent_dim, int width, int depth, int num_spheres);
  torch::Tensor forward(const torch::Tensor& z);

  int num_spheres = 0;
  torch::nn::Sequential mlp{nullptr};
};
TORCH_MODULE(CoarseDecoder);

// Sharpness of the smooth minimum over spheres (DualSDF's, network units).
inline constexpr double kSphereSmoothMinSharpness = 22.0;

// The smooth union of spheres: -logsumexp(-k (|x - c_i| - r_i)) / k.
// points [B, P, 3], spheres [B, N, 4] -> [B, P].
torch::Tensor SphereUnionSdf(const torch::Tensor& points, const torch::Tensor& spheres,
                             double sharpness = kSphereSmoothMinSharpness);

// DualSDF's clamped L1: mean |clamp(pred) - clamp(target)| at +-truncation.
inline torch::Tensor ClampedL1(const torch::Tensor& pred, const torch::Tensor& target, double truncation) {
  return (pred.clamp(-truncation, truncation) - target.clamp(-truncation, truncation)).abs().mean();
}

struct ShapeModel::Impl {
  Category category = Category::kBottle;
  ShapeModelArchitecture architecture;
  ShapeModelProvenance provenance;
  std::vector<std::string> training_shape_ids;
  FineDecoder fine{nullptr};
  CoarseDecoder coarse{nullptr};
  // Variational auto-decoder latents of the training shapes: means and log
  // variances, [S, L].
  torch::Tensor latent_mu, latent_logvar;

  // Every tensor that is saved, by name.
  std::vector<std::pair<std::string, torch::Tensor>> NamedTensors() const;
  std::vector<torch::Tensor> NetworkParameters() const;
};

// Converts between Eigen and torch (copies).
torch::Tensor ToTensor(const LatentCode& z);
torch::Tensor ToTensor(const Eigen::Matrix3Xf& points);  // [N, 3]
LatentCode ToLatent(const torch::Tensor& z);

}  // namespace gcasp
