#include "gcasp/shape/sphere_decoder.h"

#include <cmath>
#include <stdexcept>

#include "gcasp/core/logging.h"
#include "gcasp/shape/networks.h"

namespace gcasp {

SphereDecoder::SphereDecoder(std::vector<Layer> hidden, Layer output)
    : hidden_(std::move(hidden)), output_(std::move(output)) {
  CHECK(!hidden_.empty());
  for (size_t l = 1; l < hidden_.size(); ++l) CHECK_EQ(hidden_[l].weight.cols(), hidden_[l - 1].weight.rows());
  CHECK_EQ(output_.weight.cols(), hidden_.back().weight.rows());
  CHECK_EQ(output_.bias.size() % 4, 0);
}

namespace {

SphereDecoder::Layer CopyLinear(const torch::nn::LinearImpl& linear) {
  const torch::Tensor w = linear.weight.detach().contiguous();
  const torch::Tensor b = linear.bias.detach().contiguous();
  SphereDecoder::Layer layer;
  // torch is row-major [out, in]: map as a row-major matrix.
  layer.weight = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      w.data_ptr<float>(), w.size(0), w.size(1));
  layer.bias = Eigen::Map<const Eigen::VectorXf>(b.data_ptr<float>(), b.size(0));
  return layer;
}

}  // namespace

SphereDecoder SphereDecoder::FromModel(const ShapeModel& model) {
  std::vector<Layer> linears;
  for (const auto& module : model.impl().coarse->mlp->children()) {
    if (const auto linear = std::dynamic_pointer_cast<torch::nn::LinearImpl>(module))
      linears.push_back(CopyLinear(*linear));
  }
  CHECK_GE(linears.size(), 2u);
  Layer output = std::move(linears.back());
  linears.pop_back();
  return SphereDecoder(std::move(linears), std::move(output));
}

std::vector<Sphere> SphereDecoder::Spheres(const LatentCode& z) const {
  if (z.size() != latent_dim()) throw std::invalid_argument("SphereDecoder: latent of wrong size");
  Eigen::VectorXf h = z;
  for (const Layer& layer : hidden_) h = (layer.weight * h + layer.bias).cwiseMax(0.0f);
  const Eigen::VectorXf out = output_.weight * h + output_.bias;
  std::vector<Sphere> spheres(static_cast<size_t>(num_spheres()));
  for (int i = 0; i < num_spheres(); ++i) {
    spheres[static_cast<size_t>(i)].center = out.segment<3>(4 * i) / kNetworkFromNocs;
    const float r = out(4 * i + 3);
    const float softplus = r > 20.0f ? r : std::log1p(std::exp(r));
    spheres[static_cast<size_t>(i)].radius = softplus / kNetworkFromNocs;
  }
  return spheres;
}

Eigen::Matrix3Xf SphereDecoder::Centers(const LatentCode& z, const std::vector<int>& indices, State* state) const {
  if (z.size() != latent_dim()) throw std::invalid_argument("SphereDecoder: latent of wrong size");
  CHECK(state != nullptr);
  const int k = static_cast<int>(indices.size());
  if (state->indices != indices || state->output_rows.rows() != 3 * k) {
    state->indices = indices;
    state->output_rows.resize(3 * k, output_.weight.cols());
    state->output_bias.resize(3 * k);
    for (int q = 0; q < k; ++q) {
      const int i = indices[static_cast<size_t>(q)];
      if (i < 0 || i >= num_spheres()) throw std::out_of_range("SphereDecoder: sphere index " + std::to_string(i));
      state->output_rows.middleRows(3 * q, 3) = output_.weight.middleRows(4 * i, 3);
      state->output_bias.segment<3>(3 * q) = output_.bias.segment<3>(4 * i);
    }
  }
  state->pre_activations.resize(hidden_.size());
  Eigen::VectorXf h = z;
  for (size_t l = 0; l < hidden_.size(); ++l) {
    state->pre_activations[l] = hidden_[l].weight * h + hidden_[l].bias;
    h = state->pre_activations[l].cwiseMax(0.0f);
  }
  const Eigen::VectorXf out = state->output_rows * h + state->output_bias;
  return Eigen::Map<const Eigen::Matrix3Xf>(out.data(), 3, k) / kNetworkFromNocs;
}

LatentCode SphereDecoder::Backward(const State& state, const Eigen::Matrix3Xf& d_centers) const {
  CHECK_EQ(d_centers.cols(), static_cast<Eigen::Index>(state.indices.size()));
  const Eigen::Map<const Eigen::VectorXf> d_out(d_centers.data(), d_centers.size());
  Eigen::VectorXf g = state.output_rows.transpose() * (d_out / kNetworkFromNocs);
  for (size_t l = hidden_.size(); l-- > 0;) {
    g = g.cwiseProduct((state.pre_activations[l].array() > 0.0f).cast<float>().matrix());
    g = hidden_[l].weight.transpose() * g;
  }
  return g;
}

}  // namespace gcasp
