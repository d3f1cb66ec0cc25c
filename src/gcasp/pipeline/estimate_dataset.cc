#include "gcasp/pipeline/estimate_dataset.h"

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gcasp/core/backproject.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/progress.h"
#include "gcasp/io/nocs_dataset.h"
#include "gcasp/scene/model_lookup.h"
#include "gcasp/shape/shape_eval.h"

namespace gcasp {
namespace fs = std::filesystem;

void DatasetEstimateOptions::Check() const {
  if (data_dir.empty()) throw std::invalid_argument("DatasetEstimateOptions.data_dir is empty");
  oracle.Check();
  estimate.Check();
  oracle_fit.Check();
  if (max_points_per_object < 0) throw std::invalid_argument("DatasetEstimateOptions.max_points_per_object must be >= 0");
  if (oracle_surface_points < 100) throw std::invalid_argument("DatasetEstimateOptions.oracle_surface_points must be >= 100");
  if (max_frames < 0) throw std::invalid_argument("DatasetEstimateOptions.max_frames must be >= 0");
  if (chamfer_points < 100) throw std::invalid_argument("DatasetEstimateOptions.chamfer_points must be >= 100");
}

namespace {

// A stable 64-bit FNV-1a of a string (seeds that do not depend on order).
uint64_t Fnv1a(const std::string& text) {
  uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

constexpr const char* kOracleCacheFormat = "gcasp-oracle-latents/1";

// The cache's key of one z*: mesh, model weights and fit settings.
std::string OracleKey(const fs::path& mesh, const std::string& weights_sha256, const DatasetEstimateOptions& o) {
  return mesh.lexically_normal().string() + "|" + weights_sha256 + "|" + std::to_string(o.oracle_fit.iterations) + "x" +
         std::to_string(o.oracle_fit.points_per_iteration) + "/" + std::to_string(o.oracle_surface_points) + "/" +
         std::to_string(o.seed) + (o.measure_shape ? "/cd" + std::to_string(o.chamfer_points) : "");
}

struct CachedLatent {
  std::vector<float> z;
  double chamfer = -1.0;
};

std::map<std::string, CachedLatent> ReadOracleCache(const fs::path& path) {
  std::map<std::string, CachedLatent> cache;
  if (path.empty() || !fs::exists(path)) return cache;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadTextFile(path));
    if (j.value("format", "") != kOracleCacheFormat) {
      LOG(WARNING) << path.string() << ": not a " << kOracleCacheFormat << " file; ignored (will be rewritten)";
      return cache;
    }
    for (const auto& e : j.at("entries")) {
      cache[e.at("key").get<std::string>()] = {e.at("z").get<std::vector<float>>(), e.value("chamfer", -1.0)};
    }
  } catch (const std::exception& e) {
    LOG(WARNING) << path.string() << ": unreadable oracle cache (" << e.what() << "); ignored (will be rewritten)";
    cache.clear();
  }
  return cache;
}

void WriteOracleCache(const fs::path& path, const std::map<std::string, CachedLatent>& cache) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& [key, value] : cache) entries.push_back({{"key", key}, {"z", value.z}, {"chamfer", value.chamfer}});
  WriteTextAtomically(path, nlohmann::json{{"format", kOracleCacheFormat}, {"entries", entries}}.dump() + "\n");
}

}  // namespace

