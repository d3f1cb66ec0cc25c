#include "gcasp/synth/coverage.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/nocs.h"
#include "gcasp/core/progress.h"
#include "gcasp/eval/chamfer.h"
#include "gcasp/mesh/mesh_io.h"
#include "gcasp/synth/shape_families.h"
#include "gcasp/synth/shape_library.h"

namespace gcasp {
namespace fs = std::filesystem;

void CoverageOptions::Check() const {
  if (data_dir.empty()) throw std::invalid_argument("CoverageOptions.data_dir is empty");
  if (!use_shapenet && !use_real_scans && !use_real_points && !use_ycb) {
    throw std::invalid_argument("CoverageOptions.use_*: no real source selected");
  }
  if (count_per_category < 1) throw std::invalid_argument("CoverageOptions.count_per_category must be >= 1");
  if (resolution < 32) throw std::invalid_argument("CoverageOptions.resolution must be >= 32");
  if (num_samples < 64) throw std::invalid_argument("CoverageOptions.num_samples must be >= 64");
  if (num_coarse_samples < 16 || num_coarse_samples > num_samples) {
    throw std::invalid_argument("CoverageOptions.num_coarse_samples must be in [16, num_samples]");
  }
  if (num_candidates < 1) throw std::invalid_argument("CoverageOptions.num_candidates must be >= 1");
  if (!(yaw_step_deg == 0.0 || (yaw_step_deg > 0.0 && yaw_step_deg <= 45.0))) {
    throw std::invalid_argument("CoverageOptions.yaw_step_deg must be 0 or in (0, 45]");
  }
}

const std::vector<Eigen::Matrix3d>& AxisAlignedRotations() {
  static const std::vector<Eigen::Matrix3d> rotations = [] {
    std::vector<Eigen::Matrix3d> out;
    int perm[3] = {0, 1, 2};
    do {
      for (int signs = 0; signs < 8; ++signs) {
        Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
        for (int row = 0; row < 3; ++row) r(row, perm[row]) = (signs >> row) & 1 ? -1.0 : 1.0;
        if (r.determinant() > 0.0) out.push_back(r);
      }
    } while (std::next_permutation(perm, perm + 3));
    CHECK_EQ(out.size(), 24u);
    CHECK(out[0].isIdentity());
    return out;
  }();
  return rotations;
}

std::optional<Category> YcbCategory(const std::string& folder_name) {
  static const std::map<std::string, Category> table = {
      {"mug", Category::kMug},
      {"blue_cup", Category::kMug},  // a cup with a handle
      {"bowl", Category::kBowl},
      {"bleach_cleanser", Category::kBottle},
      {"shampoo", Category::kBottle},
      {"YcbMustardBottle", Category::kBottle},
      {"YcbMasterChefCan", Category::kCan},
      {"YcbTomatoSoupCan", Category::kCan},
      {"YcbPottedMeatCan", Category::kCan},
  };
  const auto it = table.find(folder_name);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

namespace {

// "bottle3_scene5_norm" -> bottle, "can_tall_yellow_norm" -> can.
std::optional<Category> CategoryFromFileName(const std::string& stem) {
  std::string prefix;
  for (char c : stem) {
    if (!std::isalpha(static_cast<unsigned char>(c))) break;
    prefix += c;
  }
  return CategoryFromName(prefix);
}

// The vertices of an ASCII PLY point cloud (x y z first on each line).
Eigen::Matrix3Xd ReadAsciiPlyPoints(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::string line;
  long n = -1;
  bool ascii = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("format ascii", 0) == 0) ascii = true;
    if (line.rfind("element vertex ", 0) == 0) n = std::stol(line.substr(15));
    if (line == "end_header") break;
  }
  if (!ascii) throw std::runtime_error(path.string() + ": not an ASCII PLY file");
  if (n <= 0) throw std::runtime_error(path.string() + ": no vertices");
  Eigen::Matrix3Xd points(3, n);
  for (long i = 0; i < n; ++i) {
    if (!std::getline(in, line)) throw std::runtime_error(path.string() + ": truncated");
    std::istringstream row(line);
    if (!(row >> points(0, i) >> points(1, i) >> points(2, i))) {
      throw std::runtime_error(path.string() + ": bad vertex line " + std::to_string(i));
    }
  }
  if (!points.allFinite()) throw std::runtime_error(path.string() + ": non-finite points");
  return points;
}

std::vector<fs::path> SortedEntries(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

uint64_t HashName(const std::string& name) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The NOCS normalisation of `rotation` * vertices: nocs_from_file.
Sim3d NormalizationAfter(const Eigen::Matrix3d& rotation, const Eigen::Matrix3Xd& vertices) {
  const NocsNormalization n = ComputeNocsNormalization(rotation * vertices);
  const double s = 1.0 / n.box_diagonal;
  return Sim3d(s, rotation, Eigen::Vector3d(-s * n.box_center));
}

// The chamfer distance of eval/chamfer.h by brute force, in float: faster
// than kd-trees for the few hundred points of the coarse pass.
double BruteForceChamfer(const Eigen::Matrix3Xf& a, const Eigen::Matrix3Xf& b) {
  Eigen::MatrixXf d = -2.0f * (a.transpose() * b);
  d.colwise() += a.colwise().squaredNorm().transpose();
  d.rowwise() += b.colwise().squaredNorm();
  const double ab = d.rowwise().minCoeff().cwiseMax(0.0f).cast<double>().mean();
  const double ba = d.colwise().minCoeff().cwiseMax(0.0f).cast<double>().mean();
  return ab + ba;
}

Eigen::Matrix3d YawAboutY(double degrees) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

}  // namespace

std::vector<RealObject> ReadRealObjects(const CoverageOptions& options) {
  options.Check();
  std::vector<RealObject> objects;
  auto wanted = [&](Category category, const std::string& name) {
    if (!options.categories.empty() &&
        std::find(options.categories.begin(), options.categories.end(), category) == options.categories.end()) {
      return false;
    }
    return options.name_filter.empty() || name.find(options.name_filter) != std::string::npos;
  };
  const fs::path models = options.data_dir / "nocs" / "obj_models";
  if (options.use_shapenet) {
    for (const char* split : {"train", "val"}) {
      for (const fs::path& synset_dir : SortedEntries(models / split)) {
        const std::optional<Category> category = CategoryFromSynset(synset_dir.filename().string());
        if (!category) continue;
        for (const fs::path& model_dir : SortedEntries(synset_dir)) {
          const fs::path obj = model_dir / "model.obj";
          const std::string name = std::string("shapenet/") + split + "/" + model_dir.filename().string();
          if (!fs::exists(obj) || !wanted(*category, name)) continue;
          objects.push_back({name, *category, "shapenet", obj, ReadMesh(obj), {}});
        }
      }
    }
  }
  if (options.use_real_scans) {
    for (const fs::path& file : SortedEntries(models / "real_train")) {
      if (file.extension() != ".obj") continue;
      const std::optional<Category> category = CategoryFromFileName(file.stem().string());
      const std::string name = "real_train/" + file.stem().string();
      if (!category || !wanted(*category, name)) continue;
      objects.push_back({name, *category, "real_scan", file, ReadMesh(file), {}});
    }
  }
  if (options.use_real_points) {
    for (const fs::path& file : SortedEntries(models / "real_train_points")) {
      if (file.extension() != ".ply") continue;
      const std::optional<Category> category = CategoryFromFileName(file.stem().string());
      const std::string name = "real_train_points/" + file.stem().string();
      if (!category || !wanted(*category, name)) continue;
      objects.push_back({name, *category, "real_points", file, {}, ReadAsciiPlyPoints(file)});
    }
  }
  if (options.use_ycb) {
    for (const fs::path& dir : SortedEntries(options.data_dir / "ycb")) {
      if (!fs::is_directory(dir)) continue;
      const std::string folder = dir.filename().string();
      const std::optional<Category> category = YcbCategory(folder);
      const std::string name = "ycb/" + folder;
      if (!category) {
        LOG(WARNING) << name << ": not an object of the six categories; skipped";
        continue;
      }
      if (!wanted(*category, name)) continue;
      fs::path obj;
      for (const fs::path& file : SortedEntries(dir)) {
        if (file.extension() == ".obj") {
          obj = file;
          break;
        }
      }
      if (obj.empty()) throw std::runtime_error(dir.string() + ": no .obj mesh");
      objects.push_back({name, *category, "ycb", obj, ReadMesh(obj), {}});
    }
  }
  return objects;
}

std::vector<GeneratedSample> MakeGeneratedSamples(Category category, const CoverageOptions& options) {
  options.Check();
  std::vector<GeneratedSample> out;
  auto add = [&](GeneratedSample g, const TriangleMesh& mesh) {
    std::mt19937_64 rng(options.seed ^ HashName(g.model_id));
    g.samples = mesh.SampleSurface(options.num_samples, rng);
    out.push_back(std::move(g));
  };
  if (!options.library_dir.empty()) {
    const fs::path dir = options.library_dir / std::string(Info(category).shapenet_synset);
    std::vector<fs::path> models;
    for (const fs::path& model : SortedEntries(dir)) {
      if (fs::exists(model / "model.obj")) models.push_back(model);
    }
    if (static_cast<int>(models.size()) > options.count_per_category) models.resize(options.count_per_category);
    Progress progress("read " + std::string(Name(category)) + " shapes", models.size());
    for (const fs::path& model : models) {
      GeneratedSample g;
      g.category = category;
      g.model_id = model.filename().string();
      if (fs::exists(model / "params.json")) {
        const auto params = ReadJsonFile(model / "params.json");
        g.variant = params.value("variant", std::string());
        g.seed = params.value("seed", uint64_t{0});
      }
      add(std::move(g), ReadMesh(model / "model.obj"));
      progress.Advance(1, model.filename().string());
    }
    return out;
  }
  ShapeMeshOptions mesh_options;
  mesh_options.resolution = options.resolution;
  Progress progress("generate " + std::string(Name(category)) + " shapes", options.count_per_category);
  for (int i = 0; i < options.count_per_category; ++i) {
    const uint64_t seed = options.first_seed + static_cast<uint64_t>(i);
    try {
      const ProceduralShape shape = GenerateShape(category, seed);
      GeneratedSample g;
      g.category = category;
      g.variant = shape.variant;
      g.seed = seed;
      g.model_id = ShapeModelId(category, shape.variant, seed);
      add(std::move(g), MeshShape(shape, mesh_options).mesh);
    } catch (const std::exception& e) {
      LOG(ERROR) << Name(category) << " seed " << seed << ": " << e.what();
    }
    progress.Advance(1);
  }
  return out;
}

TriangleMesh GeneratedMesh(const GeneratedSample& shape, const CoverageOptions& options) {
  if (!options.library_dir.empty()) {
    return ReadMesh(options.library_dir / std::string(Info(shape.category).shapenet_synset) / shape.model_id /
                    "model.obj");
  }
  ShapeMeshOptions mesh_options;
  mesh_options.resolution = options.resolution;
  // Without a variant, as drawn (naming it would change the draws).
  return MeshShape(GenerateShape(shape.category, shape.seed), mesh_options).mesh;
}

namespace {

// What MatchRealObject compares: the real object's surface samples (file
// frame, random order: prefixes are random subsets) against the generated
// shapes of its category. Pair k is shape k / num_rotations under
// rotation k % num_rotations.
struct MatchInput {
  const std::vector<GeneratedSample>& generated;
  std::vector<int> shapes{};              // indices into `generated`
  const Eigen::Matrix3Xd& extent_points;  // whose box the normalisation centres
  Eigen::Matrix3Xd samples{};
  int num_coarse = 0;                                // samples in the coarse passes
  std::vector<Eigen::Matrix3Xf> coarse_generated{};  // per shape, num_coarse samples
  const std::vector<Eigen::Matrix3d>& rotations = AxisAlignedRotations();
  int num_rotations = static_cast<int>(rotations.size());

