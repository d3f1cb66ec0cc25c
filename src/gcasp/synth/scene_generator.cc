#include "gcasp/synth/scene_generator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gcasp/core/file_lock.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/progress.h"
#include "gcasp/io/nocs_dataset.h"
#include "gcasp/mesh/mesh_io.h"
#include "gcasp/synth/shape_library.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

constexpr double kDegrees = M_PI / 180.0;
constexpr double kMillimetresPerMetre = 1000.0;
// Ray-caster ids of the background surfaces (not instances).
constexpr int kTableId = 1000, kFloorId = 1001, kWallId = 1002;

// ------------------------------------------------------------- meshes

// A surface of revolution / parametric grid: (u, v) in [0,1]^2 -> point.
TriangleMesh GridMesh(int nu, int nv, const std::function<Eigen::Vector3d(double, double)>& f) {
  TriangleMesh m;
  m.vertices.resize(3, (nu + 1) * (nv + 1));
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      m.vertices.col(j * (nu + 1) + i) = f(static_cast<double>(i) / nu, static_cast<double>(j) / nv);
  m.faces.resize(3, 2 * nu * nv);
  int k = 0;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
      m.faces.col(k++) << a, b, d;
      m.faces.col(k++) << a, d, c;
    }
  return m;
}

TriangleMesh SphereMesh(double radius) {
  return GridMesh(32, 16, [&](double u, double v) {
    const double phi = 2 * M_PI * u, theta = M_PI * v;
    return Eigen::Vector3d(radius * std::sin(theta) * std::cos(phi), radius * std::cos(theta),
                           radius * std::sin(theta) * std::sin(phi));
  });
}

TriangleMesh TorusMesh(double major, double minor) {
  return GridMesh(32, 16, [&](double u, double v) {
    const double phi = 2 * M_PI * u, theta = 2 * M_PI * v;
    return Eigen::Vector3d((major + minor * std::cos(theta)) * std::cos(phi), minor * std::sin(theta),
                           (major + minor * std::cos(theta)) * std::sin(phi));
  });
}

TriangleMesh CylinderMesh(double radius, double height) {
  // Side, plus caps as degenerate rings to the axis.
  return GridMesh(32, 4, [&](double u, double v) {
    const double phi = 2 * M_PI * u;
    double r = radius, y;
    if (v < 0.25)
      r = radius * v / 0.25, y = 0.0;
    else if (v > 0.75)
      r = radius * (1.0 - v) / 0.25, y = height;
    else
      y = height * (v - 0.25) / 0.5;
    return Eigen::Vector3d(r * std::cos(phi), y - 0.5 * height, r * std::sin(phi));
  });
}

// ------------------------------------------------------------- helpers
// Draws that feed one call are separate statements below: C++ leaves the
// order of a call's arguments unspecified, so a frame would depend on the
// compiler. They run last argument first, the order GCC chose when they were
// arguments, so that datasets written before stay the same.
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
int UniformInt(std::mt19937_64& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
// Three uniform draws in [lo, hi) as a vector, z drawn first (see above).
Eigen::Vector3d UniformVector(std::mt19937_64& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const double z = Uniform(rng, lo.z(), hi.z());
  const double y = Uniform(rng, lo.y(), hi.y());
  const double x = Uniform(rng, lo.x(), hi.x());
  return {x, y, z};
}

Eigen::Vector3d CategoryColor(Category category, std::mt19937_64& rng) {
  // Plausible palettes: glass greens/browns, ceramics, metals, plastics.
  static const std::vector<Eigen::Vector3d> bottle = {{0.15, 0.35, 0.15}, {0.35, 0.2, 0.08}, {0.75, 0.85, 0.9},
                                                      {0.9, 0.9, 0.85},   {0.8, 0.2, 0.15},  {0.2, 0.35, 0.7}};
  static const std::vector<Eigen::Vector3d> bowl = {
      {0.92, 0.9, 0.85}, {0.2, 0.35, 0.6}, {0.55, 0.35, 0.25}, {0.85, 0.75, 0.55}, {0.3, 0.3, 0.32}};
  static const std::vector<Eigen::Vector3d> camera = {{0.08, 0.08, 0.09}, {0.15, 0.15, 0.16}, {0.65, 0.65, 0.68}};
  static const std::vector<Eigen::Vector3d> can = {
      {0.8, 0.1, 0.1}, {0.85, 0.8, 0.2}, {0.7, 0.72, 0.75}, {0.1, 0.3, 0.7}, {0.15, 0.55, 0.25}};
  static const std::vector<Eigen::Vector3d> laptop = {{0.7, 0.72, 0.75}, {0.2, 0.2, 0.22}, {0.1, 0.1, 0.12}};
  static const std::vector<Eigen::Vector3d> mug = {{0.95, 0.95, 0.93}, {0.1, 0.3, 0.6},  {0.7, 0.15, 0.15},
                                                   {0.2, 0.5, 0.3},    {0.9, 0.75, 0.3}, {0.15, 0.15, 0.15}};
  const std::vector<Eigen::Vector3d>* palette = &bottle;
  switch (category) {
    case Category::kBottle:
      palette = &bottle;
      break;
    case Category::kBowl:
      palette = &bowl;
      break;
    case Category::kCamera:
      palette = &camera;
      break;
    case Category::kCan:
      palette = &can;
      break;
    case Category::kLaptop:
      palette = &laptop;
      break;
    case Category::kMug:
      palette = &mug;
      break;
  }
  const Eigen::Vector3d base = (*palette)[UniformInt(rng, 0, static_cast<int>(palette->size()) - 1)];
  return (base + UniformVector(rng, Eigen::Vector3d::Constant(-0.05), Eigen::Vector3d::Constant(0.05)))
      .cwiseMax(0.02)
      .cwiseMin(1.0);
}

struct Placed {
  int instance_id;
  bool distractor;
  Category category;
  const PooledShape* pooled;  // null for distractors
  std::shared_ptr<const RayCastShape> shape;
  Sim3d world_from_object;
  Eigen::Vector3d color;
  Eigen::Vector3d label_color;
  double label_low, label_high;  // NOCS y band of a label (bottles, cans)
};

}  // namespace

void SensorModelOptions::Check() const {
  if (noise_base_m < 0 || noise_quadratic < 0)
    throw std::invalid_argument("SensorModelOptions noise terms must be >= 0");
  if (!(grazing_end_deg > grazing_start_deg))
    throw std::invalid_argument("SensorModelOptions.grazing_end_deg must exceed grazing_start_deg");
  if (edge_dropout < 0 || edge_dropout > 1)
    throw std::invalid_argument("SensorModelOptions.edge_dropout must be in [0, 1]");
  if (max_holes < 0) throw std::invalid_argument("SensorModelOptions.max_holes must be >= 0");
  if (!(max_depth_m > min_depth_m))
    throw std::invalid_argument("SensorModelOptions.max_depth_m must exceed min_depth_m");
}

void MaskNoiseOptions::Check() const {
  if (max_dilation_px < 0) throw std::invalid_argument("MaskNoiseOptions.max_dilation_px must be >= 0");
  if (max_box_crop_px < 0) throw std::invalid_argument("MaskNoiseOptions.max_box_crop_px must be >= 0");
  if (box_probability < 0 || box_probability > 1)
    throw std::invalid_argument("MaskNoiseOptions.box_probability must be in [0, 1]");
}

void CameraArcOptions::Check() const {
  if (!(step_deg > 0)) throw std::invalid_argument("CameraArcOptions.step_deg must be > 0");
  if (!(elevation_step_deg >= 0)) throw std::invalid_argument("CameraArcOptions.elevation_step_deg must be >= 0");
  if (!(distance_step_m >= 0)) throw std::invalid_argument("CameraArcOptions.distance_step_m must be >= 0");
  if (!(roll_jitter_deg >= 0)) throw std::invalid_argument("CameraArcOptions.roll_jitter_deg must be >= 0");
  if (!(target_jitter_m >= 0)) throw std::invalid_argument("CameraArcOptions.target_jitter_m must be >= 0");
}

