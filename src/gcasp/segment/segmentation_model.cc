#include "gcasp/segment/segmentation_model.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/segment/primitive_labels.h"
#include "gcasp/segment/segment_input.h"
#include "gcasp/segment/segment_networks.h"
#include "gcasp/segment/segmentation_manifest.h"
#include "gcasp/shape/torch_threads.h"
#include "gcasp/shape/weights_file.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

// The draw of the points at inference (any fixed value; part of the model's
// behaviour, so not an option).
constexpr uint64_t kInferenceSeed = 0x5e6e17;

// Batch norm over every point of the batch: x [..., C].
torch::Tensor Normed(torch::nn::BatchNorm1d& norm, const torch::Tensor& x) {
  const auto sizes = x.sizes().vec();
  return norm(x.reshape({-1, sizes.back()})).reshape(sizes);
}

}  // namespace

PartSegmenterImpl::PartSegmenterImpl(const SegmentationArchitecture& a) : architecture(a) {
  const int w = a.width;
  const bool edge = a.kind == SegmentationKind::kEdgeConv;
  first_point = register_module("first_point", torch::nn::Linear(3, w));
  first_category =
      register_module("first_category", torch::nn::Linear(torch::nn::LinearOptions(kNumCategories, w).bias(false)));
  first_norm = register_module("first_norm", torch::nn::BatchNorm1d(w));
  if (edge) {
    first_neighbour = register_module("first_neighbour", torch::nn::Linear(torch::nn::LinearOptions(3, w).bias(false)));
    edge_second = register_module("edge_second", torch::nn::Linear(w, w));
    edge_norm = register_module("edge_norm", torch::nn::BatchNorm1d(w));
  }
  local2 = register_module("local2", torch::nn::Linear(w, 2 * w));
  norm2 = register_module("norm2", torch::nn::BatchNorm1d(2 * w));
  global3 = register_module("global3", torch::nn::Linear(2 * w, 8 * w));
  norm3 = register_module("norm3", torch::nn::BatchNorm1d(8 * w));
  head_local = register_module("head_local", torch::nn::Linear(3 * w, 4 * w));
  head_global = register_module("head_global", torch::nn::Linear(torch::nn::LinearOptions(8 * w, 4 * w).bias(false)));
  head_category =
      register_module("head_category", torch::nn::Linear(torch::nn::LinearOptions(kNumCategories, 4 * w).bias(false)));
  head_norm1 = register_module("head_norm1", torch::nn::BatchNorm1d(4 * w));
  head2 = register_module("head2", torch::nn::Linear(4 * w, 2 * w));
  head_norm2 = register_module("head_norm2", torch::nn::BatchNorm1d(2 * w));
  out = register_module("out", torch::nn::Linear(2 * w, a.num_primitives + 1));
}

torch::Tensor PartSegmenterImpl::forward(const torch::Tensor& points, const torch::Tensor& categories) {
  const torch::Tensor category = categories.unsqueeze(1);  // [B, 1, K]
  torch::Tensor f1;
  if (architecture.kind == SegmentationKind::kEdgeConv) {
    // EdgeConv: h(x_i, x_j - x_i) = A x_i + B (x_j - x_i) = (A - B) x_i + B x_j,
    // so both parts are per-point maps and only B x_j is gathered per edge.
    const int64_t b = points.size(0), n = points.size(1), k = architecture.neighbours;
    const torch::Tensor distances = torch::cdist(points, points);                            // [B, N, N]
    const torch::Tensor neighbours = std::get<1>(distances.topk(k, -1, /*largest=*/false));  // [B, N, k]
    const torch::Tensor centre_part = first_point(points) - first_neighbour(points) + first_category(category);
    const torch::Tensor neighbour_part = first_neighbour(points);  // [B, N, w]
    const int64_t w = neighbour_part.size(2);
    // Rows of the flattened [B * N, w] (index_select's backward is a cheap
    // scatter, unlike gather on an expanded [B, N, N, w]).
    const torch::Tensor rows = (neighbours + torch::arange(b, neighbours.options()).view({b, 1, 1}) * n).view({-1});
    const torch::Tensor gathered = neighbour_part.reshape({b * n, w}).index_select(0, rows).view({b, n, k, w});
    torch::Tensor e = torch::relu(Normed(first_norm, centre_part.unsqueeze(2) + gathered));  // [B, N, k, w]
    e = torch::relu(Normed(edge_norm, edge_second(e)));
    f1 = std::get<0>(e.max(2));
  } else {
    f1 = torch::relu(Normed(first_norm, first_point(points) + first_category(category)));
  }
  const torch::Tensor f2 = torch::relu(Normed(norm2, local2(f1)));
  const torch::Tensor f3 = torch::relu(Normed(norm3, global3(f2)));
  const torch::Tensor global = std::get<0>(f3.max(1, /*keepdim=*/true));  // [B, 1, 8w]
  torch::Tensor h = head_local(torch::cat({f1, f2}, 2)) + head_global(global) + head_category(category);
  h = torch::relu(Normed(head_norm1, h));
  h = torch::relu(Normed(head_norm2, head2(h)));
  return out(h);
}