DatasetObservations ReadDatasetObservations(const DatasetEstimateOptions& options) {
  options.Check();
  NocsReadOptions read;
  read.read_coord = false;
  read.read_imperfect_mask = options.use_imperfect_masks;
  const NocsDataset dataset(options.data_dir, read);
  DatasetObservations out;
  auto model_of = [&](Category c) -> const CategoryModel& {
    auto& slot = out.models[c];
    if (!slot) {
      ShapeModel model = ShapeModel::Load(ShapeModelDir(options.models_root, c));
      SphereDecoder decoder = SphereDecoder::FromModel(model);
      slot = std::make_shared<const CategoryModel>(CategoryModel{std::move(model), std::move(decoder)});
    }
    return *slot;
  };
  std::map<std::string, CachedLatent> cache = ReadOracleCache(options.oracle_cache);
  int cache_hits = 0, cache_misses = 0;
  std::map<fs::path, int> oracle_of_mesh;
  ObjectModelCache meshes;
  std::mt19937_64 rng(options.seed);

  const size_t n_frames = options.max_frames > 0 ? std::min<size_t>(options.max_frames, dataset.NumFrames())
                                                 : dataset.NumFrames();
  Progress progress("frames", n_frames);
  for (size_t f = 0; f < n_frames; ++f) {
    const std::string& name = dataset.FrameName(f);
    FrameData data;
    try {
      data = dataset.ReadFrame(f);
    } catch (const std::exception& e) {
      out.problems.push_back(e.what());
      progress.Advance();
      continue;
    }
    for (const auto& p : data.problems) out.problems.push_back(p);
    if (data.ground_truth.empty()) {
      out.problems.push_back(name + ": no ground truth; the oracle needs it (frame skipped)");
      progress.Advance();
      continue;
    }
    const size_t frame_index = out.frames.size();
    EvalFrame eval;
    const cv::Mat& exact = data.frame.instance_ids;
    const cv::Mat& mask = data.imperfect_instance_ids.empty() ? exact : data.imperfect_instance_ids;
    for (const ObjectPose& gt : data.ground_truth) {
      eval.gt_categories.push_back(gt.category);
      eval.gt_camera_from_object.push_back(gt.camera_from_object.ToMatrix());
      eval.gt_sizes.push_back(gt.nocs_size);
      eval.gt_handle_visible.push_back(gt.handle_visible);

      ObservedObject object;
      object.frame_index = frame_index;
      object.ground_truth = gt;
      try {
        const CategoryModel& cm = model_of(gt.category);
        // The oracle's z*: fitted to the ground-truth mesh, once per mesh.
        const auto model_path = FindObjectModel(options.data_dir, name, gt);
        if (!model_path) throw std::runtime_error("no mesh for model '" + gt.model + "' (the oracle needs it)");
        auto it = oracle_of_mesh.find(*model_path);
        if (it == oracle_of_mesh.end()) {
          OracleShape shape;
          shape.mesh_path = *model_path;
          shape.mesh_in_object = meshes.Load(*model_path).mesh_in_object;
          const std::string key = OracleKey(*model_path, cm.model.provenance().weights_sha256, options);
          const auto cached = cache.find(key);
          if (cached != cache.end() && static_cast<int>(cached->second.z.size()) == cm.decoder.latent_dim()) {
            shape.z = Eigen::Map<const LatentCode>(cached->second.z.data(), cm.decoder.latent_dim());
            shape.chamfer = cached->second.chamfer;
            ++cache_hits;
          } else {
            std::mt19937_64 surface_rng(options.seed + Fnv1a(model_path->filename().string()));
            const Eigen::Matrix3Xf surface =
                shape.mesh_in_object.SampleSurface(options.oracle_surface_points, surface_rng).cast<float>();
            shape.z = FitLatentToSurface(cm.model, surface, options.oracle_fit).z;
            if (options.measure_shape) {
              ShapeEvalOptions eval_options;
              eval_options.chamfer_points = options.chamfer_points;
              eval_options.mesh = options.estimate.mesh;
              const ShapeReconstruction r =
                  CompareWithReference(cm.model, shape.z, shape.mesh_in_object, eval_options);
              shape.chamfer = r.error.empty() ? r.chamfer : -1.0;
            }
            cache[key] = {std::vector<float>(shape.z.data(), shape.z.data() + shape.z.size()), shape.chamfer};
            ++cache_misses;
          }
          shape.spheres = cm.decoder.Spheres(shape.z);
          out.oracle_shapes.push_back(std::move(shape));
          it = oracle_of_mesh.emplace(*model_path, static_cast<int>(out.oracle_shapes.size()) - 1).first;
        }
        object.oracle_shape = it->second;

        // The object's points: its (imperfect) mask; on the object where
        // the exact mask says so.
        cv::Mat selected = (mask == gt.instance_id);
        BackprojectedPoints points = BackprojectDepth(data.frame.depth_m, data.frame.intrinsics, selected);
        std::vector<char> on_object;
        on_object.reserve(points.pixels.size());
        for (const auto& px : points.pixels) on_object.push_back(exact.at<int32_t>(px.y(), px.x()) == gt.instance_id);
        if (options.max_points_per_object > 0 && points.points_in_camera.cols() > options.max_points_per_object) {
          std::vector<Eigen::Index> order(static_cast<size_t>(points.points_in_camera.cols()));
          std::iota(order.begin(), order.end(), 0);
          std::shuffle(order.begin(), order.end(), rng);
          order.resize(static_cast<size_t>(options.max_points_per_object));
          Eigen::Matrix3Xd kept(3, static_cast<Eigen::Index>(order.size()));
          std::vector<char> kept_on(order.size());
          for (size_t q = 0; q < order.size(); ++q) {
            kept.col(static_cast<Eigen::Index>(q)) = points.points_in_camera.col(order[q]);
            kept_on[q] = on_object[static_cast<size_t>(order[q])];
          }
          points.points_in_camera = std::move(kept);
          on_object = std::move(kept_on);
        }
        object.points_in_camera = std::move(points.points_in_camera);
        object.on_object = std::move(on_object);
      } catch (const std::exception& e) {
        object.reason = e.what();
        out.problems.push_back(name + " instance " + std::to_string(gt.instance_id) + ": " + e.what());
      }
      out.objects.push_back(std::move(object));
    }
    out.frames.push_back(std::move(eval));
    out.frame_names.push_back(name);
    progress.Advance(1, name);
  }
  if (!options.oracle_cache.empty() && cache_misses > 0) WriteOracleCache(options.oracle_cache, cache);
  LOG(INFO) << "oracle z*: " << out.oracle_shapes.size() << " meshes (" << cache_hits << " from the cache, "
            << cache_misses << " fitted)";
  return out;
}

