#include "gcasp/synth/coverage.h"

#include <random>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gcasp/synth/shape_families.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

CoverageOptions FastOptions() {
  CoverageOptions options;
  options.count_per_category = 3;
  options.resolution = 48;
  options.num_samples = 1024;
  options.num_coarse_samples = 256;
  options.num_candidates = 8;
  return options;
}

TEST(Coverage, AxisAlignedRotationsAreTheCubeGroup) {
  const std::vector<Eigen::Matrix3d>& rotations = AxisAlignedRotations();
  ASSERT_EQ(rotations.size(), 24u);
  EXPECT_TRUE(rotations[0].isIdentity());
  for (size_t i = 0; i < rotations.size(); ++i) {
    EXPECT_TRUE((rotations[i] * rotations[i].transpose()).isIdentity(1e-12));
    EXPECT_NEAR(rotations[i].determinant(), 1.0, 1e-12);
    for (size_t j = 0; j < i; ++j) EXPECT_FALSE(rotations[i].isApprox(rotations[j])) << i << " " << j;
  }
}

TEST(Coverage, OptionsCheckNamesTheField) {
  auto message = [](const CoverageOptions& o) {
    try {
      o.Check();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CoverageOptions o;
  EXPECT_EQ(message(o), "");
  o.count_per_category = 0;
  EXPECT_NE(message(o).find("count_per_category"), std::string::npos);
  o = {};
  o.num_coarse_samples = o.num_samples + 1;
  EXPECT_NE(message(o).find("num_coarse_samples"), std::string::npos);
  o = {};
  o.yaw_step_deg = 50;
  EXPECT_NE(message(o).find("yaw_step_deg"), std::string::npos);
  o = {};
  o.use_shapenet = o.use_real_scans = o.use_real_points = o.use_ycb = false;
  EXPECT_NE(message(o).find("use_"), std::string::npos);
}

TEST(Coverage, YcbCategories) {
  EXPECT_EQ(YcbCategory("mug"), Category::kMug);
  EXPECT_EQ(YcbCategory("blue_cup"), Category::kMug);
  EXPECT_EQ(YcbCategory("bleach_cleanser"), Category::kBottle);
  EXPECT_EQ(YcbCategory("YcbTomatoSoupCan"), Category::kCan);
  EXPECT_FALSE(YcbCategory("banana").has_value());
}

// A generated mug (not symmetric, so its orientation is unique), turned
// by each of several axis-aligned rotations, is found back: the right
// shape, the right rotation, a distance ~ 0.
TEST(Coverage, FindsARotatedGeneratedShapeBack) {
  const CoverageOptions options = FastOptions();
  const std::vector<GeneratedSample> generated = MakeGeneratedSamples(Category::kMug, options);
  ASSERT_EQ(generated.size(), 3u);
  const GeneratedSample& target = generated[1];
  const std::vector<Eigen::Matrix3d>& rotations = AxisAlignedRotations();
  for (int r : {0, 5, 13, 22}) {
    // The file frame is the NOCS frame turned by R^T, so nocs_from_file turns by R.
    RealObject real;
    real.name = "rotated/" + target.model_id;
    real.category = Category::kMug;
    real.source = "test";
    real.points = rotations[r].transpose() * target.samples;
    const CoverageMatch match = MatchRealObject(real, generated, options);
    EXPECT_EQ(match.model_id, target.model_id) << "rotation " << r;
    EXPECT_EQ(match.axis_rotation, r);
    EXPECT_EQ(match.yaw_deg, 0.0);
    EXPECT_TRUE(match.nocs_from_file.RotationMatrix().isApprox(rotations[r], 1e-9)) << "rotation " << r;
    // Only the point set's own box (a little smaller than the mesh's) differs.
    EXPECT_LT(match.chamfer, 0.02e-3) << "rotation " << r;
    EXPECT_EQ(match.chamfer_per_variant.at(target.variant), match.chamfer);
    EXPECT_NEAR(match.real_to_generated + match.generated_to_real, match.chamfer, 1e-12);
    EXPECT_EQ(match.real_points_nocs.cols(), target.samples.cols());
  }
  // As a mesh (independent surface samples): still found, distance small.
  RealObject real;
  real.name = "mesh/" + target.model_id;
  real.category = Category::kMug;
  real.source = "test";
  real.mesh =
      GeneratedMesh(target, options).Transformed(Sim3d(0.2, rotations[7].transpose(), Eigen::Vector3d(1, 2, 3)));
  const CoverageMatch match = MatchRealObject(real, generated, options);
  EXPECT_EQ(match.model_id, target.model_id);
  EXPECT_EQ(match.axis_rotation, 7);
  EXPECT_LT(match.chamfer, 1.0e-3);
  EXPECT_NEAR(match.nocs_from_file.scale, 5.0, 1e-6);
  EXPECT_NEAR(match.real_nocs.Bounds().diagonal().norm(), 1.0, 1e-9);
}

// A yaw that is not a multiple of 90° is found by the sweep (mugs only:
// bottles, bowls and cans are symmetric about y).
TEST(Coverage, YawSweepRecoversAnOffAxisHandle) {
  const CoverageOptions options = FastOptions();
  const std::vector<GeneratedSample> generated = MakeGeneratedSamples(Category::kMug, options);
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(-20.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  RealObject real;
  real.name = "yawed";
  real.category = Category::kMug;
  real.source = "test";
  real.points = yaw.transpose() * generated[0].samples;
  const CoverageMatch match = MatchRealObject(real, generated, options);
  EXPECT_EQ(match.model_id, generated[0].model_id);
  EXPECT_TRUE(match.nocs_from_file.RotationMatrix().isApprox(yaw, 1e-9))
      << match.nocs_from_file.RotationMatrix() << "\naxis " << match.axis_rotation << " yaw " << match.yaw_deg;
  EXPECT_LT(match.chamfer, 0.2e-3);
}

TEST(Coverage, ReadsTheRealObjects) {
  GCASP_REQUIRE_SHARED(data, "data");
  CoverageOptions options;
  options.data_dir = data;
  options.use_shapenet = false;
  options.use_real_scans = false;
  const std::vector<RealObject> objects = ReadRealObjects(options);
  std::set<std::string> sources;
  std::map<Category, int> per_category;
  for (const RealObject& o : objects) {
    sources.insert(o.source);
    ++per_category[o.category];
    if (o.source == "real_points") EXPECT_EQ(o.points.cols(), 1024) << o.name;
    if (o.source == "ycb") EXPECT_FALSE(o.mesh.Empty()) << o.name;
  }
  EXPECT_EQ(sources, (std::set<std::string>{"real_points", "ycb"}));
  // REAL275 training instances: 3 per category; YCB: 3 bottles, 1 bowl, 3 cans, 2 mugs.
  EXPECT_GE(per_category[Category::kCamera], 3);
  EXPECT_GE(per_category[Category::kLaptop], 3);
  EXPECT_GE(per_category[Category::kMug], 5);
}

// A REAL275 scan (NOCS axes, metres) against a few generated mugs: the up
// axis is kept, the handle stays at +x, and the distance is that of a
// close shape.
TEST(Coverage, RealMugScanKeepsTheNocsAxes) {
  GCASP_REQUIRE_SHARED(data, "data/nocs/obj_models/real_train/mug2_scene3_norm.obj");
  CoverageOptions options = FastOptions();
  options.count_per_category = 6;
  options.data_dir = *data_shared / "data";
  options.use_shapenet = options.use_real_points = options.use_ycb = false;
  options.name_filter = "mug2_scene3";
  const CoverageResult result = RunCoverage(options);
  ASSERT_EQ(result.matches.size(), 1u);
  const CoverageMatch& m = result.matches[0];
  const Eigen::Matrix3d r = m.nocs_from_file.RotationMatrix();
  EXPECT_GT((r * Eigen::Vector3d::UnitY()).y(), 0.99) << r;
  EXPECT_GT((r * Eigen::Vector3d::UnitX()).x(), 0.9) << r;
  EXPECT_LT(m.chamfer, 4e-3);
  EXPECT_FALSE(m.nearest_mesh.Empty());
  const auto report = nlohmann::json::parse(CoverageReportJson(result, options));
  EXPECT_EQ(report["objects"].size(), 1u);
  EXPECT_EQ(report["objects"][0]["name"], "real_train/mug2_scene3_norm");
  EXPECT_NEAR(report["objects"][0]["chamfer_x1e3"].get<double>(), m.chamfer * 1e3, 1e-12);
}

}  // namespace
}  // namespace gcasp
