#include "gcasp/shape/shape_training.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/shape/networks.h"
#include "gcasp/shape/training_checkpoint.h"
#include "gcasp/synth/sdf_sampling.h"

namespace gcasp {
namespace fs = std::filesystem;

void ShapeTrainingOptions::Check() const {
  if (library_dir.empty()) throw std::invalid_argument("ShapeTrainingOptions.library_dir is empty");
  architecture.Check();
  if (epochs < 1) throw std::invalid_argument("ShapeTrainingOptions.epochs must be >= 1");
  if (shapes_per_batch < 1) throw std::invalid_argument("ShapeTrainingOptions.shapes_per_batch must be >= 1");
  if (fine_points_per_shape < 10)
    throw std::invalid_argument("ShapeTrainingOptions.fine_points_per_shape must be >= 10");
  if (coarse_points_per_shape < 2) {
    throw std::invalid_argument("ShapeTrainingOptions.coarse_points_per_shape must be >= 2");
  }
  if (!(network_learning_rate > 0))
    throw std::invalid_argument("ShapeTrainingOptions.network_learning_rate must be > 0");
  if (!(latent_learning_rate > 0)) throw std::invalid_argument("ShapeTrainingOptions.latent_learning_rate must be > 0");
  if (!(lr_decay > 0 && lr_decay <= 1)) throw std::invalid_argument("ShapeTrainingOptions.lr_decay must be in (0, 1]");
  if (!(truncation > 0)) throw std::invalid_argument("ShapeTrainingOptions.truncation must be > 0");
  if (!(shell >= 0)) throw std::invalid_argument("ShapeTrainingOptions.shell must be >= 0");
  if (!(coarse_weight >= 0)) throw std::invalid_argument("ShapeTrainingOptions.coarse_weight must be >= 0");
  if (!(center_weight >= 0)) throw std::invalid_argument("ShapeTrainingOptions.center_weight must be >= 0");
  if (!(kl_weight >= 0)) throw std::invalid_argument("ShapeTrainingOptions.kl_weight must be >= 0");
  if (checkpoint_every_epochs < 1)
    throw std::invalid_argument("ShapeTrainingOptions.checkpoint_every_epochs must be >= 1");
}

namespace {

uint64_t SeedFromModelId(const std::string& id) {
  const size_t dash = id.rfind('-');
  try {
    return std::stoull(id.substr(dash + 1));
  } catch (const std::exception&) {
    return std::numeric_limits<uint64_t>::max();
  }
}

// Every training shape's samples in one tensor [total, 4] (x, y, z, d in
// network units) with per-shape segments.
struct TrainingData {
  torch::Tensor samples;
  struct Segments {
    int64_t near_coarse_begin, near_coarse_count, near_fine_begin, near_fine_count, uniform_begin, uniform_count;
  };
  std::vector<Segments> shapes;
};

TrainingData LoadTrainingData(const fs::path& library_dir, Category category, const std::vector<std::string>& ids) {
  std::vector<SdfSamples> all;
  all.reserve(ids.size());
  int64_t total = 0;
  for (const auto& id : ids) {
    const fs::path path = library_dir / std::string(Info(category).shapenet_synset) / id / "sdf_samples.bin";
    all.push_back(ReadSdfSamples(path));
    const SdfSamples& s = all.back();
    if (s.num_near_coarse < 1 || s.num_near_fine < 1 || s.num_uniform < 1) {
      throw std::runtime_error(path.string() + ": needs near-coarse, near-fine and uniform samples");
    }
    total += s.points.cols();
  }
  TrainingData data;
  data.samples = torch::empty({total, 4}, torch::kFloat32);
  float* out = data.samples.data_ptr<float>();
  int64_t offset = 0;
  for (const SdfSamples& s : all) {
    TrainingData::Segments seg;
    seg.near_coarse_begin = offset;
    seg.near_coarse_count = s.num_near_coarse;
    seg.near_fine_begin = offset + s.num_near_coarse;
    seg.near_fine_count = s.num_near_fine;
    seg.uniform_begin = seg.near_fine_begin + s.num_near_fine;
    seg.uniform_count = s.num_uniform;
    data.shapes.push_back(seg);
    for (Eigen::Index i = 0; i < s.points.cols(); ++i, ++offset) {
      for (int a = 0; a < 3; ++a) out[4 * offset + a] = s.points(a, i) * kNetworkFromNocs;
      out[4 * offset + 3] = s.distances(i) * kNetworkFromNocs;
    }
  }
  return data;
}

// A key of everything that determines the trained model, so that a
// checkpoint of other options is refused.
int64_t OptionsKey(const ShapeTrainingOptions& o, const std::vector<std::string>& ids) {
  const nlohmann::json j = {{"category", std::string(Name(o.category))},
                            {"shapes", ids},
                            {"arch",
                             {o.architecture.latent_dim, o.architecture.num_spheres, o.architecture.fine_depth,
                              o.architecture.fine_width, o.architecture.coarse_depth, o.architecture.coarse_width}},
                            {"epochs", o.epochs},
                            {"batch", o.shapes_per_batch},
                            {"points", {o.fine_points_per_shape, o.coarse_points_per_shape}},
                            {"lr", {o.network_learning_rate, o.latent_learning_rate, o.lr_decay}},
                            {"loss", {o.truncation, o.shell, o.coarse_weight, o.center_weight, o.kl_weight}},
                            {"seed", o.seed}};
  return TrainingOptionsKey(j.dump());
}

double LearningRateFactor(const ShapeTrainingOptions& o, int epoch /*0-based*/) {
  double factor = 1.0;
  if (epoch >= static_cast<int>(0.6 * o.epochs)) factor *= o.lr_decay;
  if (epoch >= static_cast<int>(0.85 * o.epochs)) factor *= o.lr_decay;
  return factor;
}

void SetLearningRates(torch::optim::Adam& optimizer, const ShapeTrainingOptions& o, int epoch) {
  const double factor = LearningRateFactor(o, epoch);
  auto& groups = optimizer.param_groups();
  static_cast<torch::optim::AdamOptions&>(groups[0].options()).lr(o.network_learning_rate * factor);
  static_cast<torch::optim::AdamOptions&>(groups[1].options()).lr(o.latent_learning_rate * factor);
}

}  // namespace

std::vector<std::string> ListLibraryShapes(const fs::path& library_dir, Category category, int max_shapes,
                                           const std::vector<std::string>& required) {
  const fs::path dir = library_dir / std::string(Info(category).shapenet_synset);
  std::vector<std::pair<uint64_t, std::string>> found;
  if (fs::is_directory(dir)) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      const bool complete = std::all_of(required.begin(), required.end(),
                                        [&](const std::string& file) { return fs::exists(entry.path() / file); });
      if (!complete) continue;
      const std::string id = entry.path().filename().string();
      found.emplace_back(SeedFromModelId(id), id);
    }
  }
  std::sort(found.begin(), found.end());
  if (max_shapes > 0 && static_cast<int>(found.size()) > max_shapes) found.resize(static_cast<size_t>(max_shapes));
  std::vector<std::string> ids;
  for (auto& [seed, id] : found) ids.push_back(std::move(id));
  return ids;
}

