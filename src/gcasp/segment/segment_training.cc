#include "gcasp/segment/segment_training.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/segment/primitive_labels.h"
#include "gcasp/segment/segment_input.h"
#include "gcasp/segment/segment_networks.h"
#include "gcasp/shape/torch_threads.h"
#include "gcasp/shape/training_checkpoint.h"
#include "gcasp/shape/weights_file.h"

namespace gcasp {
namespace fs = std::filesystem;

void SegmentTrainingOptions::Check() const {
  if (examples_path.empty()) throw std::invalid_argument("SegmentTrainingOptions.examples_path is empty");
  if (held_out_max < 1) throw std::invalid_argument("SegmentTrainingOptions.held_out_max must be >= 1");
  architecture.Check();
  if (epochs < 1) throw std::invalid_argument("SegmentTrainingOptions.epochs must be >= 1");
  if (batch < 2) throw std::invalid_argument("SegmentTrainingOptions.batch must be >= 2");
  if (!(learning_rate > 0)) throw std::invalid_argument("SegmentTrainingOptions.learning_rate must be > 0");
  if (!(final_learning_rate_factor > 0 && final_learning_rate_factor <= 1)) {
    throw std::invalid_argument("SegmentTrainingOptions.final_learning_rate_factor must be in (0, 1]");
  }
  if (!(center_shift >= 0)) throw std::invalid_argument("SegmentTrainingOptions.center_shift must be >= 0");
  if (!(scale_jitter >= 0 && scale_jitter < 1))
    throw std::invalid_argument("SegmentTrainingOptions.scale_jitter must be in [0, 1)");
  if (!(point_jitter >= 0)) throw std::invalid_argument("SegmentTrainingOptions.point_jitter must be >= 0");
  if (!(assumed_up_share >= 0 && assumed_up_share <= 1)) {
    throw std::invalid_argument("SegmentTrainingOptions.assumed_up_share must be in [0, 1]");
  }
  if (!(checkpoint_minutes > 0)) throw std::invalid_argument("SegmentTrainingOptions.checkpoint_minutes must be > 0");
  std::vector<Category> sorted = categories;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    throw std::invalid_argument("SegmentTrainingOptions.categories names a category twice");
  }
}

namespace {

// The up an example was found with, or the camera's where it had no plane.
Eigen::Vector3d ExampleUp(const SegmentExample& e) {
  return e.up_in_camera ? e.up_in_camera->cast<double>() : AssumedUpInCamera();
}

// Counts of one category (or all): points right, points, dust true,
// predicted and both.
struct SegmentCounts {
  int64_t right = 0, points = 0, dust_true = 0, dust_predicted = 0, dust_both = 0;
  void Add(const SegmentCounts& o) {
    right += o.right, points += o.points, dust_true += o.dust_true;
    dust_predicted += o.dust_predicted, dust_both += o.dust_both;
  }
  double Accuracy() const { return points > 0 ? static_cast<double>(right) / static_cast<double>(points) : 0.0; }
  std::pair<double, double> Dust() const {
    return {dust_predicted > 0 ? static_cast<double>(dust_both) / static_cast<double>(dust_predicted) : 0.0,
            dust_true > 0 ? static_cast<double>(dust_both) / static_cast<double>(dust_true) : 0.0};
  }
};

// One example's counts: its labels against the best of its label sets.
SegmentCounts CountExample(const SegmentExample& e, const PointLabels& labels) {
  SegmentCounts c;
  const int sets = e.symmetric ? static_cast<int>(e.labels.rows()) : 1;
  for (int k = 0; k < sets; ++k) {
    int64_t r = 0;
    for (size_t p = 0; p < labels.labels.size(); ++p) r += labels.labels[p] == e.labels(k, labels.source_index[p]);
    c.right = std::max(c.right, r);
  }
  for (size_t p = 0; p < labels.labels.size(); ++p) {
    const bool truly = e.labels(0, labels.source_index[p]) == kDustLabel;
    const bool said = labels.labels[p] == kDustLabel;
    c.dust_true += truly;
    c.dust_predicted += said;
    c.dust_both += truly && said;
  }
  c.points = static_cast<int64_t>(labels.labels.size());
  return c;
}

}  // namespace