void SceneOptions::Check() const {
  if (min_objects < 1) throw std::invalid_argument("SceneOptions.min_objects must be >= 1");
  if (max_objects < min_objects) throw std::invalid_argument("SceneOptions.max_objects must be >= min_objects");
  if (max_distractors < 0) throw std::invalid_argument("SceneOptions.max_distractors must be >= 0");
  if (!(touching_probability >= 0 && touching_probability <= 1)) {
    throw std::invalid_argument("SceneOptions.touching_probability must be in [0, 1]");
  }
  if (!(min_camera_distance_m > 0 && max_camera_distance_m >= min_camera_distance_m)) {
    throw std::invalid_argument("SceneOptions camera distances must satisfy 0 < min <= max");
  }
  if (!(min_elevation_deg > 0 && max_elevation_deg < 90 && max_elevation_deg >= min_elevation_deg)) {
    throw std::invalid_argument("SceneOptions elevations must satisfy 0 < min <= max < 90");
  }
  sensor.Check();
  mask.Check();
  arc.Check();
}

void SceneDatasetOptions::Check() const {
  if (output_dir.empty()) throw std::invalid_argument("SceneDatasetOptions.output_dir is empty");
  if (split.empty() || split.find('/') != std::string::npos)
    throw std::invalid_argument("SceneDatasetOptions.split must be a plain name");
  if (count < 1) throw std::invalid_argument("SceneDatasetOptions.count must be >= 1");
  if (frames_per_scene < 1) throw std::invalid_argument("SceneDatasetOptions.frames_per_scene must be >= 1");
  scene.Check();
}

void ShapePool::MakeDistractors() {
  distractors_.push_back(std::make_shared<RayCastShape>(BoxMesh({1.0, 1.0, 1.0})));
  distractors_.push_back(std::make_shared<RayCastShape>(SphereMesh(0.5)));
  distractors_.push_back(std::make_shared<RayCastShape>(CylinderMesh(0.5, 1.0)));
  distractors_.push_back(std::make_shared<RayCastShape>(TorusMesh(0.35, 0.15)));
  // Household things: meshes of diagonal 1 to 1.4 and the range of their scale (metres per mesh unit).
  const auto add = [&](TriangleMesh mesh, double low, double high) {
    household_.push_back({std::make_shared<RayCastShape>(std::move(mesh)), low, high});
  };
  add(BoxMesh(Eigen::Vector3d(0.6, 0.12, 0.79).normalized()), 0.2, 0.38);    // book, lying
  add(BoxMesh(Eigen::Vector3d(0.6, 0.79, 0.12).normalized()), 0.2, 0.34);    // book, standing
  add(BoxMesh(Eigen::Vector3d(0.45, 0.05, 0.89).normalized()), 0.14, 0.19);  // phone
  add(CylinderMesh(0.03, 1.0), 0.12, 0.18);                                  // pen, lying below
  add(BoxMesh(Eigen::Vector3d(0.45, 0.85, 0.28).normalized()), 0.2, 0.4);    // tall box
  add(CylinderMesh(0.49, 0.08), 0.12, 0.3);                                  // plate, coaster
  add(BoxMesh(Eigen::Vector3d(0.7, 0.4, 0.6).normalized()), 0.08, 0.25);     // small box
  TriangleMesh lamp = CylinderMesh(0.25, 0.5);                               // two primitives
  lamp.Append(SphereMesh(0.3).Transformed(Sim3d(1.0, Eigen::Matrix3d::Identity(), {0, 0.45, 0})));
  add(std::move(lamp), 0.08, 0.25);
  TriangleMesh block = BoxMesh({0.6, 0.3, 0.6});
  block.Append(CylinderMesh(0.15, 0.5).Transformed(Sim3d(1.0, Eigen::Matrix3d::Identity(), {0.1, 0.3, 0})));
  add(std::move(block), 0.08, 0.25);
}

ShapePool ShapePool::Generate(int per_category, uint64_t first_seed, const ShapeMeshOptions& mesh) {
  if (per_category < 1) throw std::invalid_argument("ShapePool::Generate: per_category must be >= 1");
  ShapePool pool;
  Progress progress("shape pool", static_cast<size_t>(per_category) * kNumCategories);
  for (const CategoryInfo& info : AllCategories()) {
    std::vector<PooledShape> shapes(per_category);
#pragma omp parallel for schedule(dynamic, 1)
    for (int i = 0; i < per_category; ++i) {
      const ProceduralShape shape = GenerateShape(info.category, first_seed + i);
      const CanonicalShape canonical = MeshShape(shape, mesh);
      PooledShape& p = shapes[i];
      p.category = info.category;
      p.variant = shape.variant;
      p.model_id = ShapeModelId(info.category, shape.variant, first_seed + i);
      p.metric_diagonal_m = canonical.normalization.box_diagonal;
      p.nocs_size = canonical.normalization.nocs_size;
      p.shape = std::make_shared<RayCastShape>(canonical.mesh);
#pragma omp critical
      progress.Advance(1, p.model_id);
    }
    pool.shapes_[info.id - 1] = std::move(shapes);
  }
  pool.MakeDistractors();
  return pool;
}

ShapePool ShapePool::Load(const fs::path& library_dir) {
  ShapePool pool;
  for (const CategoryInfo& info : AllCategories()) {
    const fs::path dir = library_dir / std::string(info.shapenet_synset);
    if (!fs::is_directory(dir)) continue;
    std::vector<fs::path> models;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (fs::exists(entry.path() / "model.obj") && fs::exists(entry.path() / "params.json"))
        models.push_back(entry.path());
    }
    std::sort(models.begin(), models.end());
    for (const fs::path& model : models) {
      const auto params = ReadJsonFile(model / "params.json");
      PooledShape p;
      p.category = info.category;
      p.model_id = model.filename().string();
      p.variant = params.value("variant", "");
      p.metric_diagonal_m = params.at("metric_diagonal_m").get<double>();
      const auto& size = params.at("nocs_size");
      p.nocs_size = Eigen::Vector3d(size[0].get<double>(), size[1].get<double>(), size[2].get<double>());
      p.shape = std::make_shared<RayCastShape>(ReadMesh(model / "model.obj"));
      pool.shapes_[info.id - 1].push_back(std::move(p));
    }
  }
  for (const CategoryInfo& info : AllCategories()) {
    if (pool.shapes_[info.id - 1].empty()) {
      throw std::runtime_error(library_dir.string() + ": no " + std::string(info.name) + " shapes (" +
                               std::string(info.shapenet_synset) + "/*/model.obj + params.json)");
    }
  }
  pool.MakeDistractors();
  return pool;
}

std::string SceneFrameName(const Intrinsics& intrinsics, const std::string& split, int scene, int frame) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s/%s/%05d/%04d", intrinsics == NocsRealIntrinsics() ? "Real" : "CAMERA",
                split.c_str(), scene, frame);
  return name;
}

namespace {

std::mt19937_64 FrameRng(uint64_t seed, int index) {
  return std::mt19937_64(seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(index) * 0xBF58476D1CE4E5B9ull + 1);
}

// Which camera a scene folder has (all its frames share it, as in NOCS).
Intrinsics SceneIntrinsics(const SceneOptions& options, uint64_t seed, int scene) {
  std::mt19937_64 rng(seed * 0xD6E8FEB86659FD93ull + static_cast<uint64_t>(scene) + 7);
  return Uniform(rng, 0, 1) < options.real_intrinsics_probability ? NocsRealIntrinsics() : NocsCameraIntrinsics();
}

// sin for procedural textures: range reduction to [-pi/2, pi/2] and an odd
// 7th-order polynomial (error < 2e-4): cheaper per pixel than std::sin.
double TextureSin(double x) {
  constexpr double kPi = std::numbers::pi;
  double t = x - 2.0 * kPi * std::nearbyint(x / (2.0 * kPi));  // [-pi, pi]
  if (t > 0.5 * kPi) t = kPi - t;
  if (t < -0.5 * kPi) t = -kPi - t;
  const double t2 = t * t;
  return t * (1.0 + t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0 - t2 / 5040.0)));
}