std::vector<std::string> FindTrainingShapes(const fs::path& library_dir, Category category, int max_shapes) {
  std::vector<std::string> ids = ListLibraryShapes(library_dir, category, max_shapes, {"sdf_samples.bin"});
  if (ids.empty()) {
    throw std::runtime_error((library_dir / std::string(Info(category).shapenet_synset)).string() +
                             ": no shapes with sdf_samples.bin (make them with `gcasp synth shapes`)");
  }
  return ids;
}

namespace {

// Samples per shape of a batch: g_f's (near the surface at the two scales,
// uniform in the sphere) and g_c's (uniform, near).
struct SampleCounts {
  int fine_near_coarse, fine_near_fine, fine_uniform, coarse_uniform, coarse_near;
  int fine() const { return fine_near_coarse + fine_near_fine + fine_uniform; }
  int coarse() const { return coarse_uniform + coarse_near; }
};

SampleCounts CountsOf(const ShapeTrainingOptions& o) {
  const int pf = o.fine_points_per_shape, pc = o.coarse_points_per_shape;
  const int near_coarse = static_cast<int>(0.45 * pf), near_fine = static_cast<int>(0.45 * pf);
  return {near_coarse, near_fine, pf - near_coarse - near_fine, pc / 2, pc - pc / 2};
}

struct Batch {
  int size = 0;
  torch::Tensor shape_index;                   // [b]
  torch::Tensor fine_samples, coarse_samples;  // [b, P, 4]
};

// The shapes order[first, first + size) with samples drawn from each one's
// segments (with replacement).
Batch DrawBatch(const TrainingData& data, const std::vector<int>& order, int first, int size, const SampleCounts& c,
                std::mt19937_64& rng) {
  std::vector<int64_t> shape_index(static_cast<size_t>(size));
  std::vector<int64_t> fine_index, coarse_index;
  fine_index.reserve(static_cast<size_t>(size) * c.fine());
  coarse_index.reserve(static_cast<size_t>(size) * c.coarse());
  auto draw = [&](std::vector<int64_t>& out, int64_t begin, int64_t count, int n) {
    std::uniform_int_distribution<int64_t> pick(0, count - 1);
    for (int i = 0; i < n; ++i) out.push_back(begin + pick(rng));
  };
  for (int i = 0; i < size; ++i) {
    const int s = order[static_cast<size_t>(first + i)];
    shape_index[static_cast<size_t>(i)] = s;
    const auto& seg = data.shapes[static_cast<size_t>(s)];
    draw(fine_index, seg.near_coarse_begin, seg.near_coarse_count, c.fine_near_coarse);
    draw(fine_index, seg.near_fine_begin, seg.near_fine_count, c.fine_near_fine);
    draw(fine_index, seg.uniform_begin, seg.uniform_count, c.fine_uniform);
    draw(coarse_index, seg.uniform_begin, seg.uniform_count, c.coarse_uniform);
    draw(coarse_index, seg.near_coarse_begin, seg.near_coarse_count, c.coarse_near);
  }
  Batch batch;
  batch.size = size;
  batch.shape_index = torch::tensor(shape_index, torch::kInt64);
  batch.fine_samples = data.samples.index_select(0, torch::tensor(fine_index, torch::kInt64)).view({size, c.fine(), 4});
  batch.coarse_samples =
      data.samples.index_select(0, torch::tensor(coarse_index, torch::kInt64)).view({size, c.coarse(), 4});
  return batch;
}

// DualSDF's losses of a batch: g_f's clamped L1, g_c's against the shell
// of the surface, sphere centres kept in the unit ball, and the variational
// latents' KL divergence to N(0, I).
struct Losses {
  torch::Tensor fine, coarse, center, kl;
};

Losses BatchLosses(ShapeModel::Impl& m, const Batch& batch, const ShapeTrainingOptions& o) {
  const float truncation = static_cast<float>(o.truncation);
  const torch::Tensor mu = m.latent_mu.index_select(0, batch.shape_index);
  const torch::Tensor logvar = m.latent_logvar.index_select(0, batch.shape_index);
  const torch::Tensor z = mu + torch::exp(0.5 * logvar) * torch::randn_like(mu);  // [b, L]
  Losses losses;
  const torch::Tensor fine_pred = m.fine->forward(z.unsqueeze(1), batch.fine_samples.narrow(2, 0, 3));  // [b, pf]
  losses.fine = ClampedL1(fine_pred, batch.fine_samples.select(2, 3), truncation);
  const torch::Tensor spheres = m.coarse->forward(z);  // [b, N, 4]
  const torch::Tensor coarse_pred = SphereUnionSdf(batch.coarse_samples.narrow(2, 0, 3), spheres);
  const torch::Tensor coarse_target = batch.coarse_samples.select(2, 3).abs() - o.shell;
  losses.coarse = ClampedL1(coarse_pred, coarse_target, truncation);
  losses.center = torch::relu(spheres.narrow(2, 0, 3).norm(2, 2) - 1.0).pow(2).mean();
  losses.kl = (0.5 * (mu.pow(2) + logvar.exp() - logvar - 1.0)).sum(1).mean();
  return losses;
}

// Epoch `epoch` (0-based): the shapes shuffled into batches, one Adam step
// each. Every draw is seeded by (seed, epoch), so that a resumed run repeats
// what an uninterrupted one would have done. Returns the mean losses and
// adds the g_f points seen to `fine_points`.
ShapeTrainingEpoch TrainEpoch(ShapeModel::Impl& m, torch::optim::Adam& optimizer, const TrainingData& data,
                              const ShapeTrainingOptions& o, int epoch, long* fine_points) {
  const auto epoch_start = std::chrono::steady_clock::now();
  torch::manual_seed(o.seed * 1000003ull + static_cast<uint64_t>(epoch));
  std::mt19937_64 rng(o.seed * 7919ull + static_cast<uint64_t>(epoch) * 104729ull + 17);
  SetLearningRates(optimizer, o, epoch);
  const int num_shapes = static_cast<int>(data.shapes.size());
  const int batch_size = std::min(o.shapes_per_batch, num_shapes);
  const SampleCounts counts = CountsOf(o);
  std::vector<int> order(static_cast<size_t>(num_shapes));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  ShapeTrainingEpoch stats;
  stats.epoch = epoch + 1;
  int steps = 0;
  for (int first = 0; first < num_shapes; first += batch_size) {
    const Batch batch = DrawBatch(data, order, first, std::min(batch_size, num_shapes - first), counts, rng);
    const Losses l = BatchLosses(m, batch, o);
    const torch::Tensor loss = l.fine + o.coarse_weight * l.coarse + o.center_weight * l.center + o.kl_weight * l.kl;
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
    stats.fine_loss += l.fine.item<double>();
    stats.coarse_loss += l.coarse.item<double>();
    stats.center_loss += l.center.item<double>();
    stats.kl += l.kl.item<double>();
    *fine_points += static_cast<long>(batch.size) * counts.fine();
    ++steps;
  }
  stats.fine_loss /= steps;
  stats.coarse_loss /= steps;
  stats.center_loss /= steps;
  stats.kl /= steps;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_start).count();
  return stats;
}

}  // namespace

