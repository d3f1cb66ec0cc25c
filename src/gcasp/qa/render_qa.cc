#include "gcasp/qa/render_qa.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/format.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/output_path.h"
#include "gcasp/core/progress.h"
#include "gcasp/eval/eval_input.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

nlohmann::json Optional(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json AgreementJson(const DepthAgreement& a) {
  return {{"depth_mae_m", Optional(a.depth_mae_m)},
          {"within_1cm", Optional(a.within_1cm)},
          {"within_2cm", Optional(a.within_2cm)},
          {"within_5cm", Optional(a.within_5cm)},
          {"silhouette_iou", Optional(a.silhouette_iou)},
          {"num_mask_pixels", a.num_mask_pixels},
          {"num_valid_mask_pixels", a.num_valid_mask_pixels},
          {"num_rendered_pixels", a.num_rendered_pixels},
          {"num_compared_pixels", a.num_compared_pixels}};
}

cv::Mat ToBgr(const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

void RenderQaOptions::Check() const {
  if (output_dir.empty()) throw std::invalid_argument("RenderQaOptions::output_dir must not be empty");
  if (objects.empty()) {
    throw std::invalid_argument("RenderQaOptions.objects is empty (\"gt\" or a predictions file)");
  }
  if (max_frames < 0) throw std::invalid_argument("RenderQaOptions::max_frames must be >= 0");
  render.Check();
  overlay.Check();
  residual.Check();
  glb.Check();
}

Scene GroundTruthScene(const FrameData& data, const fs::path& dataset_root, ObjectModelCache& models,
                       bool box_when_mesh_missing, std::vector<std::string>* problems) {
  Scene scene;
  scene.frame_name = data.frame.name;
  scene.intrinsics = data.frame.intrinsics;
  for (const ObjectPose& pose : data.ground_truth) {
    const std::string what = "instance " + std::to_string(pose.instance_id) + " (" + std::string(Name(pose.category)) +
                             (pose.model.empty() ? "" : ", model " + pose.model) + ")";
    SceneObject object;
    object.pose = pose;
    const std::optional<fs::path> path = FindObjectModel(dataset_root, data.frame.name, pose);
    if (path) {
      try {
        const ObjectModel& model = models.Load(*path);
        object.mesh_in_object = model.mesh_in_object;
        object.mesh_source = path->string();
        for (const std::string& w : model.warnings) problems->push_back(w);
        const Eigen::Vector3d size_difference = model.normalization.nocs_size - pose.nocs_size;
        if (size_difference.cwiseAbs().maxCoeff() > 0.02) {
          problems->push_back(what + ": the mesh's NOCS box " + FormatVector(model.normalization.nocs_size) +
                              " differs from the annotated size " + FormatVector(pose.nocs_size) + " (" +
                              path->string() + ")");
        }
      } catch (const std::runtime_error& e) {
        problems->push_back(what + ": " + e.what());
      }
    } else {
      problems->push_back(what + ": no mesh under " + (dataset_root / "obj_models").string() +
                          (box_when_mesh_missing ? "; drawn as its box" : "; left out"));
    }
    if (object.mesh_in_object.Empty()) {
      if (!box_when_mesh_missing || !(pose.nocs_size.array() > 0.0).all()) continue;
      object.mesh_in_object = BoxMesh(pose.nocs_size);
      object.mesh_source = "box";
    }
    scene.objects.push_back(std::move(object));
  }
  return scene;
}

Scene PredictedScene(const FrameData& data, const EvalFrame& predictions, std::vector<std::string>* problems) {
  predictions.Check();
  Scene scene;
  scene.frame_name = data.frame.name;
  scene.intrinsics = data.frame.intrinsics;
  // Mask centroids of the instances, pixels.
  std::map<int32_t, Eigen::Vector2d> centroids;
  for (const InstanceAnnotation& instance : data.frame.instances) {
    const cv::Moments m = cv::moments(data.frame.InstanceMask(instance.instance_id), true);
    if (m.m00 > 0) centroids[instance.instance_id] = Eigen::Vector2d(m.m10 / m.m00, m.m01 / m.m00);
  }
  const Intrinsics& k = data.frame.intrinsics;
  for (size_t p = 0; p < predictions.pred_categories.size(); ++p) {
    SceneObject object;
    object.pose.category = predictions.pred_categories[p];
    object.pose.camera_from_object = Sim3d::FromMatrix(predictions.pred_camera_from_object[p]);
    object.pose.nocs_size = predictions.pred_sizes[p];
    object.pose.score = predictions.pred_scores[p];
    object.mesh_in_object = BoxMesh(object.pose.nocs_size);
    object.mesh_source = "box";
    const Eigen::Vector3d t = object.pose.camera_from_object.translation;
    double best = std::numeric_limits<double>::infinity();
    if (t.z() > 0) {
      const Eigen::Vector2d pixel(k.fx * t.x() / t.z() + k.cx, k.fy * t.y() / t.z() + k.cy);
      for (const InstanceAnnotation& instance : data.frame.instances) {
        const auto c = centroids.find(instance.instance_id);
        if (instance.category != object.pose.category || c == centroids.end()) continue;
        const double d = (c->second - pixel).norm();
        if (d < best) best = d, object.pose.instance_id = instance.instance_id;
      }
    }
    if (object.pose.instance_id != kNoInstance)
      centroids.erase(object.pose.instance_id);
    else
      problems->push_back("prediction " + std::to_string(p) + " (" + std::string(Name(object.pose.category)) +
                          "): no instance of its category left to compare with");
    if ((object.pose.nocs_size.array() > 0.0).all()) scene.objects.push_back(std::move(object));
  }
  return scene;
}

FrameRenderResult RenderFrame(const FrameData& data, const Scene& scene, Renderer& renderer,
                              const RenderQaOptions& options) {
  options.Check();
  scene.Check();
  const RgbdFrame& frame = data.frame;
  if (scene.intrinsics != frame.intrinsics) {
    throw std::invalid_argument("RenderFrame: the scene's intrinsics differ from frame " + frame.name + "'s");
  }
  FrameRenderResult result;
  result.name = frame.name;
  result.problems = data.problems;

  std::vector<RenderObject> objects;
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const SceneObject& o = scene.objects[k];
    objects.push_back(
        {o.mesh_in_object, o.pose.camera_from_object, static_cast<int>(k), CategoryColor01(o.pose.category)});
  }
  renderer.SetScene(objects);
  const auto start = std::chrono::steady_clock::now();
  const RenderedImages rendered = renderer.Render(frame.intrinsics, options.render);
  result.render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  const cv::Mat observed = frame.depth_m.empty() ? cv::Mat::zeros(rendered.depth_m.size(), CV_32FC1) : frame.depth_m;
  DepthAgreementSums pooled;
  cv::Mat all_masks = cv::Mat::zeros(rendered.depth_m.size(), CV_8UC1);
  cv::Mat outlines = cv::Mat::zeros(rendered.depth_m.size(), CV_8UC1);
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const ObjectPose& pose = scene.objects[k].pose;
    const cv::Mat mask = frame.instance_ids.empty() || pose.instance_id < 0
                             ? cv::Mat::zeros(rendered.depth_m.size(), CV_8UC1)
                             : frame.InstanceMask(pose.instance_id);
    const DepthAgreementSums sums =
        CountDepthAgreement(rendered.depth_m, rendered.ids, static_cast<int>(k), observed, mask);
    pooled += sums;
    all_masks |= mask;
    cv::Mat gradient;
    cv::morphologyEx(mask, gradient, cv::MORPH_GRADIENT, cv::Mat());
    outlines |= gradient & mask;
    result.objects.push_back(
        {sums.Finish(pose.instance_id, pose.category), scene.ObjectName(k), scene.objects[k].mesh_source, pose.score});
  }
  // The frame's silhouette: union of the renders against union of the masks.
  const cv::Mat any_render = rendered.ids >= 0;
  pooled.intersection = cv::countNonZero(any_render & all_masks);
  pooled.union_ = cv::countNonZero(any_render | all_masks);
  result.frame = pooled.Finish(kNoInstance, Category::kBottle);

  const fs::path dir = options.output_dir / FrameOutputPath(frame.name);
  if (options.write_glb) WriteSceneGlb(dir / "scene.glb", scene, options.glb);
  if (options.write_ply) WriteScenePly(dir / "scene.ply", dir / "objects", scene);
  if (options.write_images) {
    std::vector<ObjectPose> poses;
    for (const SceneObject& o : scene.objects) poses.push_back(o.pose);
    cv::Mat overlay = RenderOverlay(frame.color, rendered, poses, frame.intrinsics, options.overlay);
    if (options.outline_masks && !frame.instance_ids.empty()) {
      for (const InstanceAnnotation& instance : frame.instances) {
        cv::Mat edge;
        cv::morphologyEx(frame.InstanceMask(instance.instance_id), edge, cv::MORPH_GRADIENT, cv::Mat());
        overlay.setTo(cv::Scalar(255, 230, 0), edge);
      }
    }
    WriteImageAtomically(dir / "overlay.png", ToBgr(overlay));
    WriteImageAtomically(dir / "depth_residual.png",
                         ToBgr(DepthResidualImage(rendered.depth_m, observed, options.residual, outlines)));
  }
  result.ok = true;
  if (options.write_result_json) WriteTextAtomically(dir / "result.json", FrameResultJson(result));
  return result;
}