// ------------------------------------------------------------- frame stages
// GenerateSceneFrame's stages, in the order they draw from the frame's
// stream: each takes `rng` and makes its draws in the order they always had,
// so that a seed's frames stay the same.

// The room's table (top at y = 0), added with the floor and a wall.
struct Table {
  double half_x, half_z;
};

Table AddRoom(std::mt19937_64& rng, RayCaster& caster) {
  const double table_half_x = Uniform(rng, 0.4, 0.8), table_half_z = Uniform(rng, 0.35, 0.6);
  caster.AddMesh(BoxMesh({2 * table_half_x, 0.03, 2 * table_half_z})
                     .Transformed(Sim3d(1.0, Eigen::Matrix3d::Identity(), {0, -0.015, 0})),
                 kTableId);
  caster.AddMesh(BoxMesh({12.0, 0.02, 12.0}).Transformed(Sim3d(1.0, Eigen::Matrix3d::Identity(), {0, -0.76, 0})),
                 kFloorId);
  const double wall_angle = Uniform(rng, 0, 2 * M_PI), wall_distance = Uniform(rng, 1.2, 3.0);
  caster.AddMesh(BoxMesh({12.0, 6.0, 0.02})
                     .Transformed(Sim3d(1.0, Eigen::Matrix3d(Eigen::AngleAxisd(wall_angle, Eigen::Vector3d::UnitY())),
                                        Eigen::Vector3d(wall_distance * std::sin(wall_angle), 1.0,
                                                        wall_distance * std::cos(wall_angle)))),
                 kWallId);
  return {table_half_x, table_half_z};
}

// Object k's shape, metric scale and colours: a category shape from the
// pool or (`distractor`) a primitive. False when the drawn category has no
// shapes in the pool.
bool DrawObject(const ShapePool& pool, const SceneOptions& options, bool distractor, std::mt19937_64& rng, Placed& p,
                double& scale) {
  if (!distractor) {
    p.category = static_cast<Category>(UniformInt(rng, 1, kNumCategories));
    const std::vector<PooledShape>& shapes = pool.Of(p.category);
    if (shapes.empty()) return false;
    p.pooled = &shapes[UniformInt(rng, 0, static_cast<int>(shapes.size()) - 1)];
    p.shape = p.pooled->shape;
    scale = p.pooled->metric_diagonal_m * Uniform(rng, 1.0 - options.size_jitter, 1.0 + options.size_jitter);
    p.color = CategoryColor(p.category, rng);
    p.label_color = UniformVector(rng, Eigen::Vector3d::Constant(0.1), Eigen::Vector3d::Constant(1.0));
    const double centre = Uniform(rng, -0.2, 0.1), half = Uniform(rng, 0.05, 0.2);
    p.label_low = centre - half;
    p.label_high = p.category == Category::kBottle || p.category == Category::kCan ? centre + half : centre - half;
  } else if (options.household_distractors && Uniform(rng, 0, 1) < 0.7) {
    const auto& household = pool.household();
    const ShapePool::Household& h = household[UniformInt(rng, 0, static_cast<int>(household.size()) - 1)];
    p.shape = h.shape;
    scale = Uniform(rng, h.min_scale_m, h.max_scale_m);
    p.color = UniformVector(rng, Eigen::Vector3d::Constant(0.05), Eigen::Vector3d::Constant(1.0));
    p.label_low = p.label_high = 0;
  } else {
    const auto& distractors = pool.distractors();
    p.shape = distractors[UniformInt(rng, 0, static_cast<int>(distractors.size()) - 1)];
    scale = Uniform(rng, 0.05, 0.2);
    p.color = UniformVector(rng, Eigen::Vector3d::Constant(0.05), Eigen::Vector3d::Constant(1.0));
    p.label_low = p.label_high = 0;
  }
  return true;
}

// Orientation: upright with a random yaw, or tilted, or lying.
Eigen::Matrix3d DrawOrientation(const SceneOptions& options, std::mt19937_64& rng) {
  Eigen::Matrix3d rotation = Eigen::AngleAxisd(Uniform(rng, 0, 2 * M_PI), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const double pose_draw = Uniform(rng, 0, 1);
  if (pose_draw < options.lying_probability) {
    const Eigen::Vector3d axis = Uniform(rng, 0, 1) < 0.5 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    rotation = rotation * Eigen::AngleAxisd(M_PI / 2, axis).toRotationMatrix();
  } else if (pose_draw < options.lying_probability + options.tilted_probability) {
    const double a = Uniform(rng, 0, 2 * M_PI);
    rotation =
        rotation * Eigen::AngleAxisd(Uniform(rng, 10, 35) * kDegrees, Eigen::Vector3d(std::cos(a), 0, std::sin(a)))
                       .toRotationMatrix();
  }
  return rotation;
}

// Rests `p` (its mesh scaled by `scale`, turned by `rotation`) on the table
// where its footprint overlaps none of `footprints`, trying 60 spots; adds
// its footprint. False when no spot was free.
bool RestOnTable(const Table& table, double scale, const Eigen::Matrix3d& rotation, bool touching, std::mt19937_64& rng,
                 std::vector<std::pair<Eigen::Vector2d, double>>& footprints, Placed& p) {
  const TriangleMesh* mesh = &p.shape->mesh();
  // Resting height and footprint without rotating every vertex: with
  // d = R^T y, a vertex's height is v.d and its squared horizontal
  // distance from the axis |v|^2 - (v.d)^2.
  const Eigen::Vector3d up_in_object = rotation.transpose() * Eigen::Vector3d::UnitY();
  const Eigen::RowVectorXd heights = up_in_object.transpose() * mesh->vertices;
  const double lowest = scale * heights.minCoeff();
  const double radius =
      scale * std::sqrt(std::max(0.0, (mesh->vertices.colwise().squaredNorm() - heights.cwiseAbs2()).maxCoeff()));
  bool ok = false;
  Eigen::Vector2d xz;
  for (int attempt = 0; attempt < 60 && !ok; ++attempt) {
    if (touching && !footprints.empty()) {
      // Beside a placed object, its footprint 0-5 mm from that one's.
      const auto& [c, r] = footprints[UniformInt(rng, 0, static_cast<int>(footprints.size()) - 1)];
      const double angle = Uniform(rng, 0, 2 * M_PI), gap = Uniform(rng, 0.0, 0.005);
      xz = c + (r + radius + gap) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      ok = radius < std::min(table.half_x, table.half_z) && std::abs(xz.x()) < table.half_x - radius &&
           std::abs(xz.y()) < table.half_z - radius;
      for (const auto& [c2, r2] : footprints) ok = ok && (c2 - xz).norm() > r2 + radius - 1e-9;
      continue;
    }
    const double z = Uniform(rng, -0.75, 0.75) * (table.half_z - radius);  // z first (see Uniform)
    xz = Eigen::Vector2d(Uniform(rng, -0.75, 0.75) * (table.half_x - radius), z);
    ok = radius < std::min(table.half_x, table.half_z);
    for (const auto& [c, r] : footprints) ok = ok && (c - xz).norm() > r + radius + 0.01;
  }
  if (!ok) return false;
  footprints.push_back({xz, radius});
  p.world_from_object = Sim3d(scale, rotation, Eigen::Vector3d(xz.x(), -lowest, xz.y()));
  return true;
}

// Objects: category shapes, then distractors, placed without overlap.
// Instance ids are 1 + the draw index, with gaps where placement failed.
std::vector<Placed> PlaceObjects(const ShapePool& pool, const SceneOptions& options, const Table& table,
                                 std::mt19937_64& rng) {
  const int num_objects = UniformInt(rng, options.min_objects, options.max_objects);
  const int num_distractors = UniformInt(rng, 0, options.max_distractors);
  std::vector<Placed> placed;
  std::vector<std::pair<Eigen::Vector2d, double>> footprints;
  for (int k = 0; k < num_objects + num_distractors; ++k) {
    const bool distractor = k >= num_objects;
    Placed p{};
    p.instance_id = k + 1;
    p.distractor = distractor;
    double scale;
    if (!DrawObject(pool, options, distractor, rng, p, scale)) continue;
    const Eigen::Matrix3d rotation = DrawOrientation(options, rng);
    // Drawn only when asked for, so that a seed's frames without it stay the same.
    const bool touching = options.touching_probability > 0 && Uniform(rng, 0, 1) < options.touching_probability;
    if (RestOnTable(table, scale, rotation, touching, rng, footprints, p)) placed.push_back(p);
  }
  return placed;
}

// Category objects with more than 200 pixels in `ids`.
int CountVisibleObjects(const cv::Mat& ids, const std::vector<Placed>& placed) {
  // Pixels per id in one pass over the id image.
  std::vector<int> pixels;
  for (int v = 0; v < ids.rows; ++v) {
    const int32_t* row = ids.ptr<int32_t>(v);
    for (int u = 0; u < ids.cols; ++u) {
      if (row[u] < 0) continue;
      if (row[u] >= static_cast<int>(pixels.size())) pixels.resize(row[u] + 1, 0);
      ++pixels[row[u]];
    }
  }
  int visible = 0;
  for (const Placed& p : placed) {
    visible += !p.distractor && p.instance_id < static_cast<int>(pixels.size()) && pixels[p.instance_id] > 200;
  }
  return visible;
}

// Where a camera stands: at `distance` from `target`, `elevation` above
// the table's plane and `azimuth` about its normal (radians), rolled about
// its view axis by `roll`.
struct CameraPose {
  double distance, elevation, azimuth, roll;
  Eigen::Vector3d target;

  Sim3d CameraFromWorld() const {
    const Eigen::Vector3d eye =
        target + distance * Eigen::Vector3d(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                            std::cos(elevation) * std::cos(azimuth));
    const Sim3d rolled(1.0, Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ())),
                       Eigen::Vector3d::Zero());
    return rolled * CameraLookAt(eye, target);
  }
};