ShapeTrainingResult TrainShapeModel(const ShapeTrainingOptions& options, const EpochCallback& on_epoch) {
  options.Check();
  // One trainer per checkpoint: a second one refuses, naming the lock file.
  std::optional<FileLock> checkpoint_lock;
  if (!options.checkpoint_path.empty()) checkpoint_lock = LockTrainingCheckpoint(options.checkpoint_path);
  // libtorch's default thread count for the whole run (networks.h), restored after.
  const ScopedTorchThreads threads(0);
  const std::vector<std::string> ids = FindTrainingShapes(options.library_dir, options.category, options.max_shapes);
  LOG(INFO) << "shape training: " << Name(options.category) << ", " << ids.size() << " shapes from "
            << options.library_dir.string();
  const TrainingData data = LoadTrainingData(options.library_dir, options.category, ids);

  ShapeModel model(options.category, options.architecture, ids, options.seed);
  ShapeModel::Impl& m = model.impl();
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(m.NetworkParameters(),
                      std::make_unique<torch::optim::AdamOptions>(options.network_learning_rate));
  groups.emplace_back(std::vector<torch::Tensor>{m.latent_mu, m.latent_logvar},
                      std::make_unique<torch::optim::AdamOptions>(options.latent_learning_rate));
  torch::optim::Adam optimizer(std::move(groups), torch::optim::AdamOptions(options.network_learning_rate));

  const int64_t key = OptionsKey(options, ids);
  int epochs_done = 0;
  double seconds_before = 0.0;
  if (!options.checkpoint_path.empty() && fs::exists(options.checkpoint_path)) {
    int64_t epochs = 0;
    std::tie(epochs, seconds_before) =
        LoadTrainingCheckpoint(options.checkpoint_path, m.NamedTensors(), optimizer, key, "epochs_done");
    epochs_done = static_cast<int>(epochs);
    LOG(INFO) << "shape training: resumed " << options.checkpoint_path.string() << " at epoch " << epochs_done;
  }

  ShapeTrainingResult result{std::move(model), {}, epochs_done, false, seconds_before, epochs_done, 0.0};
  ShapeModel::Impl& mi = result.model.impl();
  const auto start = std::chrono::steady_clock::now();
  long fine_points = 0;
  int epochs_this_run = 0;
  while (epochs_done < options.epochs) {
    const ShapeTrainingEpoch stats = TrainEpoch(mi, optimizer, data, options, epochs_done, &fine_points);
    ++epochs_done;
    ++epochs_this_run;
    result.epochs.push_back(stats);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.seconds = seconds_before + elapsed;
    if (on_epoch) on_epoch(stats, options.epochs);
    const bool stop = options.max_epochs_this_run > 0 && epochs_this_run >= options.max_epochs_this_run;
    if (!options.checkpoint_path.empty() &&
        (epochs_done % options.checkpoint_every_epochs == 0 || epochs_done == options.epochs || stop)) {
      SaveTrainingCheckpoint(options.checkpoint_path, mi.NamedTensors(), optimizer, key, "epochs_done", epochs_done,
                             result.seconds);
    }
    if (stop) break;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.epochs_done = epochs_done;
  result.finished = epochs_done >= options.epochs;
  result.fine_points_per_second = elapsed > 0 ? fine_points / elapsed : 0.0;
  return result;
}

}  // namespace gcasp
