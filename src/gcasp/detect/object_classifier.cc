#include "gcasp/detect/object_classifier.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/json_number.h"
#include "gcasp/detect/classifier_network.h"
#include "gcasp/segment/segment_input.h"
#include "gcasp/shape/torch_threads.h"
#include "gcasp/shape/weights_file.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

constexpr const char* kManifestFormat = "gcasp-object-classifier";
constexpr int kManifestVersion = 1;
constexpr const char* kWeightsFile = "weights.safetensors";
// The draw of the points at inference (part of the model's behaviour).
constexpr uint64_t kInferenceSeed = 0xc1a55;

torch::Tensor Normed(torch::nn::BatchNorm1d& norm, const torch::Tensor& x) {
  const auto sizes = x.sizes().vec();
  return norm(x.reshape({-1, sizes.back()})).reshape(sizes);
}

}  // namespace

std::string ClassName(int class_index) {
  if (class_index == kNoneClass) return "none";
  if (class_index < 0 || class_index > kNoneClass)
    throw std::invalid_argument("no class " + std::to_string(class_index));
  return std::string(Name(static_cast<Category>(class_index + 1)));
}

void ClassifierArchitecture::Check() const {
  if (num_points < 16) throw std::invalid_argument("ClassifierArchitecture.num_points must be >= 16");
  if (width < 8) throw std::invalid_argument("ClassifierArchitecture.width must be >= 8");
}

ClassifierNetImpl::ClassifierNetImpl(const ClassifierArchitecture& a) {
  const int w = a.width;
  local1 = register_module("local1", torch::nn::Linear(3, w));
  norm1 = register_module("norm1", torch::nn::BatchNorm1d(w));
  local2 = register_module("local2", torch::nn::Linear(w, 2 * w));
  norm2 = register_module("norm2", torch::nn::BatchNorm1d(2 * w));
  local3 = register_module("local3", torch::nn::Linear(2 * w, 8 * w));
  norm3 = register_module("norm3", torch::nn::BatchNorm1d(8 * w));
  head1 = register_module("head1", torch::nn::Linear(8 * w + ClassifierGlobals(a), 4 * w));
  head_norm1 = register_module("head_norm1", torch::nn::BatchNorm1d(4 * w));
  head2 = register_module("head2", torch::nn::Linear(4 * w, 2 * w));
  head_norm2 = register_module("head_norm2", torch::nn::BatchNorm1d(2 * w));
  out = register_module("out", torch::nn::Linear(2 * w, kNumClasses));
}

torch::Tensor ClassifierNetImpl::forward(const torch::Tensor& points, const torch::Tensor& globals) {
  torch::Tensor f = torch::relu(Normed(norm1, local1(points)));
  f = torch::relu(Normed(norm2, local2(f)));
  f = torch::relu(Normed(norm3, local3(f)));
  const torch::Tensor global = std::get<0>(f.max(1));  // [B, 8w]
  torch::Tensor h = torch::relu(head_norm1(head1(torch::cat({global, globals}, 1))));
  h = torch::relu(head_norm2(head2(h)));
  return out(h);
}

ClassifierTensorInput PrepareClassifierInput(const ClassifierInput& in, int num_points, std::mt19937_64& rng,
                                             double scale_factor) {
  const Eigen::Matrix3Xd& points_in_camera = in.points_in_camera;
  if (points_in_camera.cols() == 0) throw std::invalid_argument("ObjectClassifier: no points");
  const std::vector<int> index = SampleCloudIndices(static_cast<int>(points_in_camera.cols()), num_points, rng);
  Eigen::Matrix3Xd sampled(3, num_points);
  for (int i = 0; i < num_points; ++i) sampled.col(i) = points_in_camera.col(index[static_cast<size_t>(i)]);
  const CloudFrame frame = ComputeCloudFrame(sampled);
  ClassifierTensorInput input;
  input.cloud = ToCloudFrame(frame, sampled);
  input.globals[0] = static_cast<float>(std::log(frame.scale * scale_factor / 0.1));
  if (in.up_in_camera) {
    const Eigen::Vector3d up = frame.cloud_from_camera * *in.up_in_camera;
    for (int k = 0; k < 3; ++k) input.globals[static_cast<size_t>(1 + k)] = static_cast<float>(up(k));
    input.globals[4] = 1.0f;
  }
  input.globals[5] = static_cast<float>(std::clamp(in.border_share, 0.0, 1.0));
  return input;
}