  const GeneratedSample& ShapeOf(int pair) const { return generated[shapes[pair / num_rotations]]; }
  const Eigen::Matrix3d& RotationOf(int pair) const { return rotations[pair % num_rotations]; }
  // The coarse subset of the samples in the NOCS frame under `rotation`.
  Eigen::Matrix3Xf CoarsePoints(const Eigen::Matrix3d& rotation) const {
    return (NormalizationAfter(rotation, extent_points) * samples.leftCols(num_coarse)).cast<float>();
  }
};

// Surface samples of a real object: a random subset of its points, or
// samples of its mesh.
Eigen::Matrix3Xd SampleRealObject(const RealObject& real, const CoverageOptions& options) {
  std::mt19937_64 rng(options.seed ^ HashName(real.name));
  if (!real.mesh.Empty()) return real.mesh.SampleSurface(options.num_samples, rng);
  std::vector<int> order(real.points.cols());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  if (static_cast<int>(order.size()) > options.num_samples) order.resize(options.num_samples);
  Eigen::Matrix3Xd samples(3, static_cast<Eigen::Index>(order.size()));
  for (size_t i = 0; i < order.size(); ++i) samples.col(static_cast<Eigen::Index>(i)) = real.points.col(order[i]);
  return samples;
}

// Coarse pass: every (shape, axis-aligned rotation) pair on the coarse
// subset; its distances go to `coarse_cd`. Returns the candidates: the best
// pairs overall and the best pair of each variant.
std::vector<int> CoarseCandidates(const MatchInput& in, const CoverageOptions& options,
                                  std::vector<double>& coarse_cd) {
  std::vector<Eigen::Matrix3Xf> coarse(in.num_rotations);
  for (int r = 0; r < in.num_rotations; ++r) coarse[r] = in.CoarsePoints(in.rotations[r]);
  const int num_pairs = static_cast<int>(in.shapes.size()) * in.num_rotations;
  coarse_cd.assign(num_pairs, 0.0);
#pragma omp parallel for schedule(dynamic, 8)
  for (int k = 0; k < num_pairs; ++k) {
    coarse_cd[k] = BruteForceChamfer(coarse[k % in.num_rotations], in.coarse_generated[k / in.num_rotations]);
  }
  std::vector<int> order(num_pairs);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return coarse_cd[a] < coarse_cd[b]; });
  std::vector<int> candidates(order.begin(), order.begin() + std::min(num_pairs, options.num_candidates));
  std::map<std::string, int> best_of_variant;
  for (int k : order) best_of_variant.emplace(in.ShapeOf(k).variant, k);
  for (const auto& [variant, k] : best_of_variant) {
    if (std::find(candidates.begin(), candidates.end(), k) == candidates.end()) candidates.push_back(k);
  }
  return candidates;
}