torch::Tensor CategoryOneHot(const std::vector<Category>& categories) {
  torch::Tensor one_hot = torch::zeros({static_cast<int64_t>(categories.size()), kNumCategories}, torch::kFloat32);
  for (size_t i = 0; i < categories.size(); ++i) one_hot[static_cast<int64_t>(i)][Id(categories[i]) - 1] = 1.0f;
  return one_hot;
}

SegmentationModel::SegmentationModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SegmentationModel::~SegmentationModel() = default;
SegmentationModel::SegmentationModel(SegmentationModel&&) noexcept = default;
SegmentationModel& SegmentationModel::operator=(SegmentationModel&&) noexcept = default;

SegmentationModel::SegmentationModel(const SegmentationArchitecture& architecture, uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  architecture.Check();
  torch::manual_seed(seed);
  impl_->architecture = architecture;
  impl_->network = PartSegmenter(architecture);
  impl_->network->eval();
}

const SegmentationArchitecture& SegmentationModel::architecture() const { return impl_->architecture; }
const SegmentationProvenance& SegmentationModel::provenance() const { return impl_->provenance; }

namespace {

// "camera and laptop", for messages.
std::string CategoryList(const std::vector<Category>& categories) {
  std::string out;
  for (size_t i = 0; i < categories.size(); ++i) {
    if (i > 0) out += i + 1 == categories.size() ? " and " : ", ";
    out += Name(categories[i]);
  }
  return out;
}

}  // namespace

bool SegmentationModel::Serves(Category category) const {
  const std::vector<Category>& trained = impl_->provenance.categories;
  return trained.empty() || std::find(trained.begin(), trained.end(), category) != trained.end();
}

