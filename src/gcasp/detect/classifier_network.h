// Internal to src/gcasp/detect: the libtorch network behind ObjectClassifier.
// Includes torch (slow to parse): never include it from a public header.
#pragma once

#include <torch/torch.h>

#include <Eigen/Core>
#include <random>
#include <utility>
#include <vector>

#include "gcasp/detect/object_classifier.h"

namespace gcasp {

// The numbers beside the points: log extent, the plane's normal in the
// cloud frame, whether there is a plane, and (with border_input) the border
// share: at most kMaxClassifierGlobals, ClassifierGlobals() of them used.
inline constexpr int kMaxClassifierGlobals = 6;
inline int ClassifierGlobals(const ClassifierArchitecture& a) { return a.border_input ? 6 : 5; }

// points [B, N, 3] (cloud frame), globals [B, ClassifierGlobals()] -> logits [B, kNumClasses].
class ClassifierNetImpl : public torch::nn::Module {
 public:
  explicit ClassifierNetImpl(const ClassifierArchitecture& architecture);
  torch::Tensor forward(const torch::Tensor& points, const torch::Tensor& globals);

  torch::nn::Linear local1{nullptr}, local2{nullptr}, local3{nullptr};
  torch::nn::BatchNorm1d norm1{nullptr}, norm2{nullptr}, norm3{nullptr};
  torch::nn::Linear head1{nullptr}, head2{nullptr}, out{nullptr};
  torch::nn::BatchNorm1d head_norm1{nullptr}, head_norm2{nullptr};
};
TORCH_MODULE(ClassifierNet);

struct ObjectClassifier::Impl {
  ClassifierArchitecture architecture;
  ClassifierProvenance provenance;
  ClassifierNet network{nullptr};
};

// One candidate as the network sees it: num_points points drawn with `rng`
// in the cloud frame (3 x num_points, column-major = [N, 3]) and its globals.
// `scale_factor` multiplies the extent (training's jitter; 1 at inference).
struct ClassifierTensorInput {
  Eigen::Matrix3Xf cloud;
  std::array<float, kMaxClassifierGlobals> globals{};
};
ClassifierTensorInput PrepareClassifierInput(const ClassifierInput& input, int num_points, std::mt19937_64& rng,
                                             double scale_factor = 1.0);

}  // namespace gcasp