// The yaw sweep where y is not a symmetry axis, on the coarse subset: each
// candidate's best yaw (0 where none beats the axis-aligned rotation).
std::vector<double> BestYaws(const MatchInput& in, Category category, const CoverageOptions& options,
                             const std::vector<int>& candidates, const std::vector<double>& coarse_cd) {
  std::vector<double> yaws = {0.0};
  if (options.yaw_step_deg > 0.0 && !IsSymmetricAboutY(category, true)) {
    for (double yaw = options.yaw_step_deg; yaw <= 45.0 + 1e-9; yaw += options.yaw_step_deg) {
      yaws.push_back(yaw);
      if (yaw < 45.0 - 1e-9) yaws.push_back(-yaw);
    }
  }
  const int num_candidates = static_cast<int>(candidates.size());
  std::vector<double> best_yaw(num_candidates, 0.0);
  if (yaws.size() > 1) {
#pragma omp parallel for schedule(dynamic, 1)
    for (int c = 0; c < num_candidates; ++c) {
      const int k = candidates[c];
      double best = coarse_cd[k];
      for (size_t y = 1; y < yaws.size(); ++y) {
        const double cd = BruteForceChamfer(in.CoarsePoints(YawAboutY(yaws[y]) * in.RotationOf(k)),
                                            in.coarse_generated[k / in.num_rotations]);
        if (cd < best) best = cd, best_yaw[c] = yaws[y];
      }
    }
  }
  return best_yaw;
}

