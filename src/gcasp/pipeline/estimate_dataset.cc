#include "gcasp/pipeline/estimate_dataset.h"

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gcasp/core/backproject.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/progress.h"
#include "gcasp/io/nocs_dataset.h"
#include "gcasp/scene/model_lookup.h"
#include "gcasp/shape/shape_eval.h"
#include "gcasp/shape/shape_model.h"
#include "gcasp/shape/sphere_decoder.h"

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

struct CategoryModel {
  ShapeModel model;
  SphereDecoder decoder;
};

// z* of a ground-truth mesh, fitted once per model file.
struct OracleShape {
  LatentCode z;
  std::vector<Sphere> spheres;
  TriangleMesh mesh_in_object;
  double chamfer = -1.0;
};

}  // namespace

DatasetEstimateResult EstimateDataset(const DatasetEstimateOptions& options) {
  options.Check();
  NocsReadOptions read;
  read.read_coord = false;
  read.read_imperfect_mask = options.use_imperfect_masks;
  const NocsDataset dataset(options.data_dir, read);
  std::map<Category, std::unique_ptr<CategoryModel>> models;
  auto model_of = [&](Category c) -> CategoryModel& {
    auto& slot = models[c];
    if (!slot) {
      ShapeModel model = ShapeModel::Load(ShapeModelDir(options.models_root, c));
      SphereDecoder decoder = SphereDecoder::FromModel(model);
      slot = std::make_unique<CategoryModel>(CategoryModel{std::move(model), std::move(decoder)});
    }
    return *slot;
  };
  std::map<fs::path, OracleShape> oracle_shapes;
  ObjectModelCache meshes;
  std::mt19937_64 rng(options.seed);

  DatasetEstimateResult result;
  const size_t n_frames = options.max_frames > 0 ? std::min<size_t>(options.max_frames, dataset.NumFrames())
                                                 : dataset.NumFrames();
  Progress progress("frames", n_frames);
  for (size_t f = 0; f < n_frames; ++f) {
    const std::string& name = dataset.FrameName(f);
    FrameData data;
    try {
      data = dataset.ReadFrame(f);
    } catch (const std::exception& e) {
      result.problems.push_back(e.what());
      progress.Advance();
      continue;
    }
    for (const auto& p : data.problems) result.problems.push_back(p);
    if (data.ground_truth.empty()) {
      result.problems.push_back(name + ": no ground truth; the oracle needs it (frame skipped)");
      progress.Advance();
      continue;
    }
    EvalFrame eval;
    const cv::Mat& exact = data.frame.instance_ids;
    const cv::Mat& mask = data.imperfect_instance_ids.empty() ? exact : data.imperfect_instance_ids;
    for (const ObjectPose& gt : data.ground_truth) {
      eval.gt_categories.push_back(gt.category);
      eval.gt_camera_from_object.push_back(gt.camera_from_object.ToMatrix());
      eval.gt_sizes.push_back(gt.nocs_size);
      eval.gt_handle_visible.push_back(gt.handle_visible);

      ObjectRecord record;
      record.frame = name;
      record.instance_id = gt.instance_id;
      record.category = gt.category;
      record.model = gt.model;
      try {
        CategoryModel& cm = model_of(gt.category);
        // The oracle's z*: fitted to the ground-truth mesh.
        const auto model_path = FindObjectModel(options.data_dir, name, gt);
        if (!model_path) throw std::runtime_error("no mesh for model '" + gt.model + "' (the oracle needs it)");
        auto it = oracle_shapes.find(*model_path);
        if (it == oracle_shapes.end()) {
          OracleShape shape;
          shape.mesh_in_object = meshes.Load(*model_path).mesh_in_object;
          std::mt19937_64 surface_rng(options.seed + oracle_shapes.size());
          const Eigen::Matrix3Xf surface =
              shape.mesh_in_object.SampleSurface(options.oracle_surface_points, surface_rng).cast<float>();
          shape.z = FitLatentToSurface(cm.model, surface, options.oracle_fit).z;
          shape.spheres = cm.decoder.Spheres(shape.z);
          if (options.measure_shape) {
            ShapeEvalOptions eval_options;
            eval_options.chamfer_points = options.chamfer_points;
            eval_options.mesh = options.estimate.mesh;
            const ShapeReconstruction r = CompareWithReference(cm.model, shape.z, shape.mesh_in_object, eval_options);
            shape.chamfer = r.error.empty() ? r.chamfer : -1.0;
          }
          it = oracle_shapes.emplace(*model_path, std::move(shape)).first;
        }
        const OracleShape& oracle = it->second;
        record.oracle_chamfer = oracle.chamfer;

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
        record.num_points = static_cast<int>(points.points_in_camera.cols());
        OracleLabelOptions oracle_options = options.oracle;
        oracle_options.seed = options.oracle.seed + result.objects.size();
        const std::vector<int> labels =
            OracleLabels(points.points_in_camera, on_object, gt.camera_from_object, oracle.spheres, oracle_options);
        const ObjectEstimateOrReason estimate = EstimateObject(gt.category, cm.decoder, &cm.model,
                                                               points.points_in_camera, labels, options.estimate);
        if (!estimate.estimate) {
          record.reason = estimate.reason;
        } else {
          const ObjectEstimate& e = *estimate.estimate;
          record.summary = e.summary;
          record.score = e.score;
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
        result.problems.push_back(name + " instance " + std::to_string(gt.instance_id) + ": " + e.what());
      }
      result.objects.push_back(std::move(record));
    }
    result.frames.push_back(std::move(eval));
    result.frame_names.push_back(name);
    progress.Advance(1, name);
  }
  return result;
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
