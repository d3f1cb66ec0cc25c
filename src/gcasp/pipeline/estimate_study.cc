#include "gcasp/pipeline/estimate_study.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/eval/eval_input.h"

namespace gcasp {
namespace fs = std::filesystem;

namespace {

constexpr int kRansacHypotheses = 8;

// A variant with the rest of its fields at their defaults.
EstimateVariant Variant(std::string name, std::string group, LabelSource labels,
                        const ObjectEstimateOptions& estimate) {
  EstimateVariant v;
  v.name = std::move(name);
  v.group = std::move(group);
  v.labels = labels;
  v.estimate = estimate;
  return v;
}

}  // namespace

std::vector<EstimateVariant> NetworkAblations(const ObjectEstimateOptions& base) {
  std::vector<EstimateVariant> v;
  for (const bool robust : {false, true}) {
    for (const bool ransac : {false, true}) {
      ObjectEstimateOptions e = base;
      e.primitives.min_confidence = robust ? 0.2 : 0.0;
      e.primitives.outlier_radius_relative = robust ? 0.25 : 0.0;
      e.shape.ransac_hypotheses = ransac ? kRansacHypotheses : 0;
      v.push_back(Variant(std::string("network") + (robust ? "_robust" : "") + (ransac ? "_ransac" : ""), "network",
                          LabelSource::kNetwork, e));
    }
  }
  return v;
}

std::vector<EstimateVariant> RefineAblations(const ObjectEstimateOptions& base, bool network) {
  std::vector<EstimateVariant> v;
  for (const LabelSource labels : {LabelSource::kOracle, LabelSource::kNetwork}) {
    if (labels == LabelSource::kNetwork && !network) continue;
    const std::string prefix = labels == LabelSource::kOracle ? "oracle" : "network";
    auto add = [&](const std::string& name, RefineMode mode, const DepthRefineOptions& refine) {
      EstimateVariant variant = Variant(prefix + name, "refine", labels, base);
      variant.refine = mode;
      variant.depth_refine = refine;
      v.push_back(std::move(variant));
    };
    const DepthRefineOptions full;
    add("_refine_none", RefineMode::kNone, full);
    add("_refine_pose", RefineMode::kPose, full);
    DepthRefineOptions o = full;
    o.free_space_weight = 0;
    add("_refine_pose_no_free_space", RefineMode::kPose, o);
    o = full;
    o.try_turns = false;
    add("_refine_pose_no_turns", RefineMode::kPose, o);
    o = full;
    o.refine_scale = false;
    add("_refine_pose_no_scale", RefineMode::kPose, o);
    o.try_turns = false;
    add("_refine_pose_rigid", RefineMode::kPose, o);
    o = full;
    o.refine_rotation = false;
    add("_refine_translation_scale", RefineMode::kPose, o);
    o.refine_scale = false;
    add("_refine_translation", RefineMode::kPose, o);
    auto add_joint = [&](const std::string& name, const ShapeRefineOptions& refine) {
      EstimateVariant variant = Variant(prefix + name, "refine", labels, base);
      variant.refine = RefineMode::kJoint;
      variant.shape_refine = refine;
      v.push_back(std::move(variant));
    };
    const ShapeRefineOptions joint;
    add_joint("_refine_joint", joint);
    ShapeRefineOptions j = joint;
    j.free_space_weight = 0;
    add_joint("_refine_joint_no_free_space", j);
    j = joint;
    j.refine_pose = false;
    add_joint("_refine_shape", j);
    // The cost's two knobs: points through g_f's derivatives, and steps.
    for (const int points : {200, 250, 400, 500}) {
      j = joint;
      j.max_points = points;
      add_joint("_refine_joint_" + std::to_string(points) + "_points", j);
    }
    for (const int steps : {4, 8}) {
      j = joint;
      j.max_iterations = steps;
      add_joint("_refine_joint_" + std::to_string(steps) + "_steps", j);
    }
    // Free space: all 300 samples in the cube (none on the points' rays); four times the cube's samples; a margin
    // of 5 mm in front of the depth instead of 10 (with the rays' samples from there on).
    j = joint;
    j.free_space_samples += j.free_space_ray_samples;
    j.free_space_ray_samples = 0;
    add_joint("_refine_joint_no_rays", j);
    j = joint;
    j.free_space_samples *= 4;
    add_joint("_refine_joint_cube_x4", j);
    j = joint;
    j.free_space_margin_m = 0.005;
    add_joint("_refine_joint_margin_5mm", j);
    j.free_space_samples *= 4;
    add_joint("_refine_joint_margin_5mm_cube_x4", j);
    // The prior on z: weaker, stronger.
    for (const auto& [weight, name] : {std::pair{0.3, "0p3"}, {1.0, "1"}, {10.0, "10"}, {30.0, "30"}}) {
      j = joint;
      j.latent_prior_weight = weight;
      add_joint(std::string("_refine_joint_latent_prior_") + name, j);
    }
    // The estimate's translation and scale as measurements: looser, or none.
    j = joint;
    j.translation_prior_m *= 3;
    j.log_scale_prior *= 3;
    add_joint("_refine_joint_priors_x3", j);
    j.translation_prior_m = 0;
    j.log_scale_prior = 0;
    add_joint("_refine_joint_no_pose_priors", j);
    // The contact with the support plane: off, lighter, heavier.
    for (const double weight : {0.0, 3.0, 30.0, 100.0}) {
      j = joint;
      j.support_weight = weight;
      add_joint(weight == 0 ? "_refine_joint_no_support"
                            : "_refine_joint_support_" + std::to_string(static_cast<int>(weight)),
                j);
    }
  }
  return v;
}

std::vector<EstimateVariant> PaperAblations(const ObjectEstimateOptions& base, int heavy_frames, bool network) {
  std::vector<EstimateVariant> v;
  auto add = [&](std::string name, std::string group, const ObjectEstimateOptions& e,
                 const OracleLabelOptions& oracle = {}, int max_frames = 0) {
    EstimateVariant variant = Variant(std::move(name), std::move(group), LabelSource::kOracle, e);
    variant.oracle = oracle;
    variant.max_frames = max_frames;
    v.push_back(std::move(variant));
  };
  // Shape: the method against no optimisation.
  add("optimised", "shape", base);
  ObjectEstimateOptions e = base;
  e.shape_source = ShapeSource::kMean;
  add("mean_shape", "shape", e);
  e.shape_source = ShapeSource::kRandom;
  add("random_shape", "shape", e);
  // Atomic descriptors, with and without RANSAC over descriptor subsets.
  for (int n : {10, 100, 1000, 10000, 1000000}) {
    const int frames = n >= 1000000 ? heavy_frames : 0;
    e = base;
    e.shape.num_descriptors = n;
    e.shape.ransac_hypotheses = 0;
    add("descriptors_" + std::to_string(n), "descriptors", e, {}, frames);
    e.shape.ransac_hypotheses = kRansacHypotheses;
    add("descriptors_" + std::to_string(n) + "_ransac", "descriptors", e, {}, frames);
  }
  // Steps (no early stop) and learning rates.
  for (int it : {10, 25, 50, 100, 200, 400}) {
    e = base;
    e.shape.iterations = it;
    e.shape.relative_tolerance = 0;
    add("iterations_" + std::to_string(it), "iterations", e);
  }
  for (double lr : {0.002, 0.005, 0.01, 0.02, 0.05, 0.1}) {
    e = base;
    e.shape.learning_rate = lr;
    e.shape.relative_tolerance = 0;
    char name[32];
    std::snprintf(name, sizeof(name), "lr_%g", lr);
    add(name, "learning_rate", e);
  }
  // Label noise.
  for (const auto& [name, flip, dust] : std::vector<std::tuple<std::string, double, double>>{
           {"flip_10", 0.1, 0.0}, {"flip_30", 0.3, 0.0}, {"dust_20", 0.0, 0.2}}) {
    OracleLabelOptions oracle;
    oracle.flip_fraction = flip;
    oracle.dust_fraction = dust;
    e = base;
    e.shape.ransac_hypotheses = 0;
    add(name, "robustness", e, oracle);
    e.shape.ransac_hypotheses = kRansacHypotheses;
    add(name + "_ransac", "robustness", e, oracle);
  }
  if (network) {
    for (EstimateVariant& n : NetworkAblations(base)) v.push_back(std::move(n));
  }
  for (EstimateVariant& r : RefineAblations(base, network)) v.push_back(std::move(r));
  return v;
}

void EstimateStudyOptions::Check() const {
  dataset.Check();
  if (output_dir.empty()) throw std::invalid_argument("EstimateStudyOptions.output_dir is empty");
  if (variants.empty()) throw std::invalid_argument("EstimateStudyOptions.variants is empty");
  std::set<std::string> names;
  for (const EstimateVariant& v : variants) {
    if (v.name.empty() || v.name.find_first_of("/\\ ") != std::string::npos) {
      throw std::invalid_argument("EstimateStudyOptions.variants: bad name '" + v.name + "'");
    }
    if (!names.insert(v.name).second) {
      throw std::invalid_argument("EstimateStudyOptions.variants: duplicate name '" + v.name + "'");
    }
    if (v.max_frames < 0) throw std::invalid_argument("EstimateStudyOptions.variants[" + v.name + "].max_frames < 0");
    v.oracle.Check();
    v.estimate.Check();
    v.depth_refine.Check();
    v.shape_refine.Check();
  }
}

namespace {

// Mean chamfer x1e-3 per category of (category, chamfer) pairs, chamfers
// < 0 unmeasured; [6] = the mean of the categories (as the APs); -1 where
// none was measured.
std::array<double, kNumCategories + 1> MeanChamferX1e3(const std::vector<std::pair<Category, double>>& values) {
  std::array<double, kNumCategories + 1> sum{}, n{};
  for (const auto& [category, chamfer] : values) {
    if (chamfer < 0) continue;
    const int c = Id(category) - 1;
    sum[c] += chamfer * 1e3, n[c] += 1;
  }
  std::array<double, kNumCategories + 1> mean{};
  double all = 0;
  int categories = 0;
  for (int c = 0; c < kNumCategories; ++c) {
    mean[c] = n[c] > 0 ? sum[c] / n[c] : -1.0;
    if (n[c] > 0) all += mean[c], ++categories;
  }
  mean[kNumCategories] = categories > 0 ? all / categories : -1.0;
  return mean;
}

nlohmann::json MetricsJson(const StandardMetrics& m) {
  return {{"iou25", m.iou25},      {"iou50", m.iou50},        {"iou75", m.iou75},       {"5deg2cm", m.deg5_cm2},
          {"5deg5cm", m.deg5_cm5}, {"10deg2cm", m.deg10_cm2}, {"10deg5cm", m.deg10_cm5}};
}

std::string CategoryLabel(int c) { return c == kNumCategories ? "mean" : std::string(Name(*CategoryFromId(c + 1))); }

// A variant's metrics from its estimates: legacy and exact mAP per
// category, chamfer distances, timings.
VariantOutcome Outcome(const EstimateVariant& variant, const DatasetEstimateResult& r) {
  VariantOutcome out;
  out.name = variant.name;
  out.group = variant.group;
  out.num_frames = static_cast<int>(r.frames.size());
  out.num_objects = static_cast<int>(r.objects.size());
  const EstimateTimings timings = SummarizeEstimates(r.objects);
  out.num_estimated = timings.num_estimated;
  out.median_ms = timings.median_ms;
  out.mean_iterations = timings.mean_iterations;
  MapOptions exact_options;
  exact_options.iou_mode = IouMode::kExact;
  const MapResult legacy = ComputeMap(r.frames), exact = ComputeMap(r.frames, exact_options);
  for (int c = 0; c <= kNumCategories; ++c) {
    const std::optional<Category> cat =
        c == kNumCategories ? std::nullopt : std::optional<Category>(*CategoryFromId(c + 1));
    out.legacy[c] = GetStandardMetrics(legacy, cat);
    out.exact[c] = GetStandardMetrics(exact, cat);
  }
  std::vector<std::pair<Category, double>> chamfers;
  for (const ObjectRecord& rec : r.objects) chamfers.emplace_back(rec.category, rec.chamfer);
  out.chamfer_x1e3 = MeanChamferX1e3(chamfers);
  return out;
}

nlohmann::json OutcomeJson(const VariantOutcome& out) {
  nlohmann::json j = {{"name", out.name},
                      {"group", out.group},
                      {"frames", out.num_frames},
                      {"objects", out.num_objects},
                      {"estimated", out.num_estimated},
                      {"median_ms_shape_pose", out.median_ms},
                      {"mean_shape_iterations", out.mean_iterations}};
  for (int c = 0; c <= kNumCategories; ++c) {
    j["legacy"][CategoryLabel(c)] = MetricsJson(out.legacy[c]);
    j["exact"][CategoryLabel(c)] = MetricsJson(out.exact[c]);
    j["chamfer_x1e3"][CategoryLabel(c)] = out.chamfer_x1e3[c];
  }
  return j;
}

}  // namespace

EstimateStudyResult RunEstimateStudy(const EstimateStudyOptions& options) {
  options.Check();
  fs::create_directories(options.output_dir);
  // Keep the frames' depth when a variant refines against it.
  DatasetEstimateOptions read = options.dataset;
  read.refine = RefineMode::kNone;
  for (const EstimateVariant& v : options.variants) {
    if (v.refine != RefineMode::kNone) read.refine = v.refine;
  }
  const DatasetObservations observations = ReadDatasetObservations(read);
  EstimateStudyResult study;
  study.problems = observations.problems;
  study.num_objects = static_cast<int>(observations.objects.size());
  {
    std::vector<std::pair<Category, double>> oracle;
    for (const ObservedObject& o : observations.objects) {
      if (o.oracle_shape < 0) continue;
      oracle.emplace_back(o.ground_truth.category,
                          observations.oracle_shapes[static_cast<size_t>(o.oracle_shape)].chamfer);
    }
    study.oracle_chamfer_x1e3 = MeanChamferX1e3(oracle);
  }
  nlohmann::json variants_json = nlohmann::json::array();
  for (const EstimateVariant& variant : options.variants) {
    DatasetEstimateOptions o = options.dataset;
    o.labels = variant.labels;
    o.oracle = variant.oracle;
    o.estimate = variant.estimate;
    o.refine = variant.refine;
    o.depth_refine = variant.depth_refine;
    o.shape_refine = variant.shape_refine;
    const DatasetEstimateResult r = EstimateObservations(observations, o, variant.max_frames);
    WriteEvalFrames(options.output_dir / (variant.name + ".json"), r.frames);
    WriteTextAtomically(options.output_dir / (variant.name + ".objects.json"), ObjectRecordsJson(r));

    VariantOutcome out = Outcome(variant, r);
    LOG(INFO) << "variant " << out.name << ": " << out.num_estimated << "/" << out.num_objects << " objects, IoU75 "
              << out.legacy[kNumCategories].iou75 * 100 << ", 5deg2cm " << out.legacy[kNumCategories].deg5_cm2 * 100
              << ", CD " << out.chamfer_x1e3[kNumCategories] << "e-3, " << out.median_ms << " ms";
    nlohmann::json j = OutcomeJson(out);
    j["predictions"] = variant.name + ".json";
    variants_json.push_back(j);
    study.variants.push_back(std::move(out));
    // Rewritten after every variant: an interrupted study keeps what it has.
    nlohmann::json all = {{"data", options.dataset.data_dir.string()},
                          {"objects", study.num_objects},
                          {"variants", variants_json},
                          {"problems", study.problems}};
    for (int c = 0; c <= kNumCategories; ++c)
      all["oracle_chamfer_x1e3"][CategoryLabel(c)] = study.oracle_chamfer_x1e3[c];
    WriteTextAtomically(options.output_dir / "study.json", all.dump(1) + "\n");
    WriteTextAtomically(options.output_dir / "study.md", EstimateStudyMarkdown(study));
  }
  return study;
}

std::string EstimateStudyMarkdown(const EstimateStudyResult& result) {
  std::ostringstream md;
  char buf[512];
  auto pct = [](double x) { return x * 100.0; };
  md << "# Estimator ablations (" << result.num_objects << " objects)\n\n";
  md << "APs in %, mean of the six categories, legacy IoU (exact IoU75 beside); CD x1e-3 (NOCS, SPD convention), "
        "mean of the categories; ms = median shape + pose + refinement per object.\n\n";
  std::string group;
  for (const VariantOutcome& v : result.variants) {
    if (v.group != group) {
      group = v.group;
      md << "\n## " << group
         << "\n\n| variant | objects | IoU25 | IoU50 | IoU75 | IoU75 exact | 5°2cm | 5°5cm | 10°2cm "
            "| 10°5cm | CD | steps | ms |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    }
    const StandardMetrics& m = v.legacy[kNumCategories];
    std::snprintf(buf, sizeof(buf),
                  "| %s | %d/%d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.3f | %.0f | %.1f |\n",
                  v.name.c_str(), v.num_estimated, v.num_objects, pct(m.iou25), pct(m.iou50), pct(m.iou75),
                  pct(v.exact[kNumCategories].iou75), pct(m.deg5_cm2), pct(m.deg5_cm5), pct(m.deg10_cm2),
                  pct(m.deg10_cm5), v.chamfer_x1e3[kNumCategories], v.mean_iterations, v.median_ms);
    md << buf;
  }
  if (!result.variants.empty()) {
    const VariantOutcome& v = result.variants.front();
    md << "\n## per category: " << v.name
       << "\n\n| category | IoU25 | IoU50 | IoU75 | IoU75 exact | IoU50 exact | 5°2cm "
          "| 5°5cm | 10°2cm | 10°5cm | CD | CD of z* |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (int c = 0; c <= kNumCategories; ++c) {
      const StandardMetrics& m = v.legacy[c];
      std::snprintf(buf, sizeof(buf),
                    "| %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.3f | %.3f |\n",
                    CategoryLabel(c).c_str(), pct(m.iou25), pct(m.iou50), pct(m.iou75), pct(v.exact[c].iou75),
                    pct(v.exact[c].iou50), pct(m.deg5_cm2), pct(m.deg5_cm5), pct(m.deg10_cm2), pct(m.deg10_cm5),
                    v.chamfer_x1e3[c], result.oracle_chamfer_x1e3[c]);
      md << buf;
    }
  }
  return md.str();
}

}  // namespace gcasp