PointLabels SegmentationModel::Segment(Category category, const Eigen::Matrix3Xd& points_in_camera,
                                       const Eigen::Vector3d* up_in_camera) const {
  if (points_in_camera.cols() == 0) throw std::invalid_argument("SegmentationModel::Segment: no points");
  if (!Serves(category)) {
    throw std::invalid_argument("SegmentationModel::Segment: the network was trained on " +
                                CategoryList(impl_->provenance.categories) + " only, not on " +
                                std::string(Name(category)));
  }
  const int n = impl_->architecture.num_points;
  std::mt19937_64 rng(kInferenceSeed);
  PointLabels result;
  result.source_index = SampleCloudIndices(static_cast<int>(points_in_camera.cols()), n, rng);
  Eigen::Matrix3Xd sampled(3, n);
  for (int i = 0; i < n; ++i) sampled.col(i) = points_in_camera.col(result.source_index[static_cast<size_t>(i)]);
  const Eigen::Matrix3Xf cloud = ToCloudFrame(
      ComputeCloudFrame(sampled, impl_->architecture.axes, up_in_camera ? *up_in_camera : AssumedUpInCamera()),
      sampled);

  torch::InferenceMode inference;
  // The network on one libtorch thread: its probabilities, which weight the
  // primitive centres, then do not depend on the process's thread count
  // (with two they differed in the last bits, and every estimate with them).
  // 1024 points take ~2.5 ms so (measured with a training run on the other
  // core, where two threads took 7-200 ms).
  const ScopedTorchThreads one_thread(1);
  const torch::Tensor input =
      torch::from_blob(const_cast<float*>(cloud.data()), {1, n, 3}, torch::kFloat32);  // column-major 3xN = [N, 3]
  const torch::Tensor logits = impl_->network->forward(input, CategoryOneHot({category}))[0];  // [N, C]
  const auto [probability, label] = torch::softmax(logits, 1).max(1);
  const auto p = probability.accessor<float, 1>();
  const auto l = label.accessor<int64_t, 1>();
  const int dust = impl_->architecture.num_primitives;
  result.labels.resize(static_cast<size_t>(n));
  result.confidences.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    result.labels[static_cast<size_t>(i)] = l[i] == dust ? kDustLabel : static_cast<int>(l[i]);
    result.confidences[static_cast<size_t>(i)] = p[i];
  }
  return result;
}

namespace {

nlohmann::json ArchitectureJson(const SegmentationArchitecture& a) {
  return {{"kind", Name(a.kind)}, {"num_points", a.num_points}, {"num_primitives", a.num_primitives},
          {"width", a.width},     {"neighbours", a.neighbours}, {"axes", Name(a.axes)}};
}

}  // namespace

void SegmentationModel::Save(const fs::path& dir, const SegmentationProvenance& provenance) const {
  fs::create_directories(dir);
  const fs::path weights = dir / kSegmentationWeightsFile;
  SaveWeights(weights, ModuleWeights(*impl_->network));
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : provenance.metrics) metrics[name] = value;
  nlohmann::json shape_models = nlohmann::json::object();
  for (const auto& [category, sha] : provenance.shape_models_sha256)
    shape_models[std::string(gcasp::Name(category))] = sha;
  nlohmann::json manifest = {{"format", kSegmentationManifestFormat},
                             {"version", kSegmentationManifestVersion},
                             {"architecture", ArchitectureJson(impl_->architecture)},
                             {"weights", {{"file", kSegmentationWeightsFile}, {"sha256", Sha256OfFile(weights)}}},
                             {"shape_models_sha256", shape_models},
                             {"training",
                              {{"command", provenance.training_command},
                               {"data_command", provenance.data_command},
                               {"seed", provenance.seed},
                               {"epochs", provenance.epochs},
                               {"steps", provenance.steps},
                               {"seconds", provenance.training_seconds},
                               {"held_out", metrics},
                               {"notes", provenance.notes}}}};
  // Written only for a network of some categories, so that an all-category
  // network's manifest reads as before.
  if (!provenance.categories.empty()) {
    std::vector<std::string> names;
    for (Category c : provenance.categories) names.emplace_back(gcasp::Name(c));
    manifest["training"]["categories"] = names;
  }
  WriteTextAtomically(dir / "manifest.json", manifest.dump(2) + "\n");
}

SegmentationModel SegmentationModel::Load(const fs::path& dir) {
  UseAllCoresForTorch();
  SegmentationManifest manifest = ReadSegmentationManifest(dir);
  const fs::path& weights = manifest.weights;
  const std::string& sha256 = manifest.weights_sha256;
  auto impl = std::make_unique<Impl>();
  impl->architecture = manifest.architecture;
  impl->provenance = std::move(manifest.provenance);
  impl->provenance.weights_sha256 = sha256;
  impl->network = PartSegmenter(impl->architecture);
  LoadWeightsFile(weights, sha256, ModuleWeights(*impl->network));
  impl->network->eval();
  return SegmentationModel(std::move(impl));
}

fs::path SegmentationModelDir(const fs::path& models_root) { return models_root / "segment"; }

}  // namespace gcasp
