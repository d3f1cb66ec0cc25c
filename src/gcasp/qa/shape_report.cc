#include "gcasp/qa/shape_report.h"

#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/progress.h"
#include "gcasp/eval/chamfer.h"
#include "gcasp/mesh/mesh_io.h"
#include "gcasp/qa/contact_sheet.h"
#include "gcasp/raycast/ray_caster.h"
#include "gcasp/synth/coverage.h"
#include "gcasp/shape/shape_training.h"
#include "gcasp/synth/sdf_sampling.h"

namespace gcasp {
namespace fs = std::filesystem;

void ShapeReportOptions::Check() const {
  if (model_dir.empty()) throw std::invalid_argument("ShapeReportOptions.model_dir is empty");
  if (library_dir.empty()) throw std::invalid_argument("ShapeReportOptions.library_dir is empty");
  if (output_dir.empty()) throw std::invalid_argument("ShapeReportOptions.output_dir is empty");
  if (num_training < 0) throw std::invalid_argument("ShapeReportOptions.num_training must be >= 0");
  if (num_held_out < 0) throw std::invalid_argument("ShapeReportOptions.num_held_out must be >= 0");
  if (num_consistency < 2) throw std::invalid_argument("ShapeReportOptions.num_consistency must be >= 2");
  if (num_random < 0) throw std::invalid_argument("ShapeReportOptions.num_random must be >= 0");
  if (real_orientation_shapes < 1) throw std::invalid_argument("ShapeReportOptions.real_orientation_shapes must be >= 1");
  eval.Check();
}

namespace {

// An octahedron subdivided twice and pushed onto the sphere (128 faces).
TriangleMesh UnitSphereMesh() {
  std::vector<Eigen::Vector3d> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Eigen::Vector3i> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                    {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < 2; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      v.push_back((v[static_cast<size_t>(a)] + v[static_cast<size_t>(b)]).normalized());
      return midpoint[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& t : f) {
      const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      next.insert(next.end(), {{t[0], ab, ca}, {ab, t[1], bc}, {ca, bc, t[2]}, {ab, bc, ca}});
    }
    f = next;
  }
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) mesh.vertices.col(static_cast<Eigen::Index>(i)) = v[i];
  mesh.faces.resize(3, static_cast<Eigen::Index>(f.size()));
  for (size_t i = 0; i < f.size(); ++i) mesh.faces.col(static_cast<Eigen::Index>(i)) = f[i];
  return mesh;
}

// A colour per sphere index: hue around the wheel, three brightness steps.
cv::Vec3b IndexColor(int index) {
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((index * 37) % 180, 200, 255 - 60 * ((index / 5) % 3)));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

nlohmann::json ReconstructionJson(const ShapeReconstruction& r) {
  nlohmann::json j = {{"name", r.name}, {"chamfer_x1e3", r.chamfer * 1e3}};
  if (r.fit.iterations > 0) {
    j["fit"] = {{"iterations", r.fit.iterations},     {"initial_loss", r.fit.initial_loss},
                {"final_loss", r.fit.final_loss},     {"seconds", r.fit.seconds},
                {"stop_reason", r.fit.stop_reason}};
  }
  if (!r.error.empty()) j["error"] = r.error;
  return j;
}

nlohmann::json Summary(const std::vector<ShapeReconstruction>& list) {
  std::vector<double> values;
  for (const auto& r : list) {
    if (r.error.empty()) values.push_back(r.chamfer * 1e3);
  }
  if (values.empty()) return {{"count", 0}};
  std::sort(values.begin(), values.end());
  double mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  return {{"count", values.size()},
          {"mean_chamfer_x1e3", mean},
          {"median_chamfer_x1e3", values[values.size() / 2]},
          {"max_chamfer_x1e3", values.back()},
          {"failed", list.size() - values.size()}};
}

cv::Mat Tile(const TriangleMesh& mesh, const Eigen::Vector3d& color) {
  ThumbnailOptions options;
  options.color = color;
  if (mesh.Empty()) return cv::Mat(options.size, options.size, CV_8UC3, cv::Scalar(255, 255, 255));
  return RenderThumbnail(mesh, options);
}

}  // namespace

cv::Mat RenderSpheresThumbnail(const std::vector<Sphere>& spheres, int size) {
  ThumbnailOptions options;
  options.size = size;
  const ThumbnailView view = MakeThumbnailView(options);
  const Intrinsics& intrinsics = view.intrinsics;
  const Sim3d& camera_from_world = view.camera_from_world;
  static const TriangleMesh unit = UnitSphereMesh();
  RayCaster caster;
  for (size_t i = 0; i < spheres.size(); ++i) {
    const Sim3d placed(spheres[i].radius, Eigen::Matrix3d::Identity(), spheres[i].center.cast<double>());
    caster.AddMesh(unit.Transformed(placed), static_cast<int>(i));
  }
  caster.Commit();
  const DepthImages images = caster.Render(intrinsics, camera_from_world);
  cv::Mat bgr(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, -0.7, -0.6).normalized();
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const int id = images.ids.at<int32_t>(v, u);
      if (id < 0) continue;
      const cv::Vec3f n = images.normals_in_camera.at<cv::Vec3f>(v, u);
      const double shade = 0.35 + 0.65 * std::abs(Eigen::Vector3d(n[0], n[1], n[2]).dot(light));
      const cv::Vec3b c = IndexColor(id);
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(cv::saturate_cast<uint8_t>(shade * c[0]), cv::saturate_cast<uint8_t>(shade * c[1]),
                                          cv::saturate_cast<uint8_t>(shade * c[2]));
    }
  }
  return bgr;
}

