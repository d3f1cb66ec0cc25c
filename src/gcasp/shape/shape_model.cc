#include "gcasp/shape/shape_model.h"

#include <omp.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>

#include <Eigen/Cholesky>
#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/shape/networks.h"
#include "gcasp/shape/shape_manifest.h"
#include "gcasp/shape/weights_file.h"

namespace gcasp {
namespace fs = std::filesystem;
// ---------------------------------------------------------------- networks

FineDecoderImpl::FineDecoderImpl(int latent_dim, int width, int depth) {
  skip_layer = depth / 2;
  first_z = register_module("first_z", torch::nn::Linear(latent_dim, width));
  first_x = register_module("first_x", torch::nn::Linear(torch::nn::LinearOptions(3, width).bias(false)));
  skip_h = register_module("skip_h", torch::nn::Linear(width, width));
  skip_z = register_module("skip_z", torch::nn::Linear(torch::nn::LinearOptions(latent_dim, width).bias(false)));
  skip_x = register_module("skip_x", torch::nn::Linear(torch::nn::LinearOptions(3, width).bias(false)));
  hidden = register_module("hidden", torch::nn::ModuleList());
  for (int layer = 1; layer < depth; ++layer) {
    if (layer != skip_layer) hidden->push_back(torch::nn::Linear(width, width));
  }
  out = register_module("out", torch::nn::Linear(width, 1));

  // Geometric initialisation (Atzmon & Lipman, SAL): the untrained network
  // is close to the distance of a sphere of radius 0.5 (network units), and
  // z starts with no influence.
  torch::NoGradGuard no_grad;
  const double hidden_std = std::sqrt(2.0 / width);
  auto init_relu = [&](torch::nn::Linear& linear, double std) {
    linear->weight.normal_(0.0, std);
    if (linear->bias.defined()) linear->bias.zero_();
  };
  init_relu(first_x, hidden_std);
  first_z->weight.normal_(0.0, 1e-4);
  first_z->bias.zero_();
  // The skip layer sees [h, input]; the input part is scaled down so that
  // the sum keeps the variance of a ReLU layer.
  init_relu(skip_h, hidden_std);
  init_relu(skip_x, hidden_std);
  skip_z->weight.normal_(0.0, 1e-4);
  for (auto& module : *hidden) {
    auto linear = module->as<torch::nn::Linear>();
    linear->weight.normal_(0.0, hidden_std);
    linear->bias.zero_();
  }
  out->weight.normal_(std::sqrt(std::numbers::pi) / std::sqrt(static_cast<double>(width)), 1e-4);
  out->bias.fill_(-0.5);
}

torch::Tensor FineDecoderImpl::forward(const torch::Tensor& z, const torch::Tensor& x) {
  torch::Tensor h = torch::relu(first_x(x) + first_z(z));
  size_t next_hidden = 0;
  const int depth = static_cast<int>(hidden->size()) + 2;
  for (int layer = 1; layer < depth; ++layer) {
    if (layer == skip_layer) {
      h = torch::relu((skip_h(h) + skip_x(x) + skip_z(z)) * M_SQRT1_2);
    } else {
      h = torch::relu(hidden[next_hidden++]->as<torch::nn::Linear>()->forward(h));
    }
  }
  return out(h).squeeze(-1);
}

torch::Tensor FineDecoderImpl::Infer(const torch::Tensor& z, const torch::Tensor& x) {
  if (!at::hasMKLDNN() || x.size(0) == 0) return forward(z, x);
  auto linear = [](const torch::Tensor& h, const torch::nn::LinearImpl& layer) {
    return torch::mkldnn_linear(h, layer.weight, layer.bias);
  };
  // The parts that see z or x (three columns) as forward does, on dense
  // tensors; the width x width layers on oneDNN's. (Measured on `gcasp bench
  // mesh`: all layers on oneDNN, x's parts included, is ~15 % slower.)
  torch::Tensor h = torch::relu(first_x(x) + first_z(z)).to_mkldnn();
  size_t next_hidden = 0;
  const int depth = static_cast<int>(hidden->size()) + 2;
  for (int layer = 1; layer < depth; ++layer) {
    if (layer == skip_layer) {
      h = torch::relu((linear(h, *skip_h).to_dense() + skip_x(x) + skip_z(z)) * M_SQRT1_2).to_mkldnn();
    } else {
      h = torch::relu(linear(h, *hidden[next_hidden++]->as<torch::nn::Linear>()));
    }
  }
  return linear(h, *out).to_dense().squeeze(-1);
}

FineDecoderImpl::Derivatives FineDecoderImpl::InferWithDerivatives(const torch::Tensor& z, const torch::Tensor& x,
                                                                   const torch::Tensor& latent_directions) {
  torch::InferenceMode inference;
  const int depth = static_cast<int>(hidden->size()) + 2;
  std::vector<torch::nn::LinearImpl*> layers;  // layer k's width x width map, k >= 1 (skip_h at skip_layer)
  layers.push_back(nullptr);
  for (size_t next = 0; static_cast<int>(layers.size()) < depth;) {
    layers.push_back(static_cast<int>(layers.size()) == skip_layer ? skip_h.get()
                                                                   : hidden[next++]->as<torch::nn::Linear>());
  }
  // h W^T + b, the width x width products on oneDNN where libtorch has it (as Infer).
  const bool onednn = at::hasMKLDNN() && x.size(0) > 0;
  auto linear = [&](const torch::Tensor& h, const torch::Tensor& weight, const torch::Tensor& bias) {
    return onednn ? torch::mkldnn_linear(h.to_mkldnn(), weight, bias).to_dense() : torch::linear(h, weight, bias);
  };
  // Forward, keeping where each ReLU let its input through.
  std::vector<torch::Tensor> passed(static_cast<size_t>(depth));
  torch::Tensor a = first_x(x) + first_z(z);
  for (int layer = 0;; ++layer) {
    passed[layer] = a > 0;
    const torch::Tensor h = torch::relu(a);
    if (layer + 1 == depth) {
      a = out(h);
      break;
    }
    const torch::nn::LinearImpl& next = *layers[layer + 1];
    a = layer + 1 == skip_layer ? (linear(h, next.weight, next.bias) + skip_x(x) + skip_z(z)) * M_SQRT1_2
                                : linear(h, next.weight, next.bias);
  }
  // Backward from d distance / d h = out's weights, the same for every point.
  Derivatives d;
  d.distance = a.squeeze(-1);
  torch::Tensor g = out->weight.expand({x.size(0), out->weight.size(1)});
  torch::Tensor d_from_skip;
  for (int layer = depth - 1; layer >= 1; --layer) {
    g = g * passed[layer];
    if (layer == skip_layer) {
      g = g * M_SQRT1_2;
      d_from_skip = g;
    }
    g = linear(g, layers[layer]->weight.t().contiguous(), torch::Tensor());
  }
  g = g * passed[0];
  d.d_point = torch::mm(g, first_x->weight) + torch::mm(d_from_skip, skip_x->weight);
  const bool along = latent_directions.defined();
  const torch::Tensor first = along ? torch::mm(first_z->weight, latent_directions) : first_z->weight;
  const torch::Tensor skip = along ? torch::mm(skip_z->weight, latent_directions) : skip_z->weight;
  d.d_latent = torch::mm(g, first) + torch::mm(d_from_skip, skip);
  return d;
}

CoarseDecoderImpl::CoarseDecoderImpl(int latent_dim, int width, int depth, int spheres) : num_spheres(spheres) {
  mlp = register_module("mlp", torch::nn::Sequential());
  int in = latent_dim;
  for (int layer = 0; layer < depth; ++layer) {
    mlp->push_back(torch::nn::Linear(in, width));
    mlp->push_back(torch::nn::ReLU());
    in = width;
  }
  auto last = torch::nn::Linear(in, 4 * num_spheres);
  mlp->push_back(last);
  // Start from spheres of radius 0.1 spread uniformly in the ball of radius
  // 0.7 (network units), nearly the same for every z.
  torch::NoGradGuard no_grad;
  last->weight.mul_(0.01);
  torch::Tensor bias = last->bias.view({num_spheres, 4});
  torch::Tensor direction = torch::randn({num_spheres, 3});
  direction = direction / direction.norm(2, 1, true);
  torch::Tensor radius = 0.7 * torch::rand({num_spheres, 1}).pow(1.0 / 3.0);
  bias.narrow(1, 0, 3).copy_(direction * radius);
  bias.narrow(1, 3, 1).fill_(std::log(std::expm1(0.1)));  // softplus^-1(0.1)
}

torch::Tensor CoarseDecoderImpl::forward(const torch::Tensor& z) {
  torch::Tensor raw = mlp->forward(z).view({z.size(0), num_spheres, 4});
  return torch::cat({raw.narrow(2, 0, 3), torch::softplus(raw.narrow(2, 3, 1))}, 2);
}

torch::Tensor SphereUnionSdf(const torch::Tensor& points, const torch::Tensor& spheres, double sharpness) {
  const torch::Tensor centers = spheres.narrow(2, 0, 3);
  const torch::Tensor radii = spheres.select(2, 3).unsqueeze(1);          // [B, 1, N]
  const torch::Tensor distances = torch::cdist(points, centers) - radii;  // [B, P, N]
  return -torch::logsumexp(-sharpness * distances, 2) / sharpness;
}

torch::Tensor ToTensor(const LatentCode& z) {
  return torch::from_blob(const_cast<float*>(z.data()), {1, z.size()}, torch::kFloat32).clone();
}

torch::Tensor ToTensor(const Eigen::Matrix3Xf& points) {
  return torch::from_blob(const_cast<float*>(points.data()), {points.cols(), 3}, torch::kFloat32).clone();
}

LatentCode ToLatent(const torch::Tensor& z) {
  const torch::Tensor flat = z.detach().reshape({-1}).contiguous().to(torch::kFloat32);
  LatentCode result(flat.size(0));
  std::copy_n(flat.data_ptr<float>(), flat.size(0), result.data());
  return result;
}

std::vector<std::pair<std::string, torch::Tensor>> ShapeModel::Impl::NamedTensors() const {
  std::vector<std::pair<std::string, torch::Tensor>> tensors;
  for (const auto& item : fine->named_parameters()) tensors.emplace_back("fine." + item.key(), item.value());
  for (const auto& item : coarse->named_parameters()) tensors.emplace_back("coarse." + item.key(), item.value());
  tensors.emplace_back("latent_mu", latent_mu);
  tensors.emplace_back("latent_logvar", latent_logvar);
  return tensors;
}

std::vector<torch::Tensor> ShapeModel::Impl::NetworkParameters() const {
  std::vector<torch::Tensor> parameters = fine->parameters();
  for (const auto& p : coarse->parameters()) parameters.push_back(p);
  return parameters;
}

// ------------------------------------------------------------- ShapeModel

int TorchDefaultThreads() {
  static const int threads = at::get_num_threads();  // before any change below
  return threads;
}

// Through OpenMP, not at::set_num_threads: libtorch's OpenMP backend takes its intra-op count from the calling
// thread's OpenMP setting (checked below), while at::set_num_threads also rebuilds libtorch's pthreadpool (whose
// new threads spin for a while) and clears its oneDNN kernel cache, which made the g_f passes after every
// segmentation (one thread and back, per object) several times slower.
ScopedTorchThreads::ScopedTorchThreads(int threads) : before_(at::get_num_threads()) {
  const int wanted = threads > 0 ? threads : TorchDefaultThreads();
  omp_set_num_threads(wanted);
  CHECK_EQ(at::get_num_threads(), wanted) << "libtorch does not take its thread count from OpenMP";
}

ScopedTorchThreads::~ScopedTorchThreads() { omp_set_num_threads(before_); }

void UseAllCoresForTorch() {
  static std::once_flag once;
  std::call_once(once, [] {
    TorchDefaultThreads();
    if (std::getenv("OMP_NUM_THREADS") != nullptr) return;  // the user's choice
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    if (cores > at::get_num_threads()) at::set_num_threads(cores);
  });
}

ShapeModel::ShapeModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ShapeModel::~ShapeModel() = default;
ShapeModel::ShapeModel(ShapeModel&&) noexcept = default;
ShapeModel& ShapeModel::operator=(ShapeModel&&) noexcept = default;

ShapeModel::ShapeModel(Category category, const ShapeModelArchitecture& architecture,
                       std::vector<std::string> training_shape_ids, uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  architecture.Check();
  torch::manual_seed(seed);
  Impl& m = *impl_;
  m.category = category;
  m.architecture = architecture;
  m.training_shape_ids = std::move(training_shape_ids);
  m.fine = FineDecoder(architecture.latent_dim, architecture.fine_width, architecture.fine_depth);
  m.coarse = CoarseDecoder(architecture.latent_dim, architecture.coarse_width, architecture.coarse_depth,
                           architecture.num_spheres);
  const int64_t num_shapes = static_cast<int64_t>(m.training_shape_ids.size());
  m.latent_mu = (0.01 * torch::randn({num_shapes, architecture.latent_dim})).requires_grad_(true);
  m.latent_logvar = torch::full({num_shapes, architecture.latent_dim}, 2.0 * std::log(0.01)).requires_grad_(true);
}

Category ShapeModel::category() const { return impl_->category; }
const ShapeModelArchitecture& ShapeModel::architecture() const { return impl_->architecture; }
const ShapeModelProvenance& ShapeModel::provenance() const { return impl_->provenance; }
const std::vector<std::string>& ShapeModel::training_shape_ids() const { return impl_->training_shape_ids; }

namespace {

void CheckLatent(const ShapeModel& model, const LatentCode& z) {
  if (z.size() != model.architecture().latent_dim) {
    throw std::invalid_argument("ShapeModel: latent of size " + std::to_string(z.size()) + ", the model's is " +
                                std::to_string(model.architecture().latent_dim));
  }
}

}  // namespace

Eigen::VectorXf ShapeModel::Sdf(const LatentCode& z, const Eigen::Matrix3Xf& points) const {
  CheckLatent(*this, z);
  // Blocks of points shared out among the threads, each run through g_f
  // on one thread, instead of every layer split across the threads: small
  // batches (the mesher's levels) then pay no fork and join per layer.
  // The last block is padded to a multiple of kPad points, so that oneDNN
  // meets few distinct shapes (it caches its kernels per shape). Measured
  // on `gcasp bench mesh`-like runs (mug): g_f's share ~9 % faster than one
  // multi-threaded batch; blocks of 128 and 512 no better than 256. Fewer
  // points than a block per thread (the refinements' few hundred) are split
  // evenly among the threads instead: one round of equal blocks.
  constexpr Eigen::Index kBlock = 256, kPad = 32;
  const Eigen::Index n = points.cols();
  const Eigen::Index threads = std::max(1, omp_get_max_threads());
  const Eigen::Index block_size =
      n >= threads * kBlock ? kBlock
                            : std::max<Eigen::Index>(kPad, ((n + threads - 1) / threads + kPad - 1) / kPad * kPad);
  Eigen::VectorXf result(n);
  const torch::Tensor z_tensor = ToTensor(z);
  auto run_block = [&](Eigen::Index block) {
    torch::InferenceMode inference;  // thread-local
    const Eigen::Index begin = block * block_size, count = std::min(block_size, n - begin);
    // The block in network units, padded with zeros; the tensor views it.
    Eigen::Matrix3Xf padded = Eigen::Matrix3Xf::Zero(3, (count + kPad - 1) / kPad * kPad);
    padded.leftCols(count) = points.middleCols(begin, count) * kNetworkFromNocs;
    const torch::Tensor x = torch::from_blob(padded.data(), {padded.cols(), 3}, torch::kFloat32);
    const torch::Tensor distances = impl_->fine->Infer(z_tensor, x);
    std::copy_n(distances.contiguous().data_ptr<float>(), count, result.data() + begin);
  };
  const Eigen::Index blocks = (n + block_size - 1) / block_size;
  if (blocks == 1) {
    run_block(0);  // not through an OpenMP region: libtorch keeps its threads
  } else {
    std::exception_ptr error;  // the first, rethrown after the region
#pragma omp parallel for schedule(dynamic, 1)
    for (Eigen::Index block = 0; block < blocks; ++block) {
      try {
        run_block(block);
      } catch (...) {
#pragma omp critical(gcasp_shape_sdf_error)
        if (!error) error = std::current_exception();
      }
    }
    if (error) std::rethrow_exception(error);
  }
  return result / kNetworkFromNocs;
}

ShapeModel::SdfDerivatives ShapeModel::SdfWithDerivatives(const LatentCode& z, const Eigen::Matrix3Xf& points,
                                                          const Eigen::MatrixXf& latent_directions) const {
  CheckLatent(*this, z);
  if (latent_directions.size() > 0 && latent_directions.rows() != z.size()) {
    throw std::invalid_argument("ShapeModel::SdfWithDerivatives: latent_directions has " +
                                std::to_string(latent_directions.rows()) + " rows, the latent " +
                                std::to_string(z.size()));
  }
  const Eigen::Index n = points.cols();
  const Eigen::Index columns = latent_directions.size() > 0 ? latent_directions.cols() : z.size();
  SdfDerivatives out;
  out.sdf.resize(n);
  out.d_latent.resize(columns, n);
  out.d_point.resize(3, n);
  const torch::Tensor z_tensor = ToTensor(z);
  // [L, K] row-major from Eigen's column-major L x K.
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> directions = latent_directions;
  const torch::Tensor directions_tensor =
      latent_directions.size() > 0 ? torch::from_blob(const_cast<float*>(directions.data()),
                                                      {directions.rows(), directions.cols()}, torch::kFloat32)
                                   : torch::Tensor();
  // Blocks of points shared out among the threads as in Sdf, each through
  // g_f and back on one thread: one block per thread (the refinements' few
  // hundred points then take one round, not two of unequal length), at
  // most 512 points each.
  const Eigen::Index threads = std::max(1, omp_get_max_threads());
  const Eigen::Index block_size = std::clamp<Eigen::Index>((n + threads - 1) / threads, 32, 512);
  auto run_block = [&](Eigen::Index block) {
    const Eigen::Index begin = block * block_size, count = std::min(block_size, n - begin);
    Eigen::Matrix3Xf x_block = points.middleCols(begin, count) * kNetworkFromNocs;
    const torch::Tensor x = torch::from_blob(x_block.data(), {count, 3}, torch::kFloat32);
    const FineDecoderImpl::Derivatives d = impl_->fine->InferWithDerivatives(z_tensor, x, directions_tensor);
    // Network units are twice NOCS units for both x and the distance: the
    // distance and d/dz halve, d/dx is unchanged.
    const torch::Tensor sdf = (d.distance / kNetworkFromNocs).contiguous();
    const torch::Tensor d_latent = (d.d_latent / kNetworkFromNocs).contiguous();  // [count, K], row-major
    const torch::Tensor d_point = d.d_point.contiguous();                         // [count, 3]
    std::copy_n(sdf.data_ptr<float>(), count, out.sdf.data() + begin);
    std::copy_n(d_latent.data_ptr<float>(), count * columns, out.d_latent.data() + begin * columns);  // K x count
    std::copy_n(d_point.data_ptr<float>(), count * 3, out.d_point.data() + begin * 3);
  };
  const Eigen::Index blocks = (n + block_size - 1) / block_size;
  std::exception_ptr error;  // the first, rethrown after the region
#pragma omp parallel for schedule(dynamic, 1) if (blocks > 1)
  for (Eigen::Index block = 0; block < blocks; ++block) {
    try {
      run_block(block);
    } catch (...) {
#pragma omp critical(gcasp_shape_sdf_derivatives_error)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  return out;
}

std::vector<Sphere> ShapeModel::Spheres(const LatentCode& z) const {
  CheckLatent(*this, z);
  torch::InferenceMode inference;
  const torch::Tensor spheres = impl_->coarse->forward(ToTensor(z)).squeeze(0).contiguous();
  const float* data = spheres.data_ptr<float>();
  std::vector<Sphere> result(static_cast<size_t>(spheres.size(0)));
  for (size_t i = 0; i < result.size(); ++i) {
    result[i].center = Eigen::Vector3f(data[4 * i], data[4 * i + 1], data[4 * i + 2]) / kNetworkFromNocs;
    result[i].radius = data[4 * i + 3] / kNetworkFromNocs;
  }
  return result;
}

Eigen::VectorXf ShapeModel::CoarseSdf(const LatentCode& z, const Eigen::Matrix3Xf& points) const {
  CheckLatent(*this, z);
  torch::InferenceMode inference;
  const torch::Tensor spheres = impl_->coarse->forward(ToTensor(z));
  const torch::Tensor distances =
      SphereUnionSdf((ToTensor(points) * kNetworkFromNocs).unsqueeze(0), spheres).squeeze(0).contiguous();
  Eigen::VectorXf result(points.cols());
  std::copy_n(distances.data_ptr<float>(), points.cols(), result.data());
  return result / kNetworkFromNocs;
}

LatentCode ShapeModel::TrainingLatent(int index) const {
  if (index < 0 || index >= static_cast<int>(impl_->training_shape_ids.size())) {
    throw std::out_of_range("ShapeModel::TrainingLatent: index " + std::to_string(index) + " of " +
                            std::to_string(impl_->training_shape_ids.size()));
  }
  return ToLatent(impl_->latent_mu[index]);
}

LatentCode ShapeModel::LatentMean() const {
  if (impl_->training_shape_ids.empty()) return Zero();
  return ToLatent(impl_->latent_mu.detach().mean(0));
}

Eigen::MatrixXf ShapeModel::LatentCovariance() const {
  const int dim = architecture().latent_dim;
  const int64_t n = impl_->latent_mu.size(0);
  if (n < 2) return Eigen::MatrixXf::Identity(dim, dim);
  const torch::Tensor mu = impl_->latent_mu.detach();
  const torch::Tensor centered = mu - mu.mean(0, true);
  const torch::Tensor cov = (centered.t().matmul(centered) / static_cast<double>(n - 1)).contiguous();
  Eigen::MatrixXf result(dim, dim);
  std::copy_n(cov.data_ptr<float>(), dim * dim, result.data());  // symmetric: order irrelevant
  return result;
}

// ------------------------------------------------------------ save / load

namespace {

nlohmann::json ArchitectureJson(const ShapeModelArchitecture& a) {
  return {{"latent_dim", a.latent_dim}, {"num_spheres", a.num_spheres},   {"fine_depth", a.fine_depth},
          {"fine_width", a.fine_width}, {"coarse_depth", a.coarse_depth}, {"coarse_width", a.coarse_width}};
}

}  // namespace

void ShapeModel::Save(const fs::path& dir, const ShapeModelProvenance& provenance) const {
  const fs::path weights = dir / kShapeModelWeightsFile;
  SaveWeights(weights, impl_->NamedTensors());
  nlohmann::json losses = nlohmann::json::object();
  for (const auto& [name, value] : provenance.final_losses) losses[name] = value;
  const nlohmann::json manifest = {
      {"format", kShapeModelManifestFormat},
      {"version", kShapeModelManifestVersion},
      {"category", std::string(Name(impl_->category))},
      {"architecture", ArchitectureJson(impl_->architecture)},
      {"weights", {{"file", kShapeModelWeightsFile}, {"sha256", Sha256OfFile(weights)}}},
      {"training",
       {{"command", provenance.training_command},
        {"data_command", provenance.data_command},
        {"seed", provenance.seed},
        {"epochs", provenance.epochs},
        {"seconds", provenance.training_seconds},
        {"final_losses", losses},
        {"notes", provenance.notes}}},
      {"training_shapes", impl_->training_shape_ids},
  };
  WriteTextAtomically(dir / "manifest.json", manifest.dump(2) + "\n");
  impl_->provenance = provenance;
}

ShapeModel ShapeModel::Load(const fs::path& dir) {
  UseAllCoresForTorch();
  ShapeModelManifest manifest = ReadShapeModelManifest(dir);
  const fs::path& weights = manifest.weights;
  const std::string& sha256 = manifest.weights_sha256;
  ShapeModelProvenance& provenance = manifest.provenance;
  ShapeModel model(manifest.category, manifest.architecture, manifest.training_shape_ids, 0);
  LoadWeightsFile(weights, sha256, model.impl_->NamedTensors());
  provenance.weights_sha256 = sha256;
  model.impl_->provenance = provenance;
  return model;
}

fs::path ShapeModelDir(const fs::path& models_root, Category category) {
  return models_root / std::string(Name(category));
}

LatentCode SampleLatent(const ShapeModel& model, std::mt19937_64& rng) {
  const Eigen::MatrixXf cov = model.LatentCovariance();
  const Eigen::LLT<Eigen::MatrixXf> llt(cov + 1e-6f * Eigen::MatrixXf::Identity(cov.rows(), cov.cols()));
  std::normal_distribution<float> normal;
  LatentCode e(cov.rows());
  for (Eigen::Index k = 0; k < e.size(); ++k) e(k) = normal(rng);
  return model.LatentMean() + llt.matrixL() * e;
}

}  // namespace gcasp