// The centre of the placed objects' origins.
Eigen::Vector3d Centroid(const std::vector<Placed>& placed) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Placed& p : placed) centroid += p.world_from_object.translation;
  return centroid / static_cast<double>(placed.size());
}

// Camera: look at the objects from a random direction, with a small roll;
// retry (8 times at most) until some category object is visible. Sets
// `pose`; returns its render.
DepthImages PlaceCamera(const RayCaster& caster, const std::vector<Placed>& placed, const SceneOptions& options,
                        const Intrinsics& intrinsics, const Eigen::Matrix3Xd& unit_rays, std::mt19937_64& rng,
                        CameraPose& pose) {
  const Eigen::Vector3d centroid = Centroid(placed);
  DepthImages images;
  for (int attempt = 0; attempt < 8; ++attempt) {
    pose.distance = Uniform(rng, options.min_camera_distance_m, options.max_camera_distance_m);
    pose.elevation = Uniform(rng, options.min_elevation_deg, options.max_elevation_deg) * kDegrees;
    pose.azimuth = Uniform(rng, 0, 2 * M_PI);
    pose.target = centroid + UniformVector(rng, {-0.05, 0.0, -0.05}, {0.05, 0.06, 0.05});
    pose.roll = Uniform(rng, -5, 5) * kDegrees;
    images = caster.Render(intrinsics, pose.CameraFromWorld(), unit_rays);
    if (CountVisibleObjects(images.ids, placed) > 0) break;
  }
  return images;
}

// A sequence's camera path: its first pose and the steps per frame.
struct CameraArc {
  CameraPose first;
  double azimuth_step, elevation_step, distance_step;
};

CameraArc DrawArc(const CameraPose& first, const CameraArcOptions& arc, std::mt19937_64& rng) {
  const double turn = Uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
  const double azimuth_step = turn * Uniform(rng, 0.5, 1.0) * arc.step_deg * kDegrees;
  const double elevation_step = Uniform(rng, -1, 1) * arc.elevation_step_deg * kDegrees;
  const double distance_step = Uniform(rng, -1, 1) * arc.distance_step_m;
  return {first, azimuth_step, elevation_step, distance_step};
}

// Frame `frame`'s pose on the arc, with the hand's shake drawn from `rng`.
CameraPose ArcPose(const CameraArc& arc, const SceneOptions& options, int frame, std::mt19937_64& rng) {
  CameraPose pose = arc.first;
  pose.azimuth += frame * arc.azimuth_step;
  pose.elevation = std::clamp(pose.elevation + frame * arc.elevation_step, options.min_elevation_deg * kDegrees,
                              options.max_elevation_deg * kDegrees);
  pose.distance = std::clamp(pose.distance + frame * arc.distance_step, options.min_camera_distance_m,
                             options.max_camera_distance_m);
  const CameraArcOptions& a = options.arc;
  pose.roll += Uniform(rng, -a.roll_jitter_deg, a.roll_jitter_deg) * kDegrees;
  pose.target +=
      UniformVector(rng, Eigen::Vector3d::Constant(-a.target_jitter_m), Eigen::Vector3d::Constant(a.target_jitter_m));
  return pose;
}

// The placed objects by instance id (null in the gaps), with their
// object_from_world transforms.
struct ObjectsById {
  std::vector<const Placed*> placed;
  std::vector<Sim3d> object_from_world;
  int max_id = 0;
};

ObjectsById IndexById(const std::vector<Placed>& placed) {
  ObjectsById index;
  for (const Placed& p : placed) index.max_id = std::max(index.max_id, p.instance_id);
  index.placed.assign(index.max_id + 1, nullptr);
  for (const Placed& p : placed) index.placed[p.instance_id] = &p;
  index.object_from_world.resize(index.max_id + 1);
  for (const Placed& p : placed) index.object_from_world[p.instance_id] = p.world_from_object.Inverse();
  return index;
}

// The light and the background's colours.
struct Lighting {
  Eigen::Vector3d light_in_world, light_in_camera;
  double ambient, exposure;
  Eigen::Vector3d table_color, floor_color, wall_color;
  double grain;  // the table texture's frequency
};

Lighting DrawLighting(const Sim3d& camera_from_world, std::mt19937_64& rng) {
  Lighting l;
  const double light_z = Uniform(rng, -0.6, 0.6);  // z first (see Uniform)
  l.light_in_world = Eigen::Vector3d(Uniform(rng, -0.6, 0.6), 1.0, light_z).normalized();
  l.light_in_camera = camera_from_world.RotationMatrix() * l.light_in_world;
  l.ambient = Uniform(rng, 0.25, 0.45), l.exposure = Uniform(rng, 0.85, 1.15);
  l.table_color = UniformVector(rng, {0.35, 0.3, 0.25}, {0.85, 0.7, 0.6});
  l.floor_color = UniformVector(rng, {0.2, 0.2, 0.2}, {0.5, 0.45, 0.4});
  l.wall_color = UniformVector(rng, {0.6, 0.6, 0.6}, {0.95, 0.95, 0.9});
  l.grain = Uniform(rng, 20, 60);
  return l;
}

