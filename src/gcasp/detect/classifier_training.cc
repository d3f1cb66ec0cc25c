#include "gcasp/detect/classifier_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/detect/classifier_network.h"
#include "gcasp/shape/torch_threads.h"
#include "gcasp/shape/training_checkpoint.h"
#include "gcasp/shape/weights_file.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::optional<Eigen::Vector3d> Up(const ClassifierExample& e) {
  if (!e.has_up) return std::nullopt;
  return e.up.cast<double>();
}

// The logits of every example by the inference path, [M, kNumClasses].
std::vector<std::array<float, kNumClasses>> InferenceLogits(const ObjectClassifier& classifier,
                                                            const ClassifierExamples& examples, double* seconds) {
  std::vector<std::array<float, kNumClasses>> logits;
  const auto start = Clock::now();
  for (const ClassifierExample& e : examples.examples) {
    const ClassScores s = classifier.Classify({e.points_in_camera.cast<double>(), Up(e), e.border_share});
    // Back from probabilities to logits at temperature 1: T log p (up to a constant per example).
    std::array<float, kNumClasses> l{};
    for (int c = 0; c < kNumClasses; ++c)
      l[static_cast<size_t>(c)] = static_cast<float>(classifier.provenance().temperature *
                                                     std::log(std::max(s.probability[static_cast<size_t>(c)], 1e-30)));
    logits.push_back(l);
  }
  if (seconds) *seconds = SecondsSince(start);
  return logits;
}

double MeanNll(const std::vector<std::array<float, kNumClasses>>& logits, const ClassifierExamples& examples,
               double t) {
  double sum = 0.0;
  for (size_t i = 0; i < logits.size(); ++i) {
    const auto& l = logits[i];
    const double top = *std::max_element(l.begin(), l.end());
    double z = 0.0;
    for (const float v : l) z += std::exp((v - top) / t);
    sum += -((l[static_cast<size_t>(examples.examples[i].label)] - top) / t - std::log(z));
  }
  return logits.empty() ? 0.0 : sum / static_cast<double>(logits.size());
}

}  // namespace

void ClassifierTrainingOptions::Check() const {
  architecture.Check();
  if (examples_path.empty()) throw std::invalid_argument("ClassifierTrainingOptions.examples_path is empty");
  if (epochs < 1) throw std::invalid_argument("ClassifierTrainingOptions.epochs must be >= 1");
  if (batch < 2) throw std::invalid_argument("ClassifierTrainingOptions.batch must be >= 2");
  if (!(learning_rate > 0)) throw std::invalid_argument("ClassifierTrainingOptions.learning_rate must be > 0");
  if (!(final_learning_rate_factor > 0 && final_learning_rate_factor <= 1)) {
    throw std::invalid_argument("ClassifierTrainingOptions.final_learning_rate_factor must be in (0, 1]");
  }
  if (!(scale_jitter >= 0) || !(point_jitter >= 0)) {
    throw std::invalid_argument("ClassifierTrainingOptions.scale_jitter and point_jitter must be >= 0");
  }
  if (!(drop_share >= 0 && drop_share < 1))
    throw std::invalid_argument("ClassifierTrainingOptions.drop_share must be in [0, 1)");
  if (!(drop_up_share >= 0 && drop_up_share <= 1)) {
    throw std::invalid_argument("ClassifierTrainingOptions.drop_up_share must be in [0, 1]");
  }
  if (!(checkpoint_minutes > 0))
    throw std::invalid_argument("ClassifierTrainingOptions.checkpoint_minutes must be > 0");
}

ClassifierMetrics EvaluateClassifier(const ObjectClassifier& classifier, const ClassifierExamples& examples) {
  ClassifierMetrics m;
  m.num_examples = static_cast<int>(examples.examples.size());
  double seconds = 0.0;
  const auto logits = InferenceLogits(classifier, examples, &seconds);
  std::array<double, 10> bin_confidence{}, bin_correct{};
  std::array<int, 10> bin_count{};
  int right = 0;
  for (size_t i = 0; i < logits.size(); ++i) {
    const ClassScores s = classifier.ScoresFromLogits(logits[i].data());
    const int truth = examples.examples[i].label;
    ++m.count[static_cast<size_t>(truth)];
    ++m.confusion[static_cast<size_t>(truth)][static_cast<size_t>(s.best)];
    right += s.best == truth;
    const int bin = std::min(9, static_cast<int>(s.best_probability * 10));
    bin_confidence[static_cast<size_t>(bin)] += s.best_probability;
    bin_correct[static_cast<size_t>(bin)] += s.best == truth;
    ++bin_count[static_cast<size_t>(bin)];
  }
  if (m.num_examples == 0) return m;
  m.accuracy = static_cast<double>(right) / m.num_examples;
  for (int c = 0; c < kNumClasses; ++c) {
    const int n = m.count[static_cast<size_t>(c)];
    m.recall[static_cast<size_t>(c)] =
        n > 0 ? static_cast<double>(m.confusion[static_cast<size_t>(c)][static_cast<size_t>(c)]) / n : 0.0;
  }
  for (int b = 0; b < 10; ++b) {
    m.calibration_error +=
        std::abs(bin_confidence[static_cast<size_t>(b)] - bin_correct[static_cast<size_t>(b)]) / m.num_examples;
  }
  m.nll = MeanNll(logits, examples, classifier.provenance().temperature);
  m.ms_per_example = 1000.0 * seconds / m.num_examples;
  return m;
}