SegmentationMetrics EvaluateSegmentation(const SegmentationModel& model, const SegmentExamples& examples,
                                         int max_examples) {
  SegmentationMetrics m;
  const size_t limit = max_examples > 0 ? static_cast<size_t>(max_examples) : examples.examples.size();
  size_t n = 0;
  std::map<Category, SegmentCounts> per_category;
  SegmentCounts all;
  const auto start = std::chrono::steady_clock::now();
  for (const SegmentExample& e : examples.examples) {
    if (n == limit) break;
    if (!model.Serves(e.category)) continue;
    ++n;
    const Eigen::Vector3d up = ExampleUp(e);
    const SegmentCounts c = CountExample(e, model.Segment(e.category, e.points_in_camera.cast<double>(), &up));
    per_category[e.category].Add(c);
    all.Add(c);
    ++m.objects_per_category[e.category];
  }
  m.num_objects = static_cast<int>(n);
  if (n > 0) m.seconds_per_object = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / n;
  m.num_points = all.points;
  m.accuracy = all.Accuracy();
  std::tie(m.dust_precision, m.dust_recall) = all.Dust();
  for (const auto& [category, c] : per_category) {
    m.accuracy_per_category[category] = c.Accuracy();
    m.dust_per_category[category] = c.Dust();
  }
  return m;
}

std::string SegmentationMetricsJson(const SegmentationMetrics& m, int indent) {
  nlohmann::json per_category = nlohmann::json::object();
  for (const auto& [category, accuracy] : m.accuracy_per_category) {
    per_category[std::string(Name(category))] = {{"accuracy", accuracy},
                                                 {"objects", m.objects_per_category.at(category)},
                                                 {"dust_precision", m.dust_per_category.at(category).first},
                                                 {"dust_recall", m.dust_per_category.at(category).second}};
  }
  return nlohmann::json{{"objects", m.num_objects},     {"points", m.num_points},
                        {"accuracy", m.accuracy},       {"dust_precision", m.dust_precision},
                        {"dust_recall", m.dust_recall}, {"ms_per_object", 1e3 * m.seconds_per_object},
                        {"per_category", per_category}}
      .dump(indent);
}