// One visible pixel's colour: `albedo` lit by the light (Lambert and a
// Blinn-Phong highlight of weight `specular`), seen along `view`.
Eigen::Vector3d ShadePixel(const Lighting& l, const Eigen::Vector3d& albedo, double specular,
                           const Eigen::Vector3d& normal, const Eigen::Vector3d& view) {
  const double diffuse = std::max(0.0, normal.dot(l.light_in_camera));
  const Eigen::Vector3d half = (l.light_in_camera + view).normalized();
  // Blinn-Phong highlight, exponent 32 by repeated squaring (pow is costly here).
  double h1 = std::max(0.0, normal.dot(half));
  h1 *= h1, h1 *= h1, h1 *= h1, h1 *= h1, h1 *= h1;
  const double highlight = specular * h1;
  return l.exposure * (albedo * (l.ambient + (1.0 - l.ambient) * diffuse) + Eigen::Vector3d::Constant(highlight));
}

// Shading: the linear colour image (CV_32FC3, not yet blurred or noisy);
// fills the exact instance ids and the objects' NOCS coordinates of `out`.
cv::Mat ShadeImage(const DepthImages& images, const ObjectsById& objects, const Lighting& l,
                   const Eigen::Matrix3Xd& unit_rays, SyntheticFrame& out) {
  const int w = out.frame.instance_ids.cols, h = out.frame.instance_ids.rows;
  cv::Mat color(h, w, CV_32FC3, cv::Scalar::all(0));
  for (int v = 0; v < h; ++v) {
    const int32_t* ids_row = images.ids.ptr<int32_t>(v);
    const cv::Vec3f* points_row = images.points_in_world.ptr<cv::Vec3f>(v);
    const cv::Vec3f* normals_row = images.normals_in_camera.ptr<cv::Vec3f>(v);
    int32_t* instance_row = out.frame.instance_ids.ptr<int32_t>(v);
    cv::Vec3f* coord_row = out.nocs_coord.ptr<cv::Vec3f>(v);
    cv::Vec3f* color_row = color.ptr<cv::Vec3f>(v);
    for (int u = 0; u < w; ++u) {
      const int id = ids_row[u];
      if (id < 0) continue;
      const cv::Vec3f pw = points_row[u];
      const Eigen::Vector3d p_world(pw[0], pw[1], pw[2]);
      const cv::Vec3f nc = normals_row[u];
      Eigen::Vector3d normal(nc[0], nc[1], nc[2]);
      const Eigen::Vector3d view = -unit_rays.col(static_cast<Eigen::Index>(v) * w + u);
      if (normal.dot(view) < 0) normal = -normal;  // inner sides (mug, bowl) face the camera
      Eigen::Vector3d albedo;
      double specular = 0.0;
      if (id == kTableId) {
        albedo =
            l.table_color * (0.85 + 0.15 * TextureSin(l.grain * p_world.x() + 3.0 * TextureSin(7.0 * p_world.z())));
      } else if (id == kFloorId) {
        albedo = l.floor_color;
      } else if (id == kWallId) {
        albedo = l.wall_color;
      } else {
        const Placed& p = *objects.placed[id];
        instance_row[u] = id;
        const Eigen::Vector3d in_object = objects.object_from_world[id] * p_world;
        if (!p.distractor) {
          const Eigen::Vector3d c = in_object + Eigen::Vector3d::Constant(0.5);
          coord_row[u] = cv::Vec3f(c.x(), c.y(), c.z());
        }
        albedo = in_object.y() > p.label_low && in_object.y() < p.label_high ? p.label_color : p.color;
        specular = p.distractor ? 0.1 : 0.35;
      }
      const Eigen::Vector3d rgb = ShadePixel(l, albedo, specular, normal, view);
      color_row[u] = cv::Vec3f(rgb.x(), rgb.y(), rgb.z());
    }
  }
  return color;
}

// Camera noise and a slight blur; the 8-bit colour image.
cv::Mat ApplyCameraNoise(cv::Mat color, std::mt19937_64& rng) {
  cv::GaussianBlur(color, color, cv::Size(3, 3), 0.6);
  cv::Mat noise(color.rows, color.cols, CV_32FC3);
  cv::RNG noise_rng(rng());  // local, so frames do not share OpenCV's global stream
  noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.01);
  color += noise;
  cv::Mat color8;
  color.convertTo(color8, CV_8UC3, 255.0);
  return color8;
}

// The chance that the sensor returns no depth at a pixel seen at `cosine`
// (|ray . normal|) for its grazing angle, from 0 at grazing_start_deg to 1
// at grazing_end_deg.
double GrazingDropout(const SensorModelOptions& s, double cos_grazing_start, double cosine) {
  double p_grazing = 0.0;
  if (cosine < cos_grazing_start) {  // acos only where it matters
    const double angle = std::acos(cosine) / kDegrees;
    p_grazing = std::clamp((angle - s.grazing_start_deg) / (s.grazing_end_deg - s.grazing_start_deg), 0.0, 1.0);
  }
  return p_grazing;
}

// The sensor's per-pixel model on the clean depth: dropout at grazing
// angles and depth edges, depth-dependent noise, range limits and
// millimetre quantisation.
cv::Mat ApplyPixelNoise(const cv::Mat& clean, const cv::Mat& normals_in_camera, const Eigen::Matrix3Xd& unit_rays,
                        const SensorModelOptions& s, std::mt19937_64& rng) {
  const int w = clean.cols, h = clean.rows;
  // Per-pixel draws from OpenCV's multiply-with-carry generator, seeded
  // from the frame's stream: its Ziggurat normals cost a fraction of
  // std::normal_distribution's.
  cv::RNG pixel_rng(rng());
  const double cos_grazing_start = std::cos(s.grazing_start_deg * kDegrees);
  cv::Mat noisy = clean.clone();
  for (int v = 0; v < h; ++v) {
    const float* clean_row = clean.ptr<float>(v);
    const float* clean_above = clean.ptr<float>(std::max(v - 1, 0));
    const float* clean_below = clean.ptr<float>(std::min(v + 1, h - 1));
    const cv::Vec3f* normals_row = normals_in_camera.ptr<cv::Vec3f>(v);
    float* noisy_row = noisy.ptr<float>(v);
    for (int u = 0; u < w; ++u) {
      const float z = clean_row[u];
      if (z <= 0.0f) continue;
      const cv::Vec3f nc = normals_row[u];
      const Eigen::Vector3d ray = unit_rays.col(static_cast<Eigen::Index>(v) * w + u);
      const double cosine = std::min(1.0, std::abs(ray.dot(Eigen::Vector3d(nc[0], nc[1], nc[2]))));
      const double p_grazing = GrazingDropout(s, cos_grazing_start, cosine);
      // Depth edge: a 4-neighbour without depth or beyond the jump.
      auto far_from = [&](float zn) { return zn <= 0.0f || std::abs(zn - z) > s.edge_jump_m; };
      const bool edge = (u + 1 < w && far_from(clean_row[u + 1])) || (u > 0 && far_from(clean_row[u - 1])) ||
                        (v + 1 < h && far_from(clean_below[u])) || (v > 0 && far_from(clean_above[u]));
      const double drop = 1.0 - (1.0 - p_grazing) * (1.0 - (edge ? s.edge_dropout : 0.0));
      if (drop > 0.0 && pixel_rng.uniform(0.0, 1.0) < drop) {
        noisy_row[u] = 0.0f;
        continue;
      }
      const double sigma = s.noise_base_m + s.noise_quadratic * (z - s.noise_z0_m) * (z - s.noise_z0_m);
      double noisy_z = z + pixel_rng.gaussian(sigma);
      if (noisy_z < s.min_depth_m || noisy_z > s.max_depth_m) noisy_z = 0.0;
      // Millimetre quantisation, as the uint16 file stores it.
      noisy_row[u] = static_cast<float>(std::round(noisy_z * kMillimetresPerMetre) / kMillimetresPerMetre);
    }
  }
  return noisy;
}