std::string FrameResultJson(const FrameRenderResult& result) {
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectRenderResult& o : result.objects) {
    nlohmann::json j = {{"instance_id", o.agreement.instance_id},
                        {"category", std::string(Name(o.agreement.category))},
                        {"name", o.name},
                        {"mesh_source", o.mesh_source},
                        {"score", o.score}};
    j.update(AgreementJson(o.agreement));
    objects.push_back(j);
  }
  nlohmann::json j = {{"name", result.name},
                      {"ok", result.ok},
                      {"objects", objects},
                      {"frame", AgreementJson(result.frame)},
                      {"render_ms", result.render_ms},
                      {"problems", result.problems}};
  if (!result.error.empty()) j["error"] = result.error;
  return j.dump(2) + "\n";
}

RenderQaSummary RenderDataset(const Dataset& dataset, const fs::path& dataset_root, const RenderQaOptions& options) {
  options.Check();
  size_t n = dataset.NumFrames();
  if (options.max_frames > 0) n = std::min(n, static_cast<size_t>(options.max_frames));
  RenderQaSummary summary;
  Renderer renderer;
  VLOG(1) << renderer.Describe();
  ObjectModelCache models;
  // Predictions by frame name, when they are what is rendered.
  std::map<std::string, EvalFrame> predictions;
  if (options.objects != "gt") {
    for (EvalFrame& f : ReadEvalFrames(options.objects)) {
      if (f.name.empty()) {
        throw std::runtime_error(options.objects +
                                 ": a frame without a name (predictions need frame names to be "
                                 "rendered; gcasp estimate and gcasp reconstruct write them)");
      }
      predictions[f.name] = std::move(f);
    }
  }
  Progress progress("render", n);
  nlohmann::json frames = nlohmann::json::array();
  for (size_t i = 0; i < n; ++i) {
    FrameRenderResult result;
    result.name = dataset.FrameName(i);
    try {
      const FrameData data = dataset.ReadFrame(i);
      std::vector<std::string> problems;
      Scene scene;
      if (options.objects == "gt") {
        scene = GroundTruthScene(data, dataset_root, models, options.box_when_mesh_missing, &problems);
      } else if (const auto found = predictions.find(result.name); found != predictions.end()) {
        scene = PredictedScene(data, found->second, &problems);
      } else {
        scene.frame_name = data.frame.name;
        scene.intrinsics = data.frame.intrinsics;
        problems.push_back("no predictions for this frame in " + options.objects);
      }
      for (const std::string& p : problems) LOG(WARNING) << result.name << ": " << p;
      // RenderFrame keeps the frame's own problems; add the scene's.
      FrameData with_problems = data;
      with_problems.problems.insert(with_problems.problems.end(), problems.begin(), problems.end());
      result = RenderFrame(with_problems, scene, renderer, options);
    } catch (const std::exception& e) {
      result.ok = false;
      result.error = e.what();
      LOG(ERROR) << result.name << ": " << e.what();
      ++summary.num_failed_frames;
    }
    summary.num_objects += static_cast<int>(result.objects.size());
    nlohmann::json f = {{"name", result.name},
                        {"ok", result.ok},
                        {"num_objects", result.objects.size()},
                        {"frame", AgreementJson(result.frame)}};
    if (!result.ok) f["error"] = result.error;
    frames.push_back(f);
    summary.frames.push_back(std::move(result));
    progress.Advance(1, summary.frames.back().name);
  }
  WriteTextAtomically(options.output_dir / "summary.json",
                      nlohmann::json{{"dataset", dataset.Describe()},
                                     {"objects", options.objects},
                                     {"num_frames", n},
                                     {"num_failed_frames", summary.num_failed_frames},
                                     {"frames", frames}}
                              .dump(2) +
                          "\n");
  return summary;
}

}  // namespace gcasp