DatasetEstimateResult EstimateObservations(const DatasetObservations& observations,
                                           const DatasetEstimateOptions& options, int max_frames) {
  options.Check();
  if (max_frames < 0) throw std::invalid_argument("EstimateObservations: max_frames must be >= 0");
  const size_t n_frames = max_frames > 0 ? std::min<size_t>(max_frames, observations.frames.size())
                                         : observations.frames.size();
  DatasetEstimateResult result;
  result.frames.assign(observations.frames.begin(), observations.frames.begin() + static_cast<long>(n_frames));
  result.frame_names.assign(observations.frame_names.begin(),
                            observations.frame_names.begin() + static_cast<long>(n_frames));
  result.problems = observations.problems;
  for (size_t i = 0; i < observations.objects.size(); ++i) {
    const ObservedObject& object = observations.objects[i];
    if (object.frame_index >= n_frames) break;
    const ObjectPose& gt = object.ground_truth;
    ObjectRecord record;
    record.frame = observations.frame_names[object.frame_index];
    record.instance_id = gt.instance_id;
    record.category = gt.category;
    record.model = gt.model;
    record.num_points = static_cast<int>(object.points_in_camera.cols());
    if (object.oracle_shape < 0) {
      record.reason = object.reason;
      result.objects.push_back(std::move(record));
      continue;
    }
    try {
      const CategoryModel& cm = *observations.models.at(gt.category);
      const OracleShape& oracle = observations.oracle_shapes.at(static_cast<size_t>(object.oracle_shape));
      record.oracle_chamfer = oracle.chamfer;
      OracleLabelOptions oracle_options = options.oracle;
      oracle_options.seed = options.oracle.seed + i;
      const std::vector<int> labels = OracleLabels(object.points_in_camera, object.on_object, gt.camera_from_object,
                                                   oracle.spheres, oracle_options);
      ObjectEstimateOptions estimate_options = options.estimate;
      estimate_options.random_shape_seed = options.estimate.random_shape_seed + i;
      const ObjectEstimateOrReason estimate =
          EstimateObject(gt.category, cm.decoder, &cm.model, object.points_in_camera, labels, estimate_options);
      if (!estimate.estimate) {
        record.reason = estimate.reason;
      } else {
        const ObjectEstimate& e = *estimate.estimate;
        record.summary = e.summary;
        record.score = e.score;
        EvalFrame& eval = result.frames[object.frame_index];
        eval.pred_categories.push_back(gt.category);
        eval.pred_camera_from_object.push_back(e.camera_from_object.ToMatrix());
        eval.pred_sizes.push_back(e.size);
        eval.pred_scores.push_back(e.score);
        if (options.measure_shape && !e.mesh.Empty()) {
          record.chamfer = SurfaceChamfer(e.mesh, oracle.mesh_in_object, options.chamfer_points, options.seed);
        }
      }
    } catch (const std::exception& e) {
      record.reason = e.what();
      result.problems.push_back(record.frame + " instance " + std::to_string(gt.instance_id) + ": " + e.what());
    }
    result.objects.push_back(std::move(record));
  }
  return result;
}