std::string ClassifierMetricsJson(const ClassifierMetrics& m, int indent) {
  nlohmann::json per_class = nlohmann::json::object();
  for (int c = 0; c < kNumClasses; ++c) {
    nlohmann::json predicted = nlohmann::json::object();
    for (int p = 0; p < kNumClasses; ++p) {
      if (m.confusion[static_cast<size_t>(c)][static_cast<size_t>(p)] > 0)
        predicted[ClassName(p)] = m.confusion[static_cast<size_t>(c)][static_cast<size_t>(p)];
    }
    per_class[ClassName(c)] = {{"examples", m.count[static_cast<size_t>(c)]},
                               {"recall", m.recall[static_cast<size_t>(c)]},
                               {"predicted", predicted}};
  }
  const nlohmann::json j = {{"examples", m.num_examples},
                            {"accuracy", m.accuracy},
                            {"nll", m.nll},
                            {"calibration_error", m.calibration_error},
                            {"ms_per_example", m.ms_per_example},
                            {"per_class", per_class}};
  return j.dump(indent);
}

double FitTemperature(const ObjectClassifier& classifier, const ClassifierExamples& examples) {
  const auto logits = InferenceLogits(classifier, examples, nullptr);
  double a = std::log(0.25), b = std::log(8.0);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  for (int i = 0; i < 40; ++i) {
    if (MeanNll(logits, examples, std::exp(c)) < MeanNll(logits, examples, std::exp(d))) {
      b = d;
    } else {
      a = c;
    }
    c = b - g * (b - a);
    d = a + g * (b - a);
  }
  return std::exp(0.5 * (a + b));
}

namespace {

int64_t OptionsKey(const ClassifierTrainingOptions& o, size_t num_examples) {
  const nlohmann::json j = {{"arch", {o.architecture.num_points, o.architecture.width, o.architecture.border_input}},
                            {"examples", num_examples},
                            {"epochs", o.epochs},
                            {"batch", o.batch},
                            {"lr", {o.learning_rate, o.final_learning_rate_factor}},
                            {"augment", {o.scale_jitter, o.point_jitter, o.drop_share, o.drop_up_share}},
                            {"seed", o.seed}};
  return TrainingOptionsKey(j.dump());
}

// The order of epoch `epoch`'s examples.
std::vector<int> EpochOrder(uint64_t seed, int epoch, int n) {
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(epoch) + 1);
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

// One step on examples order[first, first + batch); returns the loss.
double TrainStep(ClassifierNet& network, torch::optim::Adam& optimizer, const ClassifierExamples& data,
                 const std::vector<int>& order, int64_t first, double learning_rate, const ClassifierTrainingOptions& o,
                 std::mt19937_64& rng) {
  const int b = o.batch, n = o.architecture.num_points;
  torch::Tensor points = torch::empty({b, n, 3}, torch::kFloat32);
  const int g = ClassifierGlobals(o.architecture);
  torch::Tensor globals = torch::empty({b, g}, torch::kFloat32);
  torch::Tensor labels = torch::empty({b}, torch::kInt64);
  std::normal_distribution<float> jitter(0.0f, static_cast<float>(o.point_jitter));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < b; ++k) {
    const ClassifierExample& e = data.examples[static_cast<size_t>(order[static_cast<size_t>(first + k)])];
    // Holes: a share of the points replaced by copies of the others.
    Eigen::Matrix3Xd cloud = e.points_in_camera.cast<double>();
    const int keep = std::max(16, static_cast<int>(cloud.cols() * (1.0 - o.drop_share * unit(rng))));
    const int start = static_cast<int>(unit(rng) * static_cast<double>(cloud.cols()));
    Eigen::Matrix3Xd kept(3, keep);
    for (int i = 0; i < keep; ++i) kept.col(i) = cloud.col((start + i) % cloud.cols());
    const double scale = 1.0 + o.scale_jitter * (2.0 * unit(rng) - 1.0);
    const bool drop_up = unit(rng) < o.drop_up_share;
    ClassifierTensorInput input =
        PrepareClassifierInput({kept, drop_up ? std::nullopt : Up(e), e.border_share}, n, rng, scale);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) input.cloud(c, i) += jitter(rng);
    std::memcpy(points[k].data_ptr<float>(), input.cloud.data(), sizeof(float) * 3 * n);
    std::memcpy(globals[k].data_ptr<float>(), input.globals.data(), sizeof(float) * g);
    labels[k] = static_cast<int64_t>(e.label);
  }
  for (auto& group : optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(learning_rate);
  optimizer.zero_grad();
  const torch::Tensor loss = torch::nn::functional::cross_entropy(network->forward(points, globals), labels);
  loss.backward();
  optimizer.step();
  return loss.item<double>();
}

}  // namespace