// The depth sensor: the per-pixel model, then elliptical holes.
cv::Mat ApplySensorModel(const cv::Mat& clean, const cv::Mat& normals_in_camera, const Eigen::Matrix3Xd& unit_rays,
                         const SensorModelOptions& s, std::mt19937_64& rng) {
  const int w = clean.cols, h = clean.rows;
  cv::Mat noisy = ApplyPixelNoise(clean, normals_in_camera, unit_rays, s, rng);
  const int holes = UniformInt(rng, 0, s.max_holes);
  for (int k = 0; k < holes; ++k) {
    // Last argument first (see Uniform).
    const int centre_v = UniformInt(rng, 0, h - 1);
    const cv::Point centre(UniformInt(rng, 0, w - 1), centre_v);
    const int axis_v = static_cast<int>(Uniform(rng, s.hole_radius_min_px, s.hole_radius_max_px));
    const cv::Size axes(static_cast<int>(Uniform(rng, s.hole_radius_min_px, s.hole_radius_max_px)), axis_v);
    cv::ellipse(noisy, centre, axes, Uniform(rng, 0, 180), 0, 360, cv::Scalar(0), cv::FILLED);
  }
  return noisy;
}

// Per-instance pixel counts and bounding boxes (indexed by id, up to
// max_id), in one pass over the exact instance ids.
struct InstanceBoxes {
  std::vector<int> pixel_count;
  std::vector<cv::Rect> box;
};

InstanceBoxes MeasureInstances(const cv::Mat& instance_ids, int max_id) {
  const int w = instance_ids.cols, h = instance_ids.rows;
  InstanceBoxes out{std::vector<int>(max_id + 1, 0), std::vector<cv::Rect>(max_id + 1)};
  std::vector<int> u0(max_id + 1, w), v0(max_id + 1, h), u1(max_id + 1, -1), v1(max_id + 1, -1);
  for (int v = 0; v < h; ++v) {
    const int32_t* row = instance_ids.ptr<int32_t>(v);
    for (int u = 0; u < w; ++u) {
      const int id = row[u];
      if (id < 0) continue;
      ++out.pixel_count[id];
      u0[id] = std::min(u0[id], u), u1[id] = std::max(u1[id], u);
      v0[id] = std::min(v0[id], v), v1[id] = std::max(v1[id], v);
    }
  }
  for (int id = 0; id <= max_id; ++id) {
    if (out.pixel_count[id] > 0) out.box[id] = cv::Rect(u0[id], v0[id], u1[id] - u0[id] + 1, v1[id] - v0[id] + 1);
  }
  return out;
}

// Imperfect masks, as a detector might give them: per visible object its
// box cut in on each side, or its exact mask dilated. Only the instances'
// boxes are worked on.
cv::Mat MakeImperfectMasks(const cv::Mat& instance_ids, const std::vector<Placed>& placed, const InstanceBoxes& boxes,
                           const MaskNoiseOptions& mask, std::mt19937_64& rng) {
  const cv::Rect image_rect(0, 0, instance_ids.cols, instance_ids.rows);
  cv::Mat imperfect(instance_ids.rows, instance_ids.cols, CV_32S, cv::Scalar(kNoInstance));
  for (const Placed& p : placed) {
    if (boxes.pixel_count[p.instance_id] == 0) continue;
    const cv::Rect box = boxes.box[p.instance_id];
    if (Uniform(rng, 0, 1) < mask.box_probability) {
      // The box, cut in on each side as a detector's box might be.
      const int l = UniformInt(rng, 0, mask.max_box_crop_px), r = UniformInt(rng, 0, mask.max_box_crop_px);
      const int t = UniformInt(rng, 0, mask.max_box_crop_px), b = UniformInt(rng, 0, mask.max_box_crop_px);
      const cv::Rect cut(box.x + l, box.y + t, std::max(1, box.width - l - r), std::max(1, box.height - t - b));
      imperfect(cut & image_rect).setTo(p.instance_id);
    } else {
      const int radius = UniformInt(rng, 0, mask.max_dilation_px);
      const cv::Rect roi =
          cv::Rect(box.x - radius, box.y - radius, box.width + 2 * radius, box.height + 2 * radius) & image_rect;
      const cv::Mat exact = instance_ids(roi) == p.instance_id;
      cv::Mat dilated = exact;
      if (radius > 0) {
        cv::dilate(exact, dilated,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)));
      }
      cv::Mat target = imperfect(roi);
      target.setTo(p.instance_id, dilated);
    }
  }
  return imperfect;
}

// Whether a mug's handle is visible: at least 20 pixels of it, the handle
// being what lies beyond the round body at +x (NOCS frame).
bool MugHandleVisible(const Placed& p, const cv::Rect& box, const cv::Mat& instance_ids, const cv::Mat& nocs_coord) {
  const double body_radius = 0.5 * p.pooled->nocs_size.z();
  const double body_right = -0.5 * p.pooled->nocs_size.x() + 2.0 * body_radius;
  int handle_pixels = 0;
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u)
      if (instance_ids.at<int32_t>(v, u) == p.instance_id &&
          nocs_coord.at<cv::Vec3f>(v, u)[0] - 0.5 > body_right + 0.01)
        ++handle_pixels;
  return handle_pixels >= 20;
}

// Ground truth of the visible category objects (and the ids of the visible
// distractors), then the frame's instances: every visible object with a
// category.
void AddGroundTruth(const std::vector<Placed>& placed, const InstanceBoxes& boxes, SyntheticFrame& out) {
  for (const Placed& p : placed) {
    if (boxes.pixel_count[p.instance_id] == 0) continue;
    if (p.distractor) {
      out.distractor_ids.push_back(p.instance_id);
      continue;
    }
    ObjectPose gt;
    gt.instance_id = p.instance_id;
    gt.category = p.category;
    gt.camera_from_object = out.camera_from_world * p.world_from_object;
    gt.nocs_size = p.pooled->nocs_size;
    gt.model = std::string(Info(p.category).shapenet_synset) + "/" + p.pooled->model_id;
    if (p.category == Category::kMug) {
      gt.handle_visible = MugHandleVisible(p, boxes.box[p.instance_id], out.frame.instance_ids, out.nocs_coord);
    }
    out.ground_truth.push_back(gt);
    out.variants.push_back(p.pooled->variant);
  }
  for (const ObjectPose& gt : out.ground_truth) out.frame.instances.push_back({gt.instance_id, gt.category, gt.model});
}

}  // namespace

namespace {

// A scene's room and objects, placed (drawn from `rng`) and on the caster.
std::vector<Placed> BuildScene(const ShapePool& pool, const SceneOptions& options, std::mt19937_64& rng,
                               RayCaster& caster, const std::string& what) {
  const Table table = AddRoom(rng, caster);
  std::vector<Placed> placed = PlaceObjects(pool, options, table, rng);
  for (const Placed& p : placed) caster.AddInstance(p.shape, p.world_from_object, p.instance_id);
  caster.Commit();
  if (placed.empty()) throw std::runtime_error(what + ": nothing could be placed");
  return placed;
}

// The frame from its camera's render: shading with `lighting`, the sensor,
// the masks and the ground truth, each drawing from `rng` in this order.
SyntheticFrame FinishFrame(const std::vector<Placed>& placed, const DepthImages& images, const Lighting& lighting,
                           const Sim3d& camera_from_world, const SceneOptions& options, const Intrinsics& intrinsics,
                           const Eigen::Matrix3Xd& unit_rays, std::mt19937_64& rng) {
  SyntheticFrame out;
  out.camera_from_world = camera_from_world;
  RgbdFrame& frame = out.frame;
  frame.intrinsics = intrinsics;
  const int w = intrinsics.width, h = intrinsics.height;
  out.depth_clean_m = images.depth_m.clone();
  frame.instance_ids = cv::Mat(h, w, CV_32S, cv::Scalar(kNoInstance));
  out.nocs_coord = cv::Mat(h, w, CV_32FC3, cv::Scalar::all(0));
  const ObjectsById objects = IndexById(placed);
  frame.color = ApplyCameraNoise(ShadeImage(images, objects, lighting, unit_rays, out), rng);
  frame.depth_m = options.sensor.enabled
                      ? ApplySensorModel(out.depth_clean_m, images.normals_in_camera, unit_rays, options.sensor, rng)
                      : out.depth_clean_m.clone();
  const InstanceBoxes boxes = MeasureInstances(frame.instance_ids, objects.max_id);
  out.imperfect_ids = MakeImperfectMasks(frame.instance_ids, placed, boxes, options.mask, rng);
  AddGroundTruth(placed, boxes, out);
  return out;
}

}  // namespace