// A candidate (index into the candidates) at a yaw, and its distance.
struct Trial {
  int candidate;
  double yaw;
  double cd = 0.0;
};

// Fine pass: all samples, each candidate at its best yaw (and at 0).
std::vector<Trial> FineTrials(const MatchInput& in, const std::vector<int>& candidates,
                              const std::vector<double>& best_yaw) {
  std::vector<Trial> trials;
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
    trials.push_back({c, 0.0});
    if (best_yaw[c] != 0.0) trials.push_back({c, best_yaw[c]});
  }
#pragma omp parallel for schedule(dynamic, 1)
  for (int t = 0; t < static_cast<int>(trials.size()); ++t) {
    const int k = candidates[trials[t].candidate];
    const Eigen::Matrix3d rotation = YawAboutY(trials[t].yaw) * in.RotationOf(k);
    const Sim3d nocs_from_file = NormalizationAfter(rotation, in.extent_points);
    trials[t].cd = BruteForceChamfer((nocs_from_file * in.samples).cast<float>(), in.ShapeOf(k).samples.cast<float>());
  }
  return trials;
}

// The reported distances: each variant's best trial, its distance eval's
// ChamferDistance.
std::vector<Trial> ExactBestOfVariants(const MatchInput& in, const std::vector<int>& candidates,
                                       std::vector<Trial> trials) {
  std::map<std::string, int> best_trial;
  for (int t = 0; t < static_cast<int>(trials.size()); ++t) {
    const std::string& variant = in.ShapeOf(candidates[trials[t].candidate]).variant;
    auto [it, inserted] = best_trial.emplace(variant, t);
    if (!inserted && trials[t].cd < trials[it->second].cd) it->second = t;
  }
  std::vector<int> best(best_trial.size());
  std::transform(best_trial.begin(), best_trial.end(), best.begin(), [](const auto& kv) { return kv.second; });
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < static_cast<int>(best.size()); ++i) {
    Trial& trial = trials[best[i]];
    const int k = candidates[trial.candidate];
    const Sim3d nocs_from_file = NormalizationAfter(YawAboutY(trial.yaw) * in.RotationOf(k), in.extent_points);
    trial.cd = ChamferDistance(nocs_from_file * in.samples, in.ShapeOf(k).samples);
  }
  std::vector<Trial> exact;
  for (int t : best) exact.push_back(trials[t]);
  return exact;
}

