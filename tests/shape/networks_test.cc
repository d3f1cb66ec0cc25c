// The networks behind ShapeModel (internal header): the written-out chain rule of g_f against libtorch's autograd.
#include "gcasp/shape/networks.h"

#include <gtest/gtest.h>

namespace gcasp {
namespace {

// A small g_f with weights of unit scale (the geometric initialisation keeps z nearly silent), so that every
// layer's ReLUs cut and z's parts matter.
FineDecoder RandomDecoder(int latent_dim, int width, int depth) {
  torch::manual_seed(7);
  FineDecoder decoder(latent_dim, width, depth);
  torch::NoGradGuard no_grad;
  for (auto& parameter : decoder->parameters()) parameter.normal_(0.0, 1.0 / std::sqrt(parameter.size(-1)));
  return decoder;
}

TEST(FineDecoder, WrittenOutDerivativesEqualAutograd) {
  for (const int depth : {4, 6}) {
    FineDecoder decoder = RandomDecoder(/*latent_dim=*/10, /*width=*/24, depth);
    const torch::Tensor z = torch::randn({1, 10});
    const torch::Tensor x = torch::randn({37, 3});
    // Autograd with one z row per point: each point's own d/dz.
    const torch::Tensor z_rows = z.expand({37, 10}).contiguous().requires_grad_(true);
    const torch::Tensor x_grad = x.clone().requires_grad_(true);
    const torch::Tensor distance = decoder->forward(z_rows, x_grad);
    const auto grads = torch::autograd::grad({distance.sum()}, {z_rows, x_grad});

    const FineDecoderImpl::Derivatives d = decoder->InferWithDerivatives(z, x, torch::Tensor());
    EXPECT_TRUE(torch::allclose(d.distance, distance.detach(), 1e-5, 1e-6)) << "depth " << depth;
    EXPECT_TRUE(torch::allclose(d.d_latent, grads[0], 1e-5, 1e-6)) << "depth " << depth;
    EXPECT_TRUE(torch::allclose(d.d_point, grads[1], 1e-5, 1e-6)) << "depth " << depth;
    const torch::Tensor directions = torch::randn({10, 4});
    const FineDecoderImpl::Derivatives along = decoder->InferWithDerivatives(z, x, directions);
    EXPECT_TRUE(torch::allclose(along.d_latent, torch::mm(grads[0], directions), 1e-5, 1e-5)) << "depth " << depth;
  }
}

}  // namespace
}  // namespace gcasp