ObjectClassifier::ObjectClassifier(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ObjectClassifier::~ObjectClassifier() = default;
ObjectClassifier::ObjectClassifier(ObjectClassifier&&) noexcept = default;
ObjectClassifier& ObjectClassifier::operator=(ObjectClassifier&&) noexcept = default;

ObjectClassifier::ObjectClassifier(const ClassifierArchitecture& architecture, uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  architecture.Check();
  torch::manual_seed(seed);
  impl_->architecture = architecture;
  impl_->network = ClassifierNet(architecture);
  impl_->network->eval();
}

const ClassifierArchitecture& ObjectClassifier::architecture() const { return impl_->architecture; }
const ClassifierProvenance& ObjectClassifier::provenance() const { return impl_->provenance; }
void ObjectClassifier::set_temperature(double temperature) {
  if (!(temperature > 0)) throw std::invalid_argument("ObjectClassifier: the temperature must be > 0");
  impl_->provenance.temperature = temperature;
}

ClassScores ObjectClassifier::ScoresFromLogits(const float* logits) const {
  ClassScores scores;
  const double t = impl_->provenance.temperature;
  const double top = *std::max_element(logits, logits + kNumClasses);
  double sum = 0.0;
  for (int c = 0; c < kNumClasses; ++c)
    sum += scores.probability[static_cast<size_t>(c)] = std::exp((logits[c] - top) / t);
  for (double& p : scores.probability) p /= sum;
  for (int c = 0; c < kNumClasses; ++c) {
    const double p = scores.probability[static_cast<size_t>(c)];
    if (p > scores.best_probability) {
      scores.best = c;
      scores.best_probability = p;
    }
    if (c != kNoneClass && p > scores.best_category_probability) {
      scores.best_category = static_cast<Category>(c + 1);
      scores.best_category_probability = p;
    }
  }
  return scores;
}

ClassScores ObjectClassifier::Classify(const ClassifierInput& input) const {
  std::mt19937_64 rng(kInferenceSeed);
  ClassifierTensorInput prepared = PrepareClassifierInput(input, impl_->architecture.num_points, rng);
  torch::InferenceMode inference;
  const ScopedTorchThreads one_thread(1);
  const int n = impl_->architecture.num_points;
  const torch::Tensor points = torch::from_blob(prepared.cloud.data(), {1, n, 3}, torch::kFloat32);
  const torch::Tensor globals =
      torch::from_blob(prepared.globals.data(), {1, ClassifierGlobals(impl_->architecture)}, torch::kFloat32);
  const torch::Tensor logits = impl_->network->forward(points, globals).contiguous();
  return ScoresFromLogits(logits.data_ptr<float>());
}

void ObjectClassifier::Save(const fs::path& dir, const ClassifierProvenance& provenance) const {
  fs::create_directories(dir);
  const fs::path weights = dir / kWeightsFile;
  SaveWeights(weights, ModuleWeights(*impl_->network));
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : provenance.metrics) metrics[name] = value;
  const nlohmann::json manifest = {{"format", kManifestFormat},
                                   {"version", kManifestVersion},
                                   {"architecture",
                                    {{"num_points", impl_->architecture.num_points},
                                     {"width", impl_->architecture.width},
                                     {"border_input", impl_->architecture.border_input}}},
                                   {"weights", {{"file", kWeightsFile}, {"sha256", Sha256OfFile(weights)}}},
                                   {"temperature", impl_->provenance.temperature},
                                   {"training",
                                    {{"command", provenance.training_command},
                                     {"data_command", provenance.data_command},
                                     {"seed", provenance.seed},
                                     {"epochs", provenance.epochs},
                                     {"steps", provenance.steps},
                                     {"seconds", provenance.training_seconds},
                                     {"held_out", metrics},
                                     {"notes", provenance.notes}}}};
  WriteTextAtomically(dir / "manifest.json", manifest.dump(2) + "\n");
}

ObjectClassifier ObjectClassifier::Load(const fs::path& dir) {
  UseAllCoresForTorch();
  const fs::path manifest_path = dir / "manifest.json";
  if (!fs::exists(manifest_path)) throw std::runtime_error(manifest_path.string() + ": no object classifier manifest");
  auto fail = [&](const std::string& what) { throw std::runtime_error(manifest_path.string() + ": " + what); };
  const nlohmann::json manifest = ReadJsonFile(manifest_path);
  auto impl = std::make_unique<Impl>();
  fs::path weights;
  std::string sha256;
  try {
    if (manifest.at("format").get<std::string>() != kManifestFormat)
      fail("format is not " + std::string(kManifestFormat));
    const int version = JsonInteger<int>(manifest, "version", "");
    if (version != kManifestVersion) {
      fail("version " + std::to_string(version) + "; this gcasp reads version " + std::to_string(kManifestVersion));
    }
    impl->architecture.num_points = JsonInteger<int>(manifest.at("architecture"), "num_points", "architecture");
    impl->architecture.width = JsonInteger<int>(manifest.at("architecture"), "width", "architecture");
    impl->architecture.border_input = manifest.at("architecture").value("border_input", false);
    impl->architecture.Check();
    const std::string file = manifest.at("weights").at("file").get<std::string>();
    if (file.empty() || file == "." || file == ".." || fs::path(file) != fs::path(file).filename()) {
      fail("weights.file '" + file + "' is not a file name in the classifier's folder");
    }
    weights = dir / file;
    sha256 = manifest.at("weights").at("sha256").get<std::string>();
    ClassifierProvenance& p = impl->provenance;
    p.temperature = manifest.at("temperature").get<double>();
    if (!(p.temperature > 0) || !std::isfinite(p.temperature)) fail("temperature must be a number > 0");
    const auto& t = manifest.at("training");
    p.training_command = t.at("command").get<std::string>();
    p.data_command = t.at("data_command").get<std::string>();
    p.seed = JsonInteger<uint64_t>(t, "seed", "training");
    p.epochs = JsonInteger<int>(t, "epochs", "training");
    p.steps = JsonInteger<int64_t>(t, "steps", "training");
    p.training_seconds = t.at("seconds").get<double>();
    for (const auto& [name, value] : t.at("held_out").items()) p.metrics.emplace_back(name, value.get<double>());
    p.notes = t.at("notes").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("bad manifest: ") + e.what());
  } catch (const std::invalid_argument& e) {
    fail(std::string("bad manifest: ") + e.what());
  }
  impl->provenance.weights_sha256 = sha256;
  impl->network = ClassifierNet(impl->architecture);
  LoadWeightsFile(weights, sha256, ModuleWeights(*impl->network));
  impl->network->eval();
  return ObjectClassifier(std::move(impl));
}

fs::path ClassifierModelDir(const fs::path& models_root) { return models_root / "classify"; }

}  // namespace gcasp