// The match of the best trial, with the distances per variant, both
// one-sided terms and the real object in the NOCS frame.
CoverageMatch BestMatch(const RealObject& real, const MatchInput& in, const std::vector<int>& candidates,
                        const std::vector<Trial>& trials) {
  CoverageMatch match;
  match.name = real.name;
  match.source = real.source;
  match.path = real.path;
  match.category = real.category;
  match.chamfer = std::numeric_limits<double>::infinity();
  for (const Trial& trial : trials) {
    const int k = candidates[trial.candidate];
    const GeneratedSample& g = in.ShapeOf(k);
    auto [it, inserted] = match.chamfer_per_variant.emplace(g.variant, trial.cd);
    if (!inserted) it->second = std::min(it->second, trial.cd);
    if (trial.cd < match.chamfer) {
      match.chamfer = trial.cd;
      match.model_id = g.model_id;
      match.variant = g.variant;
      match.seed = g.seed;
      match.axis_rotation = k % in.num_rotations;
      match.yaw_deg = trial.yaw;
    }
  }
  const Eigen::Matrix3d rotation = YawAboutY(match.yaw_deg) * in.rotations[match.axis_rotation];
  match.nocs_from_file = NormalizationAfter(rotation, in.extent_points);
  const auto nearest = std::find_if(in.shapes.begin(), in.shapes.end(),
                                    [&](int i) { return in.generated[i].model_id == match.model_id; });
  const Eigen::Matrix3Xd real_nocs = match.nocs_from_file * in.samples;
  match.real_to_generated = MeanSquaredNearestDistance(real_nocs, in.generated[*nearest].samples);
  match.generated_to_real = MeanSquaredNearestDistance(in.generated[*nearest].samples, real_nocs);
  if (real.mesh.Empty()) {
    match.real_points_nocs = match.nocs_from_file * real.points;
  } else {
    match.real_nocs = real.mesh.Transformed(match.nocs_from_file);
  }
  return match;
}

}  // namespace

