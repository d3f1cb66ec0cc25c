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
#include "gcasp/shape/shape_training.h"
#include "gcasp/synth/coverage.h"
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
  if (real_orientation_shapes < 1)
    throw std::invalid_argument("ShapeReportOptions.real_orientation_shapes must be >= 1");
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
    j["fit"] = {{"iterations", r.fit.iterations},
                {"initial_loss", r.fit.initial_loss},
                {"final_loss", r.fit.final_loss},
                {"seconds", r.fit.seconds},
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
      bgr.at<cv::Vec3b>(v, u) =
          cv::Vec3b(cv::saturate_cast<uint8_t>(shade * c[0]), cv::saturate_cast<uint8_t>(shade * c[1]),
                    cv::saturate_cast<uint8_t>(shade * c[2]));
    }
  }
  return bgr;
}

namespace {

// Training shapes from their own latents.
std::vector<ShapeReconstruction> EvaluateTraining(const ShapeModel& model, const ShapeReportOptions& options,
                                                  const std::string& synset) {
  std::vector<ShapeReconstruction> training;
  const auto& ids = model.training_shape_ids();
  const int n = std::min<int>(options.num_training, static_cast<int>(ids.size()));
  Progress progress("training shapes", static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    ShapeReconstruction r;
    r.name = ids[static_cast<size_t>(i)];
    try {
      const TriangleMesh reference = ReadMesh(options.library_dir / synset / r.name / "model.obj");
      r = CompareWithReference(model, model.TrainingLatent(i), reference, options.eval);
      r.name = ids[static_cast<size_t>(i)];
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    training.push_back(std::move(r));
    progress.Advance(1, ids[static_cast<size_t>(i)]);
  }
  return training;
}

// Held-out shapes by fitting; the mean shape (`mean`, meshed as
// `mean_mesh`) against each.
void EvaluateHeldOut(const ShapeModel& model, const ShapeReportOptions& options, const std::string& synset,
                     const LatentCode& mean, const TriangleMesh& mean_mesh, ShapeReport& report) {
  const Category category = model.category();
  const ShapeEvalOptions& eval = options.eval;
  const std::vector<std::string> held =
      ListLibraryShapes(options.held_out_dir, category, options.num_held_out, {"model.obj", "sdf_samples.bin"});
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

// One real object, oriented into the NOCS frame by the coverage search,
// then fitted from surface points, into `r` (what is done when a step
// throws stays there).
void FitRealObject(const ShapeModel& model, const ShapeEvalOptions& eval, const RealObject& real,
                   const std::vector<GeneratedSample>& generated, const CoverageOptions& coverage,
                   ShapeReconstruction& r) {
  const CoverageMatch match = MatchRealObject(real, generated, coverage);
  std::mt19937_64 rng(eval.seed);
  const Eigen::Matrix3Xd surface =
      match.real_nocs.Empty() ? match.real_points_nocs : match.real_nocs.SampleSurface(eval.chamfer_points, rng);
  // At most 20000 points (not `m = m.leftCols(n)`: the resize frees what it copies).
  const Eigen::Matrix3Xd fit_points = surface.leftCols(std::min<Eigen::Index>(surface.cols(), 20000));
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
}

// Real objects of the model's category under options.real_data_dir.
std::vector<ShapeReconstruction> EvaluateReal(const ShapeModel& model, const ShapeReportOptions& options) {
  CoverageOptions coverage;
  coverage.data_dir = options.real_data_dir;
  coverage.categories = {model.category()};
  coverage.library_dir = options.library_dir;
  coverage.count_per_category = options.real_orientation_shapes;
  const std::vector<RealObject> reals = ReadRealObjects(coverage);
  const std::vector<GeneratedSample> generated = MakeGeneratedSamples(model.category(), coverage);
  std::vector<ShapeReconstruction> real_fits;
  Progress progress("real objects", reals.size());
  for (const RealObject& real : reals) {
    ShapeReconstruction r;
    try {
      FitRealObject(model, options.eval, real, generated, coverage, r);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    r.name = real.name;
    real_fits.push_back(std::move(r));
    progress.Advance(1, real.name);
  }
  return real_fits;
}

// report.json.
void WriteReportJson(const ShapeModel& model, const ShapeReportOptions& options, const ShapeReport& report) {
  const ShapeEvalOptions& eval = options.eval;
  nlohmann::json j;
  j["category"] = std::string(Name(model.category()));
  j["model"] = options.model_dir.string();
  j["mesh_resolution"] = eval.mesh.resolution;
  j["chamfer_points"] = eval.chamfer_points;
  j["fit"] = {{"iterations", eval.fit.iterations},
              {"learning_rate", eval.fit.learning_rate},
              {"points_per_iteration", eval.fit.points_per_iteration}};
  auto list = [](const std::vector<ShapeReconstruction>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& r : v) a.push_back(ReconstructionJson(r));
    return a;
  };
  j["training"] = {{"summary", Summary(report.training)}, {"shapes", list(report.training)}};
  j["held_out"] = {{"summary", Summary(report.held_out)}, {"shapes", list(report.held_out)}};
  j["mean_shape_vs_held_out"] = {{"summary", Summary(report.mean_vs_held_out)},
                                 {"shapes", list(report.mean_vs_held_out)}};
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
}

const Eigen::Vector3d kGtColor(0.85, 0.75, 0.6), kModelColor(0.65, 0.75, 0.9);

// Tiles of a contact sheet and the labels under them.
struct Sheet {
  std::vector<cv::Mat> tiles;
  std::vector<std::string> labels;
};

// Up to `max_pairs` pairs of tiles: the ground truth (from `lib`), then the
// reconstruction with its chamfer distance.
void AddPairs(const std::vector<ShapeReconstruction>& list, const std::string& kind, const fs::path& lib,
              const std::string& synset, int max_pairs, Sheet& sheet) {
  int added = 0;
  for (const auto& r : list) {
    if (added >= max_pairs) break;
    if (!r.error.empty()) continue;
    try {
      sheet.tiles.push_back(Tile(ReadMesh(lib / synset / r.name / "model.obj"), kGtColor));
    } catch (const std::exception&) {
      continue;
    }
    sheet.labels.push_back("gt " + r.name);
    sheet.tiles.push_back(Tile(r.mesh, kModelColor));
    char text[64];
    std::snprintf(text, sizeof(text), "%s CD %.2f", kind.c_str(), r.chamfer * 1e3);
    sheet.labels.push_back(text);
    ++added;
  }
}

// sheet.png: mean + random shapes; training pairs; held-out pairs; real.
void WriteShapeSheet(const ShapeModel& model, const ShapeReportOptions& options, const std::string& synset,
                     const TriangleMesh& mean_mesh, const ShapeReport& report) {
  Sheet sheet;
  sheet.tiles.push_back(Tile(mean_mesh, kModelColor));
  sheet.labels.push_back("mean z");
  std::mt19937_64 rng(options.eval.seed + 11);
  for (int i = 0; i < options.num_random; ++i) {
    const LatentCode z = SampleLatent(model, rng);
    sheet.tiles.push_back(Tile(ExtractLatentMesh(model, z, options.eval.mesh).mesh, kModelColor));
    sheet.labels.push_back("random " + std::to_string(i));
  }
  AddPairs(report.training, "train", options.library_dir, synset, 8, sheet);
  if (!options.held_out_dir.empty()) AddPairs(report.held_out, "held-out", options.held_out_dir, synset, 8, sheet);
  for (const auto& r : report.real) {
    if (!r.error.empty()) continue;
    sheet.tiles.push_back(Tile(r.mesh, kModelColor));
    // The file name only, shortened to fit under the tile.
    std::string short_name = r.name.substr(r.name.rfind('/') + 1);
    if (short_name.size() > 18) short_name = short_name.substr(0, 17) + "~";
    char text[96];
    std::snprintf(text, sizeof(text), "%s CD %.2f", short_name.c_str(), r.chamfer * 1e3);
    sheet.labels.push_back(text);
  }
  WriteImageAtomically(options.output_dir / "sheet.png", MakeContactSheet(sheet.tiles, sheet.labels, 8));
}

// spheres.png: 8 training shapes, mesh above spheres.
void WriteSpheresSheet(const ShapeModel& model, const ShapeReportOptions& options, const ShapeReport& report) {
  Sheet sheet;
  const int n_spheres = std::min<int>(8, static_cast<int>(report.training.size()));
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < n_spheres; ++i) {
      const auto& r = report.training[static_cast<size_t>(i)];
      if (pass == 0) {
        sheet.tiles.push_back(Tile(r.mesh, kModelColor));
        sheet.labels.push_back(r.name);
      } else {
        sheet.tiles.push_back(RenderSpheresThumbnail(model.Spheres(model.TrainingLatent(i))));
        sheet.labels.push_back("g_c spheres");
      }
    }
  }
  if (!sheet.tiles.empty()) {
    WriteImageAtomically(options.output_dir / "spheres.png", MakeContactSheet(sheet.tiles, sheet.labels, n_spheres));
  }
}

}  // namespace