namespace {

struct Batch {
  torch::Tensor points;      // [B, N, 3]
  torch::Tensor labels;      // [B, K, N], class indices (dust = N_c)
  torch::Tensor symmetric;   // [B] bool
  torch::Tensor categories;  // [B, 6]
};

// The examples `chosen`, each with a fresh draw of points and a perturbed
// cloud frame.
Batch MakeBatch(const SegmentExamples& data, const std::vector<int>& chosen, const SegmentTrainingOptions& o,
                std::mt19937_64& rng) {
  const int b = static_cast<int>(chosen.size()), n = o.architecture.num_points, k = data.yaw_steps;
  Batch batch;
  batch.points = torch::empty({b, n, 3}, torch::kFloat32);
  batch.labels = torch::empty({b, k, n}, torch::kInt64);
  batch.symmetric = torch::empty({b}, torch::kBool);
  std::vector<Category> categories;
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  auto points = batch.points.accessor<float, 3>();
  auto labels = batch.labels.accessor<int64_t, 3>();
  for (int i = 0; i < b; ++i) {
    const SegmentExample& e = data.examples[static_cast<size_t>(chosen[static_cast<size_t>(i)])];
    const std::vector<int> index = SampleCloudIndices(static_cast<int>(e.points_in_camera.cols()), n, rng);
    Eigen::Matrix3Xd sampled(3, n);
    for (int p = 0; p < n; ++p) sampled.col(p) = e.points_in_camera.col(index[static_cast<size_t>(p)]).cast<double>();
    // View runs draw nothing here, so their draws stay as they were.
    const bool assume_up = o.architecture.axes == CloudAxes::kGravity && o.assumed_up_share > 0 &&
                           std::uniform_real_distribution<double>(0.0, 1.0)(rng) < o.assumed_up_share;
    const Eigen::Vector3d up = assume_up ? AssumedUpInCamera() : ExampleUp(e);
    CloudFrame frame = ComputeCloudFrame(sampled, o.architecture.axes, up);
    for (int a = 0; a < 3; ++a) frame.center_in_camera(a) += o.center_shift * frame.scale * gauss(rng);
    frame.scale *= 1.0 + o.scale_jitter * uniform(rng);
    Eigen::Matrix3Xf cloud = ToCloudFrame(frame, sampled);
    for (int p = 0; p < n; ++p) {
      for (int a = 0; a < 3; ++a) points[i][p][a] = cloud(a, p) + static_cast<float>(o.point_jitter * gauss(rng));
      for (int s = 0; s < k; ++s) {
        const int label = e.labels(s, index[static_cast<size_t>(p)]);
        labels[i][s][p] = label == kDustLabel ? data.num_primitives : label;
      }
    }
    batch.symmetric[i] = e.symmetric;
    categories.push_back(e.category);
  }
  batch.categories = CategoryOneHot(categories);
  return batch;
}

// Mean over the batch of each example's mean cross-entropy, the best label
// set for symmetric examples and set 0 for the others.
torch::Tensor BatchLoss(const torch::Tensor& logits, const Batch& batch) {
  const int64_t k = batch.labels.size(1);
  const torch::Tensor log_p = torch::log_softmax(logits, 2);  // [B, N, C]
  // [B, K, N]: -log p of each set's label.
  const torch::Tensor nll = -log_p.unsqueeze(1).expand({-1, k, -1, -1}).gather(3, batch.labels.unsqueeze(3)).squeeze(3);
  const torch::Tensor per_set = nll.mean(2);  // [B, K]
  const torch::Tensor best = std::get<0>(per_set.min(1));
  return torch::where(batch.symmetric, best, per_set.select(1, 0)).mean();
}

int64_t OptionsKey(const SegmentTrainingOptions& o, size_t num_examples, const std::string& initial_sha256) {
  const auto& a = o.architecture;
  nlohmann::json j = {{"arch", {Name(a.kind), a.num_points, a.num_primitives, a.width, a.neighbours}},
                      {"examples", num_examples},
                      {"epochs", o.epochs},
                      {"batch", o.batch},
                      {"lr", {o.learning_rate, o.final_learning_rate_factor}},
                      {"augment", {o.center_shift, o.scale_jitter, o.point_jitter}},
                      {"seed", o.seed}};
  if (!initial_sha256.empty()) j["initial"] = initial_sha256;
  if (a.axes != CloudAxes::kView) j["axes"] = {Name(a.axes), o.assumed_up_share};  // keeps the keys of view runs
  if (!o.categories.empty()) {
    for (Category c : o.categories) j["categories"].push_back(Id(c));
  }
  return TrainingOptionsKey(j.dump());
}

void AppendLog(const fs::path& path, const nlohmann::json& line) {
  if (!path.empty()) AppendTrainingLog(path, line.dump());
}

}  // namespace

namespace {

double LearningRate(const SegmentTrainingOptions& o, int64_t step, int64_t total_steps) {
  const double t = static_cast<double>(step) / static_cast<double>(std::max<int64_t>(total_steps, 1));
  const double f = o.final_learning_rate_factor;
  return o.learning_rate * (f + (1.0 - f) * 0.5 * (1.0 + std::cos(std::numbers::pi * t)));
}

// The examples of each epoch in order, a function of the seed and the epoch
// (shuffled once per epoch).
class EpochOrders {
 public:
  EpochOrders(uint64_t seed, int count) : seed_(seed), count_(count) {}
  const std::vector<int>& Of(int epoch) {
    if (epoch != epoch_) {
      order_.resize(static_cast<size_t>(count_));
      std::iota(order_.begin(), order_.end(), 0);
      std::mt19937_64 rng(seed_ * 7919ull + static_cast<uint64_t>(epoch) * 104729ull + 17);
      std::shuffle(order_.begin(), order_.end(), rng);
      epoch_ = epoch;
    }
    return order_;
  }