CoverageMatch MatchRealObject(const RealObject& real, const std::vector<GeneratedSample>& generated,
                              const CoverageOptions& options) {
  options.Check();
  const bool is_cloud = real.mesh.Empty();
  MatchInput in{.generated = generated, .extent_points = is_cloud ? real.points : real.mesh.vertices};
  for (int i = 0; i < static_cast<int>(generated.size()); ++i) {
    if (generated[i].category == real.category) in.shapes.push_back(i);
  }
  if (in.shapes.empty()) {
    throw std::invalid_argument("MatchRealObject: no generated " + std::string(Name(real.category)) + " shapes");
  }
  if (is_cloud && real.points.cols() == 0) throw std::invalid_argument(real.name + ": neither mesh nor points");
  in.samples = SampleRealObject(real, options);
  in.num_coarse = std::min<int>(options.num_coarse_samples, static_cast<int>(in.samples.cols()));
  for (int i : in.shapes) in.coarse_generated.push_back(generated[i].samples.leftCols(in.num_coarse).cast<float>());

  std::vector<double> coarse_cd;
  const std::vector<int> candidates = CoarseCandidates(in, options, coarse_cd);
  const std::vector<double> best_yaw = BestYaws(in, real.category, options, candidates, coarse_cd);
  const std::vector<Trial> trials = ExactBestOfVariants(in, candidates, FineTrials(in, candidates, best_yaw));
  return BestMatch(real, in, candidates, trials);
}

CoverageResult RunCoverage(const CoverageOptions& options) {
  options.Check();
  const std::vector<RealObject> objects = ReadRealObjects(options);
  if (objects.empty()) {
    throw std::runtime_error(options.data_dir.string() + ": no real objects found for the selected sources");
  }
  CoverageResult result;
  for (const fs::path& dir : SortedEntries(options.data_dir / "ycb")) {
    if (fs::is_directory(dir) && !YcbCategory(dir.filename().string())) {
      result.skipped.push_back("ycb/" + dir.filename().string() + ": not one of the six categories");
    }
  }
  std::vector<Category> categories;
  for (const RealObject& o : objects) {
    if (std::find(categories.begin(), categories.end(), o.category) == categories.end()) {
      categories.push_back(o.category);
    }
  }
  std::sort(categories.begin(), categories.end());
  for (Category category : categories) {
    const std::vector<GeneratedSample> generated = MakeGeneratedSamples(category, options);
    result.num_generated[category] = static_cast<int>(generated.size());
    if (generated.empty()) {
      for (const RealObject& o : objects) {
        if (o.category == category) result.skipped.push_back(o.name + ": no generated shapes");
      }
      continue;
    }
    for (const RealObject& o : objects) {
      if (o.category != category) continue;
      CoverageMatch match = MatchRealObject(o, generated, options);
      const auto nearest = std::find_if(generated.begin(), generated.end(),
                                        [&](const GeneratedSample& g) { return g.model_id == match.model_id; });
      CHECK(nearest != generated.end());
      match.nearest_mesh = GeneratedMesh(*nearest, options);
      LOG(INFO) << "coverage " << match.name << " (" << Name(category) << "): CD " << match.chamfer * 1e3
                << " x1e-3, nearest " << match.model_id << ", rotation " << match.axis_rotation << " yaw "
                << match.yaw_deg;
      result.matches.push_back(std::move(match));
    }
  }
  return result;
}