ShapeReport RunShapeReport(const ShapeReportOptions& options) {
  options.Check();
  const ShapeModel model = ShapeModel::Load(options.model_dir);
  ShapeReport report;
  report.category = model.category();
  const Category category = model.category();
  const std::string synset(Info(category).shapenet_synset);
  const ShapeEvalOptions& eval = options.eval;
  const LatentCode mean = model.LatentMean();
  const TriangleMesh mean_mesh = ExtractLatentMesh(model, mean, eval.mesh).mesh;

  // Training shapes from their own latents.
  const auto& ids = model.training_shape_ids();
  {
    const int n = std::min<int>(options.num_training, static_cast<int>(ids.size()));
    Progress progress("training shapes", static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      ShapeReconstruction r;
      r.name = ids[static_cast<size_t>(i)];
      try {
        const TriangleMesh reference = ReadMesh(options.library_dir / synset / r.name / "model.obj");
        r = CompareWithReference(model, model.TrainingLatent(i), reference, eval);
        r.name = ids[static_cast<size_t>(i)];
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      report.training.push_back(std::move(r));
      progress.Advance(1, ids[static_cast<size_t>(i)]);
    }
  }

  // Held-out shapes by fitting; the mean shape against each.
  if (!options.held_out_dir.empty()) {
    const std::vector<std::string> held = ListLibraryShapes(options.held_out_dir, category, options.num_held_out, {"model.obj", "sdf_samples.bin"});
    if (held.empty()) LOG(WARNING) << options.held_out_dir.string() << ": no held-out shapes of " << Name(category);
    Progress progress("held-out shapes", held.size());
    for (const std::string& id : held) {
      ShapeReconstruction r, m;
      try {
        const fs::path dir = options.held_out_dir / synset / id;
        const TriangleMesh reference = ReadMesh(dir / "model.obj");
        const SdfSamples samples = ReadSdfSamples(dir / "sdf_samples.bin");
        r = FitAndCompare(model, samples.points, samples.distances, reference, eval);
        m.z = mean;
        m.mesh = mean_mesh;
        m.chamfer = SurfaceChamfer(mean_mesh, reference, eval.chamfer_points, eval.seed);
      } catch (const std::exception& e) {
        r.error = m.error = e.what();
      }
      r.name = m.name = id;
      report.held_out.push_back(std::move(r));
      report.mean_vs_held_out.push_back(std::move(m));
      progress.Advance(1, id);
    }
  }

  // Real objects: oriented into the NOCS frame by the coverage search, then
  // fitted from surface points.
  if (!options.real_data_dir.empty() && fs::exists(options.real_data_dir)) {
    CoverageOptions coverage;
    coverage.data_dir = options.real_data_dir;
    coverage.categories = {category};
    coverage.library_dir = options.library_dir;
    coverage.count_per_category = options.real_orientation_shapes;
    const std::vector<RealObject> reals = ReadRealObjects(coverage);
    const std::vector<GeneratedSample> generated = MakeGeneratedSamples(category, coverage);
    Progress progress("real objects", reals.size());
    for (const RealObject& real : reals) {
      ShapeReconstruction r;
      try {
        const CoverageMatch match = MatchRealObject(real, generated, coverage);
        std::mt19937_64 rng(eval.seed);
        const Eigen::Matrix3Xd surface =
            match.real_nocs.Empty() ? match.real_points_nocs : match.real_nocs.SampleSurface(eval.chamfer_points, rng);
        Eigen::Matrix3Xd fit_points = surface;
        if (fit_points.cols() > 20000) fit_points = fit_points.leftCols(20000);
        const LatentFitResult fit = FitLatentToSurface(model, fit_points.cast<float>(), eval.fit);
        r.z = fit.z;
        r.fit = fit.summary;
        r.mesh = ExtractLatentMesh(model, fit.z, eval.mesh).mesh;
        if (r.mesh.Empty()) {
          r.error = "the decoded surface is empty";
        } else {
          std::mt19937_64 rng2(eval.seed + 1);
          r.chamfer = ChamferDistance(r.mesh.SampleSurface(eval.chamfer_points, rng2), surface);
        }
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      r.name = real.name;
      report.real.push_back(std::move(r));
      progress.Advance(1, real.name);
    }
  } else if (!options.real_data_dir.empty()) {
    report.skipped.push_back(options.real_data_dir.string() + " not found: real objects skipped");
  }

  // Sphere consistency over training latents.
  {
    std::vector<LatentCode> latents;
    const int n = std::min<int>(options.num_consistency, static_cast<int>(ids.size()));
    for (int i = 0; i < n; ++i) latents.push_back(model.TrainingLatent(i));
    if (latents.size() >= 2) report.consistency = MeasureSphereConsistency(model, latents);
  }

  // report.json
  nlohmann::json j;
  j["category"] = std::string(Name(category));
  j["model"] = options.model_dir.string();
  j["mesh_resolution"] = eval.mesh.resolution;
  j["chamfer_points"] = eval.chamfer_points;
  j["fit"] = {{"iterations", eval.fit.iterations}, {"learning_rate", eval.fit.learning_rate},
              {"points_per_iteration", eval.fit.points_per_iteration}};
  auto list = [](const std::vector<ShapeReconstruction>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& r : v) a.push_back(ReconstructionJson(r));
    return a;
  };
  j["training"] = {{"summary", Summary(report.training)}, {"shapes", list(report.training)}};
  j["held_out"] = {{"summary", Summary(report.held_out)}, {"shapes", list(report.held_out)}};
  j["mean_shape_vs_held_out"] = {{"summary", Summary(report.mean_vs_held_out)}, {"shapes", list(report.mean_vs_held_out)}};
  j["real"] = {{"summary", Summary(report.real)}, {"objects", list(report.real)}};
  const SphereConsistency& c = report.consistency;
  j["sphere_consistency"] = {{"num_shapes", c.num_shapes},
                             {"median_spread", c.median_spread},
                             {"median_neighbour_distance", c.median_neighbour_distance},
                             {"identity_share", c.identity_share},
                             {"identity_share_top5", c.identity_share_top5},
                             {"chance_identity_share", 1.0 / model.architecture().num_spheres}};
  j["skipped"] = report.skipped;
  WriteTextAtomically(options.output_dir / "report.json", j.dump(2) + "\n");

  // sheet.png: mean + random shapes; training pairs; held-out pairs; real.
  const Eigen::Vector3d gt_color(0.85, 0.75, 0.6), model_color(0.65, 0.75, 0.9);
  std::vector<cv::Mat> tiles;
  std::vector<std::string> labels;
  tiles.push_back(Tile(mean_mesh, model_color));
  labels.push_back("mean z");
  {
    std::mt19937_64 rng(options.eval.seed + 11);
    for (int i = 0; i < options.num_random; ++i) {
      const LatentCode z = SampleLatent(model, rng);
      tiles.push_back(Tile(ExtractLatentMesh(model, z, eval.mesh).mesh, model_color));
      labels.push_back("random " + std::to_string(i));
    }
  }
  auto add_pairs = [&](const std::vector<ShapeReconstruction>& list, const std::string& kind, const fs::path& lib,
                       int max_pairs) {
    int added = 0;
    for (const auto& r : list) {
      if (added >= max_pairs) break;
      if (!r.error.empty()) continue;
      try {
        tiles.push_back(Tile(ReadMesh(lib / synset / r.name / "model.obj"), gt_color));
      } catch (const std::exception&) {
        continue;
      }
      labels.push_back("gt " + r.name);
      tiles.push_back(Tile(r.mesh, model_color));
      char text[64];
      std::snprintf(text, sizeof(text), "%s CD %.2f", kind.c_str(), r.chamfer * 1e3);
      labels.push_back(text);
      ++added;
    }
  };
  add_pairs(report.training, "train", options.library_dir, 8);
  if (!options.held_out_dir.empty()) add_pairs(report.held_out, "held-out", options.held_out_dir, 8);
  for (const auto& r : report.real) {
    if (!r.error.empty()) continue;
    tiles.push_back(Tile(r.mesh, model_color));
    // The file name only, shortened to fit under the tile.
    std::string short_name = r.name.substr(r.name.rfind('/') + 1);
    if (short_name.size() > 18) short_name = short_name.substr(0, 17) + "~";
    char text[96];
    std::snprintf(text, sizeof(text), "%s CD %.2f", short_name.c_str(), r.chamfer * 1e3);
    labels.push_back(text);
  }
  WriteImageAtomically(options.output_dir / "sheet.png", MakeContactSheet(tiles, labels, 8));

  // spheres.png: 8 training shapes, mesh above spheres.
  tiles.clear();
  labels.clear();
  const int n_spheres = std::min<int>(8, static_cast<int>(report.training.size()));
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < n_spheres; ++i) {
      const auto& r = report.training[static_cast<size_t>(i)];
      if (pass == 0) {
        tiles.push_back(Tile(r.mesh, model_color));
        labels.push_back(r.name);
      } else {
        tiles.push_back(RenderSpheresThumbnail(model.Spheres(model.TrainingLatent(i))));
        labels.push_back("g_c spheres");
      }
    }
  }
  if (!tiles.empty()) WriteImageAtomically(options.output_dir / "spheres.png", MakeContactSheet(tiles, labels, n_spheres));
  return report;
}

}  // namespace gcasp