 private:
  uint64_t seed_;
  int count_;
  int epoch_ = -1;
  std::vector<int> order_;
};

// Keeps the examples of `categories` (all when empty).
void KeepCategories(const std::vector<Category>& categories, SegmentExamples& data) {
  if (categories.empty()) return;
  std::erase_if(data.examples, [&](const SegmentExample& e) {
    return std::find(categories.begin(), categories.end(), e.category) == categories.end();
  });
}

// The held-out examples, read once their file exists (a data job may still
// be writing it when training starts).
class HeldOutExamples {
 public:
  HeldOutExamples(fs::path path, std::vector<Category> categories)
      : path_(std::move(path)), categories_(std::move(categories)) {
    Get();
  }
  const SegmentExamples& Get() {
    if (examples_.examples.empty() && !path_.empty() && fs::exists(path_)) {
      examples_ = ReadSegmentExamples(path_);
      KeepCategories(categories_, examples_);
      LOG(INFO) << "segmentation training: " << examples_.examples.size() << " held-out examples from "
                << path_.string();
    }
    return examples_;
  }

 private:
  fs::path path_;
  std::vector<Category> categories_;
  SegmentExamples examples_;
};

// One Adam step on the batch at `step` of the epoch's `order`, every draw
// seeded by (seed, step); returns the batch's loss.
double TrainStep(PartSegmenter& network, torch::optim::Adam& optimizer, const SegmentExamples& data,
                 const std::vector<int>& order, int64_t step, int64_t steps_per_epoch, int64_t total_steps,
                 const SegmentTrainingOptions& o) {
  const auto first = order.begin() + (step % steps_per_epoch) * o.batch;
  std::mt19937_64 rng(o.seed * 1000003ull + static_cast<uint64_t>(step));
  torch::manual_seed(o.seed * 1000003ull + static_cast<uint64_t>(step));
  const Batch batch = MakeBatch(data, std::vector<int>(first, first + o.batch), o, rng);
  for (auto& group : optimizer.param_groups()) {
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(LearningRate(o, step, total_steps));
  }
  const torch::Tensor loss = BatchLoss(network->forward(batch.points, batch.categories), batch);
  optimizer.zero_grad();
  loss.backward();
  optimizer.step();
  return loss.item<double>();
}

// `progress` with the held-out metrics after an epoch, to the log and the
// callback.
void ReportProgress(SegmentTrainingProgress progress, bool epoch_end, SegmentationModel& model,
                    HeldOutExamples& held_out, const SegmentTrainingOptions& o,
                    const SegmentProgressCallback& on_progress) {
  if (epoch_end && !held_out.Get().examples.empty()) {
    PartSegmenter& network = model.impl().network;
    network->eval();
    progress.has_metrics = true;
    progress.held_out = EvaluateSegmentation(model, held_out.Get(), o.held_out_max);
    network->train();
  }
  nlohmann::json line = {
      {"step", progress.step}, {"epoch", progress.epoch}, {"loss", progress.loss}, {"seconds", progress.seconds}};
  if (progress.has_metrics) line["held_out"] = nlohmann::json::parse(SegmentationMetricsJson(progress.held_out));
  AppendLog(o.log_path, line);
  if (on_progress) on_progress(progress);
}

// The step and training seconds of the checkpoint at `path` (its weights
// and optimizer state loaded), or 0 and 0 when there is none.
std::pair<int64_t, double> Resume(const fs::path& path, PartSegmenter& network, torch::optim::Adam& optimizer,
                                  int64_t key) {
  if (path.empty() || !fs::exists(path)) return {0, 0.0};
  const auto [step, seconds] = LoadTrainingCheckpoint(path, ModuleTensors(*network), optimizer, key, "steps");
  LOG(INFO) << "segmentation training: resumed " << path.string() << " at step " << step;
  return {step, seconds};
}

// The network of options.initial_model, checked against this run's
// architecture and the examples' shape models.
SegmentationModel LoadInitialModel(const SegmentTrainingOptions& o, const SegmentExamples& data) {
  SegmentationModel model = SegmentationModel::Load(o.initial_model);
  const SegmentationArchitecture &a = model.architecture(), &b = o.architecture;
  if (a.kind != b.kind || a.num_points != b.num_points || a.num_primitives != b.num_primitives || a.width != b.width ||
      (a.kind == SegmentationKind::kEdgeConv && a.neighbours != b.neighbours)) {
    throw std::runtime_error(o.initial_model.string() + ": the initial network's architecture (" +
                             std::string(Name(a.kind)) + ", width " + std::to_string(a.width) + ", " +
                             std::to_string(a.num_points) + " points, " + std::to_string(a.num_primitives) +
                             " primitives) is not this run's");
  }
  if (model.provenance().shape_models_sha256 != data.shape_models_sha256) {
    throw std::runtime_error(o.initial_model.string() +
                             ": the initial network was trained for other shape models than the examples'");
  }
  return model;
}

// Copies `from`'s parameters and buffers into `to` (the same architecture).
void CopyWeights(const PartSegmenter& from, PartSegmenter& to) {
  torch::NoGradGuard no_grad;
  const auto source = ModuleTensors(*from);
  auto target = ModuleTensors(*to);
  CHECK_EQ(source.size(), target.size());
  for (size_t i = 0; i < source.size(); ++i) {
    CHECK_EQ(source[i].first, target[i].first);
    target[i].second.copy_(source[i].second);
  }
}

SegmentExamples ReadTrainingExamples(const fs::path& path, const std::vector<fs::path>& more,
                                     const std::vector<Category>& categories, int batch) {
  SegmentExamples data = ReadSegmentExamples(path);
  for (const fs::path& other : more) {
    SegmentExamples next = ReadSegmentExamples(other);
    if (next.yaw_steps != data.yaw_steps || next.num_primitives != data.num_primitives ||
        next.shape_models_sha256 != data.shape_models_sha256) {
      throw std::runtime_error(other.string() + ": its yaw steps, primitives or shape models are not those of " +
                               path.string());
    }
    data.data_command += " && " + next.data_command;
    data.examples.insert(data.examples.end(), std::make_move_iterator(next.examples.begin()),
                         std::make_move_iterator(next.examples.end()));
  }
  KeepCategories(categories, data);
  if (static_cast<int>(data.examples.size()) < batch) {
    throw std::runtime_error(path.string() + ": " + std::to_string(data.examples.size()) + " examples" +
                             (categories.empty() ? "" : " of the categories trained") + ", fewer than one batch");
  }
  return data;
}

}  // namespace

