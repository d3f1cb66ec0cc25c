// Internal to src/gcasp/segment: the libtorch network behind
// SegmentationModel. Includes torch (slow to parse): never include it from
// a public header.
#pragma once

#include <torch/torch.h>

#include "gcasp/segment/segmentation_model.h"

namespace gcasp {

// points [B, N, 3] (cloud frame), categories [B, kNumCategories] one-hot ->
// logits [B, N, N_c + 1].
class PartSegmenterImpl : public torch::nn::Module {
 public:
  explicit PartSegmenterImpl(const SegmentationArchitecture& architecture);
  torch::Tensor forward(const torch::Tensor& points, const torch::Tensor& categories);

  SegmentationArchitecture architecture;
  // First layer: a per-point linear map (kPointNet) or an EdgeConv whose
  // first linear map is split into centre and neighbour parts (kEdgeConv).
  torch::nn::Linear first_point{nullptr}, first_neighbour{nullptr}, first_category{nullptr};
  torch::nn::Linear edge_second{nullptr};
  torch::nn::BatchNorm1d first_norm{nullptr}, edge_norm{nullptr};
  torch::nn::Linear local2{nullptr}, global3{nullptr};
  torch::nn::BatchNorm1d norm2{nullptr}, norm3{nullptr};
  // Head: its first layer is split so that the global feature and the
  // category are mapped once per object, not once per point.
  torch::nn::Linear head_local{nullptr}, head_global{nullptr}, head_category{nullptr};
  torch::nn::Linear head2{nullptr}, out{nullptr};
  torch::nn::BatchNorm1d head_norm1{nullptr}, head_norm2{nullptr};
};
TORCH_MODULE(PartSegmenter);

struct SegmentationModel::Impl {
  SegmentationArchitecture architecture;
  SegmentationProvenance provenance;
  PartSegmenter network{nullptr};
};

// The one-hot rows of categories, [B, kNumCategories].
torch::Tensor CategoryOneHot(const std::vector<Category>& categories);

}  // namespace gcasp