ClassifierTrainingResult TrainObjectClassifier(const ClassifierTrainingOptions& o,
                                               const ClassifierProgressCallback& on_progress) {
  o.Check();
  std::optional<FileLock> checkpoint_lock;
  if (!o.checkpoint_path.empty()) checkpoint_lock = LockTrainingCheckpoint(o.checkpoint_path);
  const ClassifierExamples data = ReadClassifierExamples(o.examples_path);
  if (static_cast<int>(data.examples.size()) < o.batch) {
    throw std::runtime_error(o.examples_path.string() + ": " + std::to_string(data.examples.size()) +
                             " examples, fewer than one batch");
  }
  const ClassifierExamples held_out =
      o.held_out_path.empty() ? ClassifierExamples{} : ReadClassifierExamples(o.held_out_path);
  const ScopedTorchThreads threads(o.threads);
  LOG(INFO) << "classifier training: " << data.examples.size() << " examples, " << held_out.examples.size()
            << " held out; width " << o.architecture.width << ", " << at::get_num_threads() << " threads";
  ClassifierTrainingResult result{.model = ObjectClassifier(o.architecture, o.seed), .data_command = data.data_command};
  ClassifierNet& network = result.model.impl().network;
  torch::optim::Adam optimizer(network->parameters(), torch::optim::AdamOptions(o.learning_rate));
  const int64_t key = OptionsKey(o, data.examples.size());
  int64_t step = 0;
  double seconds_before = 0.0;
  if (!o.checkpoint_path.empty() && fs::exists(o.checkpoint_path)) {
    std::tie(step, seconds_before) =
        LoadTrainingCheckpoint(o.checkpoint_path, ModuleTensors(*network), optimizer, key, "steps");
    LOG(INFO) << "classifier training: resumed at step " << step << " from " << o.checkpoint_path.string();
  }
  const int num = static_cast<int>(data.examples.size());
  const int64_t steps_per_epoch = num / o.batch;
  const int64_t total_steps = steps_per_epoch * o.epochs;
  const auto start = Clock::now();
  auto last_checkpoint = start;
  double loss_sum = 0.0;
  int loss_count = 0;
  network->train();
  std::vector<int> order;
  int order_epoch = -1;
  while (step < total_steps) {
    const int epoch = static_cast<int>(step / steps_per_epoch);
    if (epoch != order_epoch) order = EpochOrder(o.seed, order_epoch = epoch, num);
    // The step's own stream: a resumed run draws what an uninterrupted one would.
    std::mt19937_64 rng(o.seed * 0xD1B54A32D192ED03ull + static_cast<uint64_t>(step) + 1);
    const double t = static_cast<double>(step) / static_cast<double>(total_steps);
    const double f = o.final_learning_rate_factor;
    const double lr = o.learning_rate * (f + (1.0 - f) * 0.5 * (1.0 + std::cos(M_PI * t)));
    loss_sum += TrainStep(network, optimizer, data, order, (step % steps_per_epoch) * o.batch, lr, o, rng);
    ++loss_count;
    ++step;
    result.seconds = seconds_before + SecondsSince(start);
    const bool epoch_end = step % steps_per_epoch == 0;
    const bool stop = o.max_minutes_this_run > 0 && SecondsSince(start) >= 60 * o.max_minutes_this_run;
    std::optional<ClassifierMetrics> metrics;
    if (epoch_end && !held_out.examples.empty()) {
      network->eval();
      metrics = EvaluateClassifier(result.model, held_out);
      network->train();
    }
    if (step % 50 == 0 || epoch_end || stop) {
      const double loss = loss_sum / std::max(loss_count, 1);
      nlohmann::json line = {{"step", step}, {"epoch", epoch + 1}, {"loss", loss}, {"seconds", result.seconds}};
      if (metrics) line["held_out"] = nlohmann::json::parse(ClassifierMetricsJson(*metrics));
      if (!o.log_path.empty()) AppendTrainingLog(o.log_path, line.dump());
      if (on_progress) on_progress(epoch + 1, step, total_steps, loss, metrics ? &*metrics : nullptr);
      loss_sum = 0.0;
      loss_count = 0;
    }
    if (!o.checkpoint_path.empty() &&
        (epoch_end || stop || step == total_steps || SecondsSince(last_checkpoint) >= 60 * o.checkpoint_minutes)) {
      SaveTrainingCheckpoint(o.checkpoint_path, ModuleTensors(*network), optimizer, key, "steps", step, result.seconds);
      last_checkpoint = Clock::now();
    }
    if (stop) break;
  }
  network->eval();
  result.steps_done = step;
  result.epochs_done = static_cast<int>(step / std::max<int64_t>(steps_per_epoch, 1));
  result.finished = step >= total_steps;
  if (result.finished && !held_out.examples.empty()) {
    result.model.set_temperature(FitTemperature(result.model, held_out));
    result.held_out = EvaluateClassifier(result.model, held_out);
  }
  return result;
}

}  // namespace gcasp