SegmentTrainingResult TrainSegmentationModel(const SegmentTrainingOptions& options,
                                             const SegmentProgressCallback& on_progress) {
  options.Check();
  // One trainer per checkpoint: a second one refuses, naming the lock file.
  std::optional<FileLock> checkpoint_lock;
  if (!options.checkpoint_path.empty()) checkpoint_lock = LockTrainingCheckpoint(options.checkpoint_path);
  SegmentTrainingOptions o = options;
  std::sort(o.categories.begin(), o.categories.end());
  const SegmentExamples data = ReadTrainingExamples(o.examples_path, o.more_examples_paths, o.categories, o.batch);
  HeldOutExamples held_out(o.held_out_path, o.categories);
  o.architecture.num_primitives = data.num_primitives;
  // The thread count for the whole run (restored after): the same options
  // give the same network whatever was loaded before in the process.
  const ScopedTorchThreads threads(o.threads);
  LOG(INFO) << "segmentation training: " << data.examples.size() << " examples from " << o.examples_path.string()
            << ", " << held_out.Get().examples.size() << " held out (so far); " << Name(o.architecture.kind)
            << " width " << o.architecture.width << ", " << at::get_num_threads() << " threads";

  SegmentTrainingResult result{.model = SegmentationModel(o.architecture, o.seed),
                               .held_out = {},
                               .shape_models_sha256 = data.shape_models_sha256,
                               .data_command = data.data_command,
                               .categories = o.categories,
                               .initial_model = {}};
  PartSegmenter& network = result.model.impl().network;
  if (!o.initial_model.empty()) {
    const SegmentationModel initial = LoadInitialModel(o, data);
    CopyWeights(initial.impl().network, network);
    result.initial_model = initial.provenance();
    LOG(INFO) << "segmentation training: from the weights of " << o.initial_model.string() << " (sha256 "
              << initial.provenance().weights_sha256 << ")";
  }
  torch::optim::Adam optimizer(network->parameters(), torch::optim::AdamOptions(o.learning_rate));
  const int64_t key =
      OptionsKey(o, data.examples.size(), result.initial_model ? result.initial_model->weights_sha256 : "");
  auto [step, seconds_before] = Resume(o.checkpoint_path, network, optimizer, key);
  const int num = static_cast<int>(data.examples.size());
  const int64_t steps_per_epoch = num / o.batch;  // the last partial batch of an epoch is dropped
  const int64_t total_steps = steps_per_epoch * o.epochs;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_checkpoint = start;
  auto minutes_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count() / 60; };
  int64_t steps_this_run = 0, steps_since_report = 0;
  double loss_since_report = 0.0;
  network->train();
  EpochOrders orders(o.seed, num);
  while (step < total_steps) {
    const std::vector<int>& order = orders.Of(static_cast<int>(step / steps_per_epoch));
    const double loss = TrainStep(network, optimizer, data, order, step, steps_per_epoch, total_steps, o);
    ++step;
    ++steps_this_run;
    loss_since_report += loss;
    ++steps_since_report;
    result.seconds = seconds_before + minutes_since(start) * 60;
    const bool epoch_end = step % steps_per_epoch == 0;
    const bool stop = (o.max_minutes_this_run > 0 && minutes_since(start) >= o.max_minutes_this_run) ||
                      (o.max_steps_this_run > 0 && steps_this_run >= o.max_steps_this_run);
    if (step % 50 == 0 || epoch_end || stop || step == total_steps) {
      ReportProgress({.epoch = static_cast<int>((step - 1) / steps_per_epoch) + 1,
                      .step = step,
                      .total_steps = total_steps,
                      .loss = loss_since_report / static_cast<double>(steps_since_report),
                      .seconds = result.seconds,
                      .held_out = {}},
                     epoch_end, result.model, held_out, o, on_progress);
      loss_since_report = 0.0;
      steps_since_report = 0;
    }
    if (!o.checkpoint_path.empty() &&
        (epoch_end || stop || step == total_steps || minutes_since(last_checkpoint) >= o.checkpoint_minutes)) {
      SaveTrainingCheckpoint(o.checkpoint_path, ModuleTensors(*network), optimizer, key, "steps", step, result.seconds);
      last_checkpoint = Clock::now();
    }
    if (stop) break;
  }
  network->eval();
  result.steps_done = step;
  result.epochs_done = static_cast<int>(step / std::max<int64_t>(steps_per_epoch, 1));
  result.finished = step >= total_steps;
  const double run_seconds = minutes_since(start) * 60;
  result.examples_per_second = run_seconds > 0 ? steps_this_run * o.batch / run_seconds : 0.0;
  if (!held_out.Get().examples.empty()) {
    result.held_out = EvaluateSegmentation(result.model, held_out.Get(), o.held_out_max);
  }
  return result;
}

}  // namespace gcasp