SyntheticFrame GenerateSceneFrame(const ShapePool& pool, const SceneOptions& options, uint64_t seed, int index,
                                  const Intrinsics& intrinsics) {
  options.Check();
  intrinsics.Check();
  std::mt19937_64 rng = FrameRng(seed, index);
  RayCaster caster;
  const std::vector<Placed> placed = BuildScene(pool, options, rng, caster, "scene " + std::to_string(index));
  // Each pixel's unit ray (camera frame), for the renders, the shading and
  // the sensor.
  const Eigen::Matrix3Xd unit_rays = intrinsics.UnitRays();
  CameraPose pose;
  const DepthImages images = PlaceCamera(caster, placed, options, intrinsics, unit_rays, rng, pose);
  const Sim3d camera_from_world = pose.CameraFromWorld();
  const Lighting lighting = DrawLighting(camera_from_world, rng);
  return FinishFrame(placed, images, lighting, camera_from_world, options, intrinsics, unit_rays, rng);
}

SyntheticFrame GenerateSequenceFrame(const ShapePool& pool, const SceneOptions& options, uint64_t seed, int scene,
                                     int frame, const Intrinsics& intrinsics) {
  options.Check();
  intrinsics.Check();
  if (scene < 0 || frame < 0) throw std::invalid_argument("GenerateSequenceFrame: scene and frame must be >= 0");
  // The scene's own stream (a stream of its own, not a frame's of
  // GenerateSceneFrame): layout, first pose, arc and light.
  std::mt19937_64 scene_rng = FrameRng(~seed, scene);
  RayCaster caster;
  const std::vector<Placed> placed = BuildScene(pool, options, scene_rng, caster, "sequence " + std::to_string(scene));
  const Eigen::Matrix3Xd unit_rays = intrinsics.UnitRays();
  CameraPose first;
  PlaceCamera(caster, placed, options, intrinsics, unit_rays, scene_rng, first);
  const CameraArc arc = DrawArc(first, options.arc, scene_rng);
  Lighting lighting = DrawLighting(first.CameraFromWorld(), scene_rng);
  // The frame's stream: the shake, the sensor and the masks.
  std::mt19937_64 rng = FrameRng(~seed + 1 + static_cast<uint64_t>(scene), frame);
  const Sim3d camera_from_world = ArcPose(arc, options, frame, rng).CameraFromWorld();
  lighting.light_in_camera = camera_from_world.RotationMatrix() * lighting.light_in_world;
  const DepthImages images = caster.Render(intrinsics, camera_from_world, unit_rays);
  return FinishFrame(placed, images, lighting, camera_from_world, options, intrinsics, unit_rays, rng);
}

void WriteSceneFrame(const fs::path& root, const std::string& split, int scene, int frame_index,
                     const SyntheticFrame& data, bool write_clean_depth) {
  const std::string name = SceneFrameName(data.frame.intrinsics, split, scene, frame_index);
  const fs::path prefix = root / name;
  auto file = [&](const char* suffix) { return fs::path(prefix.string() + suffix); };
  const RgbdFrame& frame = data.frame;
  // PNGs through OpenCV (libpng) at zlib level 1 with the Sub filter:
  // OpenCV's settings when IMWRITE_PNG_COMPRESSION is not given (giving it
  // switches libpng to adaptive filtering, about twice as slow here). The
  // noisy colour image, where deflate finds few matches, Huffman-only; the
  // rest run-length (on the noisy depth as fast and 0-17 % smaller).
  const std::vector<int> huffman_only = {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY};
  const std::vector<int> run_length = {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_RLE};
  cv::Mat bgr;
  cv::cvtColor(frame.color, bgr, cv::COLOR_RGB2BGR);  // the frame's colour is RGB
  WriteImageAtomically(file("_color.png"), bgr, huffman_only);
  cv::Mat depth_mm, clean_mm;
  frame.depth_m.convertTo(depth_mm, CV_16U, kMillimetresPerMetre);
  if (write_clean_depth) data.depth_clean_m.convertTo(clean_mm, CV_16U, kMillimetresPerMetre);
  WriteImageAtomically(file("_depth.png"), depth_mm, run_length);
  if (write_clean_depth) WriteImageAtomically(file("_depth_clean.png"), clean_mm, run_length);
  WriteImageAtomically(file("_mask.png"), EncodeNocsMask(frame.instance_ids), run_length);
  WriteImageAtomically(file("_mask_imperfect.png"), EncodeNocsMask(data.imperfect_ids), run_length);
  WriteImageAtomically(file("_coord.png"), EncodeNocsCoord(data.nocs_coord), run_length);

  nlohmann::json gt = {{"gt_class_ids", nlohmann::json::array()}, {"gt_RTs", nlohmann::json::array()},
                       {"gt_scales", nlohmann::json::array()},    {"handle_visibility", nlohmann::json::array()},
                       {"instance_ids", nlohmann::json::array()}, {"model_ids", nlohmann::json::array()},
                       {"variants", nlohmann::json::array()}};
  for (size_t k = 0; k < data.ground_truth.size(); ++k) {
    const ObjectPose& o = data.ground_truth[k];
    const Eigen::Matrix4d m = o.camera_from_object.ToMatrix();
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    gt["gt_class_ids"].push_back(Id(o.category));
    gt["gt_RTs"].push_back(rows);
    gt["gt_scales"].push_back({o.nocs_size.x(), o.nocs_size.y(), o.nocs_size.z()});
    gt["handle_visibility"].push_back(o.handle_visible ? 1 : 0);
    gt["instance_ids"].push_back(o.instance_id);
    gt["model_ids"].push_back(o.model);
    gt["variants"].push_back(k < data.variants.size() ? data.variants[k] : "");
  }
  const Eigen::Matrix4d cw = data.camera_from_world.ToMatrix();
  nlohmann::json cw_rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) cw_rows.push_back({cw(r, 0), cw(r, 1), cw(r, 2), cw(r, 3)});
  gt["camera_from_world"] = cw_rows;
  WriteTextAtomically(NocsGroundTruthPath(root, name), gt.dump(1) + "\n");
  // _meta.txt last: readers find frames by it, so they never see one that
  // is not complete.
  std::string meta;
  for (const ObjectPose& o : data.ground_truth) {
    meta += std::to_string(o.instance_id) + " " + std::to_string(Id(o.category)) + " " +
            o.model.substr(0, o.model.find('/')) + " " + o.model.substr(o.model.find('/') + 1) + "\n";
  }
  for (int id : data.distractor_ids) meta += std::to_string(id) + " 0 00000000 distractor_" + std::to_string(id) + "\n";
  WriteTextAtomically(file("_meta.txt"), meta);
}