std::string CoverageReportJson(const CoverageResult& result, const CoverageOptions& options) {
  nlohmann::json report;
  report["chamfer_convention"] =
      "SPD: mean squared nearest distance both ways, NOCS frame (box diagonal 1), values x 1e-3";
  report["options"] = {{"data_dir", options.data_dir.string()},
                       {"library_dir", options.library_dir.string()},
                       {"count_per_category", options.count_per_category},
                       {"first_seed", options.first_seed},
                       {"resolution", options.resolution},
                       {"num_samples", options.num_samples},
                       {"num_coarse_samples", options.num_coarse_samples},
                       {"num_candidates", options.num_candidates},
                       {"yaw_step_deg", options.yaw_step_deg},
                       {"seed", options.seed}};
  nlohmann::json categories = nlohmann::json::object();
  for (const auto& [category, count] : result.num_generated) {
    double sum = 0.0, worst = 0.0;
    std::string worst_name;
    int n = 0;
    for (const CoverageMatch& m : result.matches) {
      if (m.category != category) continue;
      sum += m.chamfer, ++n;
      if (m.chamfer >= worst) worst = m.chamfer, worst_name = m.name;
    }
    categories[std::string(Name(category))] = {{"num_generated", count},
                                               {"num_real", n},
                                               {"mean_chamfer_x1e3", n > 0 ? 1e3 * sum / n : 0.0},
                                               {"max_chamfer_x1e3", 1e3 * worst},
                                               {"worst", worst_name}};
  }
  report["categories"] = categories;
  nlohmann::json objects = nlohmann::json::array();
  for (const CoverageMatch& m : result.matches) {
    Eigen::Matrix3d r = m.nocs_from_file.RotationMatrix();
    r = ((r.array() * 1e9).round() / 1e9).matrix() + Eigen::Matrix3d::Zero();  // no 1e-16 noise, no -0
    nlohmann::json per_variant = nlohmann::json::object();
    for (const auto& [variant, cd] : m.chamfer_per_variant) per_variant[variant.empty() ? "?" : variant] = 1e3 * cd;
    objects.push_back(
        {{"name", m.name},
         {"category", std::string(Name(m.category))},
         {"source", m.source},
         {"path", m.path.string()},
         {"chamfer_x1e3", 1e3 * m.chamfer},
         {"real_to_generated_x1e3", 1e3 * m.real_to_generated},
         {"generated_to_real_x1e3", 1e3 * m.generated_to_real},
         {"nearest_model_id", m.model_id},
         {"nearest_variant", m.variant},
         {"nearest_seed", m.seed},
         {"rotation", {{r(0, 0), r(0, 1), r(0, 2)}, {r(1, 0), r(1, 1), r(1, 2)}, {r(2, 0), r(2, 1), r(2, 2)}}},
         {"axis_rotation_index", m.axis_rotation},
         {"yaw_deg", m.yaw_deg},
         {"nocs_from_file_scale", m.nocs_from_file.scale},
         {"chamfer_per_variant_x1e3", per_variant}});
  }
  report["objects"] = objects;
  report["skipped"] = result.skipped;
  return report.dump(2) + "\n";
}

}  // namespace gcasp