DatasetEstimateResult EstimateDataset(const DatasetEstimateOptions& options) {
  return EstimateObservations(ReadDatasetObservations(options), options);
}

EstimateTimings SummarizeEstimates(const std::vector<ObjectRecord>& objects) {
  EstimateTimings t;
  std::vector<double> ms;
  double iterations = 0;
  for (const ObjectRecord& r : objects) {
    if (!r.reason.empty()) continue;
    ms.push_back(1e3 * (r.summary.shape_seconds + r.summary.pose_seconds));
    iterations += r.summary.shape.ransac_total_iterations > 0 ? r.summary.shape.ransac_total_iterations
                                                              : r.summary.shape.iterations;
  }
  t.num_estimated = static_cast<int>(ms.size());
  if (!ms.empty()) {
    std::sort(ms.begin(), ms.end());
    t.median_ms = ms[ms.size() / 2];
    t.mean_iterations = iterations / static_cast<double>(ms.size());
  }
  return t;
}

std::string ObjectRecordsJson(const DatasetEstimateResult& result) {
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectRecord& r : result.objects) {
    nlohmann::json j = {{"frame", r.frame},
                        {"instance_id", r.instance_id},
                        {"category", std::string(Name(r.category))},
                        {"model", r.model},
                        {"num_points", r.num_points}};
    if (!r.reason.empty()) {
      j["no_answer"] = r.reason;
    } else {
      j["score"] = r.score;
      j["summary"] = {{"shape_iterations", r.summary.shape.iterations},
                      {"shape_initial_loss", r.summary.shape.initial_loss},
                      {"shape_final_loss", r.summary.shape.final_loss},
                      {"shape_stop_reason", r.summary.shape.stop_reason},
                      {"ransac_iterations", r.summary.ransac_iterations},
                      {"inliers", r.summary.num_inliers},
                      {"inlier_rmse_m", r.summary.inlier_rmse_m},
                      {"shape_seconds", r.summary.shape_seconds},
                      {"pose_seconds", r.summary.pose_seconds},
                      {"mesh_seconds", r.summary.mesh_seconds}};
    }
    if (r.chamfer >= 0) j["chamfer_x1e3"] = r.chamfer * 1e3;
    if (r.oracle_chamfer >= 0) j["oracle_chamfer_x1e3"] = r.oracle_chamfer * 1e3;
    objects.push_back(j);
  }
  nlohmann::json out = {{"objects", objects}, {"problems", result.problems}};
  return out.dump(1) + "\n";
}

}  // namespace gcasp
