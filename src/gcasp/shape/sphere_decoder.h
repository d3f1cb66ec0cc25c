// g_c in plain Eigen: the sphere decoder of a ShapeModel, copied out of
// libtorch for per-object work that calls it hundreds of times on one z
// (the estimator's descriptor optimisation): no tensor overhead, only the
// spheres asked for, and the gradient of their centres with respect to z.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gcasp/shape/shape_model.h"

namespace gcasp {

class SphereDecoder {
 public:
  struct Layer {
    Eigen::MatrixXf weight;  // out x in
    Eigen::VectorXf bias;
  };
  // Hidden layers (ReLU) and the output layer (4 N_c values: per sphere
  // centre x, y, z and a pre-softplus radius, network units).
  SphereDecoder(std::vector<Layer> hidden, Layer output);
  // The decoder of `model` (copies its weights).
  static SphereDecoder FromModel(const ShapeModel& model);

  int latent_dim() const { return static_cast<int>(hidden_.front().weight.cols()); }
  int num_spheres() const { return static_cast<int>(output_.bias.size() / 4); }

  // All spheres (NOCS frame), as ShapeModel::Spheres.
  std::vector<Sphere> Spheres(const LatentCode& z) const;

  // Centres (3xK, NOCS) of the spheres `indices`, keeping what Backward
  // needs in `state`.
  struct State {
    std::vector<int> indices;
    std::vector<Eigen::VectorXf> pre_activations;  // per hidden layer
    Eigen::MatrixXf output_rows;                   // 3K x width
    Eigen::VectorXf output_bias;                   // 3K
  };
  Eigen::Matrix3Xf Centers(const LatentCode& z, const std::vector<int>& indices, State* state) const;
  // d loss / d z from d loss / d centres (3xK, the call's indices).
  LatentCode Backward(const State& state, const Eigen::Matrix3Xf& d_centers) const;

 private:
  std::vector<Layer> hidden_;
  Layer output_;
};

}  // namespace gcasp