namespace {

// synth_manifest.json: the options and the frames complete on disk (not only
// this process's, so that the last of several processes on one folder
// writes the whole count).
void WriteSceneManifest(const SceneDatasetOptions& options, const SceneDatasetSummary& summary);

// A frame is complete when its _meta.txt, written last, and its ground truth
// exist (older versions wrote the ground truth last; a frame they left with
// _meta.txt but no ground truth is redone).
bool SceneFrameComplete(const fs::path& root, const std::string& name) {
  return fs::exists(NocsGroundTruthPath(root, name)) && fs::exists(root / (name + "_meta.txt"));
}

// The frame's shapes under obj_models/<split>/<model>/, those not complete
// yet (params.json is written last). Each folder is written under its lock,
// waiting for a process that writes the same shape; `written` (guarded by
// `mutex`) skips the shapes this process has seen complete.
void WriteFrameShapes(const ShapePool& pool, const fs::path& root, const std::string& name, const SyntheticFrame& data,
                      std::set<std::string>& written, std::mutex& mutex) {
  for (const ObjectPose& gt : data.ground_truth) {
    const fs::path dir = root / "obj_models" / NocsAnnotationSplit(name) / gt.model;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (written.count(dir.string())) continue;
    }
    const FileLock lock = FileLock::Lock(dir / ".lock");
    if (!fs::exists(dir / "params.json")) {
      RemoveStaleTemporaries(dir);
      for (const PooledShape& p : pool.Of(gt.category)) {
        if (std::string(Info(p.category).shapenet_synset) + "/" + p.model_id != gt.model) continue;
        WriteMeshObj(dir / "model.obj", p.shape->mesh());
        const nlohmann::json params = {{"category", std::string(Name(p.category))},
                                       {"variant", p.variant},
                                       {"model_id", p.model_id},
                                       {"metric_diagonal_m", p.metric_diagonal_m},
                                       {"nocs_size", {p.nocs_size.x(), p.nocs_size.y(), p.nocs_size.z()}}};
        WriteTextAtomically(dir / "params.json", params.dump(2) + "\n");
      }
    }
    std::lock_guard<std::mutex> guard(mutex);
    written.insert(dir.string());
  }
}

// The temporaries a killed run left of frame `name` ("<scene>/<frame>"):
// its files are "<frame>_*" in the scene folder and its ground truth's
// "results_..._<scene>_<frame>.json" in gts/.
void RemoveFrameTemporaries(const fs::path& root, const std::string& name) {
  const fs::path prefix = root / name;
  RemoveStaleTemporaries(prefix.parent_path(), prefix.filename().string() + "_");
  const fs::path gt = NocsGroundTruthPath(root, name);
  RemoveStaleTemporaries(gt.parent_path(), gt.stem().string() + ".tmp");
}

void WriteSceneManifest(const SceneDatasetOptions& options, const SceneDatasetSummary& summary) {
  // One writer at a time, which may then remove what a killed one left.
  const FileLock lock = FileLock::Lock(options.output_dir / ".synth_manifest.lock");
  RemoveStaleTemporaries(options.output_dir, "synth_manifest.tmp");
  int complete = 0;
  for (int i = 0; i < options.count; ++i) {
    const int scene = i / options.frames_per_scene, frame = i % options.frames_per_scene;
    const Intrinsics intrinsics = SceneIntrinsics(options.scene, options.seed, scene);
    complete += SceneFrameComplete(options.output_dir, SceneFrameName(intrinsics, options.split, scene, frame));
  }
  nlohmann::json manifest = {{"generator", "gcasp synth scenes"},
                             {"split", options.split},
                             {"count", options.count},
                             {"seed", options.seed},
                             {"frames_per_scene", options.frames_per_scene},
                             {"sequences", options.sequences},
                             {"num_frames", complete},
                             {"num_failed", summary.num_failed},
                             {"scene",
                              {{"max_objects", options.scene.max_objects},
                               {"max_distractors", options.scene.max_distractors},
                               {"household_distractors", options.scene.household_distractors},
                               {"touching_probability", options.scene.touching_probability},
                               {"lying_probability", options.scene.lying_probability},
                               {"tilted_probability", options.scene.tilted_probability}}}};
  if (options.sequences) {
    const CameraArcOptions& a = options.scene.arc;
    manifest["arc"] = {{"step_deg", a.step_deg},
                       {"elevation_step_deg", a.elevation_step_deg},
                       {"distance_step_m", a.distance_step_m},
                       {"roll_jitter_deg", a.roll_jitter_deg},
                       {"target_jitter_m", a.target_jitter_m}};
  }
  WriteTextAtomically(options.output_dir / "synth_manifest.json", manifest.dump(2) + "\n");
}

// What became of a frame of GenerateSceneDataset.
struct SceneFrameOutcome {
  enum Status { kWritten, kKept, kLocked } status = kWritten;
  std::string name;
  int num_objects = 0;  // written
};

// Frame `i`: kept when complete, left when another process holds its lock
// (<scene folder>/.<frame>.lock), else generated and written with its
// shapes. Under the lock the frame is checked again, since its holder may
// have finished it meanwhile, and a killed run's temporaries are removed.
SceneFrameOutcome GenerateOneSceneFrame(const ShapePool& pool, const SceneDatasetOptions& options, int i,
                                        std::set<std::string>& written_models, std::mutex& mutex) {
  const int scene = i / options.frames_per_scene, frame = i % options.frames_per_scene;
  const Intrinsics intrinsics = SceneIntrinsics(options.scene, options.seed, scene);
  SceneFrameOutcome out;
  out.name = SceneFrameName(intrinsics, options.split, scene, frame);
  const fs::path& root = options.output_dir;
  if (SceneFrameComplete(root, out.name)) return {SceneFrameOutcome::kKept, out.name, 0};
  const fs::path lock_path = (root / out.name).parent_path() / ("." + fs::path(out.name).filename().string() + ".lock");
  const std::optional<FileLock> lock = FileLock::TryLock(lock_path);
  if (!lock) {
    LOG(WARNING) << out.name << ": skipped, another process is writing it (" << lock_path.string() << " is held)";
    return {SceneFrameOutcome::kLocked, out.name, 0};
  }
  if (SceneFrameComplete(root, out.name)) return {SceneFrameOutcome::kKept, out.name, 0};
  RemoveFrameTemporaries(root, out.name);
  const SyntheticFrame data = options.sequences
                                  ? GenerateSequenceFrame(pool, options.scene, options.seed, scene, frame, intrinsics)
                                  : GenerateSceneFrame(pool, options.scene, options.seed, i, intrinsics);
  // The shapes first, so that a complete frame always has its shapes.
  WriteFrameShapes(pool, root, out.name, data, written_models, mutex);
  WriteSceneFrame(root, options.split, scene, frame, data, options.write_clean_depth);
  out.num_objects = static_cast<int>(data.ground_truth.size());
  return out;
}

}  // namespace

SceneDatasetSummary GenerateSceneDataset(const ShapePool& pool, const SceneDatasetOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  SceneDatasetSummary summary;
  std::mutex mutex;
  Progress progress("scenes", options.count);
  std::set<std::string> written_models;  // shape folders seen complete
  std::string write_error;               // the first file that could not be written: the run stops
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < options.count; ++i) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!write_error.empty()) continue;
    }
    try {
      const SceneFrameOutcome outcome = GenerateOneSceneFrame(pool, options, i, written_models, mutex);
      std::lock_guard<std::mutex> lock(mutex);
      if (outcome.status == SceneFrameOutcome::kLocked) {
        ++summary.num_locked;
        progress.Advance(1, "another process");
      } else {
        ++summary.num_frames;
        summary.num_objects += outcome.num_objects;
        progress.Advance(1, outcome.status == SceneFrameOutcome::kKept ? "kept" : outcome.name);
      }
    } catch (const FileWriteError& e) {
      std::lock_guard<std::mutex> lock(mutex);
      if (write_error.empty()) write_error = e.what();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      ++summary.num_failed;
      LOG(ERROR) << "scene frame " << i << ": " << e.what();
      progress.Advance(1);
    }
  }
  if (!write_error.empty()) throw FileWriteError(write_error);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteSceneManifest(options, summary);
  return summary;
}

}  // namespace gcasp