ShapeReport RunShapeReport(const ShapeReportOptions& options) {
  options.Check();
  const ShapeModel model = ShapeModel::Load(options.model_dir);
  ShapeReport report;
  report.category = model.category();
  const std::string synset(Info(model.category()).shapenet_synset);
  const LatentCode mean = model.LatentMean();
  const TriangleMesh mean_mesh = ExtractLatentMesh(model, mean, options.eval.mesh).mesh;

  report.training = EvaluateTraining(model, options, synset);
  if (!options.held_out_dir.empty()) EvaluateHeldOut(model, options, synset, mean, mean_mesh, report);
  if (!options.real_data_dir.empty() && fs::exists(options.real_data_dir)) {
    report.real = EvaluateReal(model, options);
  } else if (!options.real_data_dir.empty()) {
    report.skipped.push_back(options.real_data_dir.string() + " not found: real objects skipped");
  }
  // Sphere consistency over training latents.
  std::vector<LatentCode> latents;
  const int n = std::min<int>(options.num_consistency, static_cast<int>(model.training_shape_ids().size()));
  for (int i = 0; i < n; ++i) latents.push_back(model.TrainingLatent(i));
  if (latents.size() >= 2) report.consistency = MeasureSphereConsistency(model, latents);

  WriteReportJson(model, options, report);
  WriteShapeSheet(model, options, synset, mean_mesh, report);
  WriteSpheresSheet(model, options, report);
  return report;
}

}  // namespace gcasp
