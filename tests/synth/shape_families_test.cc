#include "gcasp/synth/shape_families.h"

#include <fstream>

#include <gtest/gtest.h>

#include "gcasp/eval/chamfer.h"
#include "gcasp/mesh/mesh_check.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

ShapeMeshOptions TestMeshOptions() {
  ShapeMeshOptions options;
  options.resolution = 96;
  return options;
}

TEST(ShapeFamilies, DeterministicForASeed) {
  for (const CategoryInfo& info : AllCategories()) {
    const ProceduralShape a = GenerateShape(info.category, 42);
    const ProceduralShape b = GenerateShape(info.category, 42);
    const ProceduralShape c = GenerateShape(info.category, 43);
    ASSERT_EQ(a.parameters.size(), b.parameters.size());
    for (size_t i = 0; i < a.parameters.size(); ++i) EXPECT_EQ(a.parameters[i].value, b.parameters[i].value);
    EXPECT_EQ(a.variant, b.variant);
    const Eigen::Vector3d p(0.01, 0.02, 0.005);
    EXPECT_EQ(a.sdf(p), b.sdf(p));
    bool differs = a.variant != c.variant || a.parameters.size() != c.parameters.size();
    for (size_t i = 0; !differs && i < a.parameters.size(); ++i)
      differs = a.parameters[i].value != c.parameters[i].value;
    EXPECT_TRUE(differs) << info.name;
  }
  EXPECT_THROW(GenerateShape(Category::kMug, 0, "teapot"), std::invalid_argument);
}

// Every variant of every family meshes into a watertight NOCS-normalised mesh
// on which the analytic SDF vanishes.
TEST(ShapeFamilies, EveryVariantIsWatertightAndNormalised) {
  for (const CategoryInfo& info : AllCategories()) {
    for (const std::string& variant : ShapeVariants(info.category)) {
      const ProceduralShape shape = GenerateShape(info.category, 7, variant);
      const CanonicalShape canonical = MeshShape(shape, TestMeshOptions());
      const MeshCheck check = CheckMesh(canonical.mesh);
      EXPECT_TRUE(check.Watertight()) << info.name << " " << variant << ": " << check.Summary();
      const Eigen::AlignedBox3d box = canonical.mesh.Bounds();
      EXPECT_NEAR(box.diagonal().norm(), 1.0, 1e-9) << info.name << " " << variant;
      EXPECT_LT(box.center().norm(), 1e-9) << info.name << " " << variant;
      // The metric size is that of a real object of the category.
      EXPECT_GT(canonical.normalization.box_diagonal, 0.08) << info.name << " " << variant;
      EXPECT_LT(canonical.normalization.box_diagonal, 0.6) << info.name << " " << variant;
      // Vertices lie on the analytic surface (within the grid spacing).
      const double spacing = 1.0 / (TestMeshOptions().resolution - 1) * 1.2;
      double worst = 0.0;
      for (int v = 0; v < canonical.mesh.NumVertices(); v += 7) {
        worst = std::max(worst, std::abs(canonical.sdf_nocs(canonical.mesh.vertices.col(v))));
      }
      EXPECT_LT(worst, spacing) << info.name << " " << variant;
    }
  }
}

// Orientation conventions of the NOCS models, checked on generated shapes.
TEST(ShapeFamilies, CanonicalAxesFollowNocs) {
  for (uint64_t seed = 0; seed < 4; ++seed) {
    // Mug: the handle sticks out towards +x.
    const TriangleMesh mug = MeshShape(GenerateShape(Category::kMug, seed), TestMeshOptions()).mesh;
    const Eigen::AlignedBox3d mug_box = mug.Bounds();
    // The body is round: its z half-extent is its radius; +x reaches further.
    EXPECT_GT(mug_box.max().x() - 0.0, 0.0);
    const double body_radius = 0.5 * mug_box.sizes().z();
    EXPECT_GT(mug_box.sizes().x(), 2.0 * body_radius + 0.02) << "seed " << seed;
    int beyond_plus = 0, beyond_minus = 0;
    const double body_centre_x = mug_box.min().x() + body_radius;
    for (int v = 0; v < mug.NumVertices(); ++v) {
      const double x = mug.vertices(0, v) - body_centre_x;
      beyond_plus += x > body_radius * 1.05;
      beyond_minus += x < -body_radius * 1.05;
    }
    EXPECT_GT(beyond_plus, 50) << "seed " << seed;
    EXPECT_EQ(beyond_minus, 0) << "seed " << seed;

    // Laptop: the top edge of the screen is at the back (-x) when opened past 90°.
    const ProceduralShape laptop_shape = GenerateShape(Category::kLaptop, seed);
    double angle = 0;
    for (const ShapeParameter& p : laptop_shape.parameters)
      if (p.name == "opening_angle_deg") angle = p.value;
    const TriangleMesh laptop = MeshShape(laptop_shape, TestMeshOptions()).mesh;
    const Eigen::AlignedBox3d laptop_box = laptop.Bounds();
    EXPECT_GT(laptop_box.sizes().z(), laptop_box.sizes().y()) << "width along z";
    double top_x = 0;
    int top_n = 0;
    for (int v = 0; v < laptop.NumVertices(); ++v) {
      if (laptop.vertices(1, v) > laptop_box.max().y() - 0.02) top_x += laptop.vertices(0, v), ++top_n;
    }
    ASSERT_GT(top_n, 0);
    if (angle > 95) EXPECT_LT(top_x / top_n, -0.1) << "seed " << seed << " angle " << angle;

    // Camera: the lens (narrow in y and z) is at +x, the body back (wide) at -x.
    const TriangleMesh camera = MeshShape(GenerateShape(Category::kCamera, seed), TestMeshOptions()).mesh;
    const Eigen::AlignedBox3d camera_box = camera.Bounds();
    auto slab_z_extent = [&](double sign) {
      double lo = 1, hi = -1;
      for (int v = 0; v < camera.NumVertices(); ++v) {
        const double x = camera.vertices(0, v);
        const bool in = sign > 0 ? x > camera_box.max().x() - 0.03 : x < camera_box.min().x() + 0.03;
        if (in) lo = std::min(lo, camera.vertices(2, v)), hi = std::max(hi, camera.vertices(2, v));
      }
      return hi - lo;
    };
    EXPECT_LT(slab_z_extent(+1), 0.7 * slab_z_extent(-1)) << "seed " << seed;

    // Bottle: narrow at the top (+y).
    const TriangleMesh bottle = MeshShape(GenerateShape(Category::kBottle, seed), TestMeshOptions()).mesh;
    const Eigen::AlignedBox3d bottle_box = bottle.Bounds();
    double r_top = 0, r_bottom = 0;
    for (int v = 0; v < bottle.NumVertices(); ++v) {
      const double r = std::hypot(bottle.vertices(0, v), bottle.vertices(2, v));
      if (bottle.vertices(1, v) > bottle_box.max().y() - 0.05) r_top = std::max(r_top, r);
      if (bottle.vertices(1, v) < bottle_box.min().y() + 0.05) r_bottom = std::max(r_bottom, r);
    }
    EXPECT_LT(r_top, 0.8 * r_bottom) << "seed " << seed;
  }
}

Eigen::Matrix3Xd ReadPlyPoints(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) n = std::stoi(line.substr(15));
  }
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) in >> points(0, i) >> points(1, i) >> points(2, i);
  return points;
}

// Against the real NOCS category mean shapes: along the axis each
// convention is about, the surface's first moment (where its mass lies:
// a mug's body opposite its handle, a camera's body behind its lens, a
// laptop's screen behind the keyboard, a bottle's body below its neck) has
// the sign of the mean shape's; and where the shapes are close enough for
// it to tell, they match the mean shape better as it is than mirrored.
TEST(ShapeFamilies, OrientationMatchesNocsMeanShapes) {
  GCASP_REQUIRE_SHARED(dir, "data/nocs/obj_models/mean_shapes");
  struct Case {
    Category category;
    int axis;
    bool chamfer_discriminates;
  };
  const Case cases[] = {{Category::kMug, 0, false},
                        {Category::kLaptop, 0, true},
                        {Category::kCamera, 0, true},
                        {Category::kBottle, 1, true}};
  for (const Case& c : cases) {
    const Eigen::Matrix3Xd mean = ReadPlyPoints(dir / (std::string(Name(c.category)) + ".ply"));
    const double mean_moment =
        mean.row(c.axis).mean() - 0.5 * (mean.row(c.axis).maxCoeff() + mean.row(c.axis).minCoeff());
    Eigen::Matrix3Xd flipped = mean;
    flipped.row(c.axis) *= -1.0;
    double best = 1e9, best_flipped = 1e9;
    std::mt19937_64 rng(0);
    for (uint64_t seed = 0; seed < 6; ++seed) {
      const TriangleMesh mesh = MeshShape(GenerateShape(c.category, seed), TestMeshOptions()).mesh;
      const Eigen::Matrix3Xd points = mesh.SampleSurface(2048, rng);
      const double moment = points.row(c.axis).mean();  // the box is centred at 0
      EXPECT_EQ(moment > 0, mean_moment > 0)
          << Name(c.category) << " seed " << seed << ": moment " << moment << " vs mean shape's " << mean_moment;
      best = std::min(best, ChamferDistance(mean, points));
      best_flipped = std::min(best_flipped, ChamferDistance(flipped, points));
    }
    std::cout << Name(c.category) << ": best CD to the NOCS mean shape " << 1e3 * best << "e-3, mirrored "
              << 1e3 * best_flipped << "e-3\n";
    if (c.chamfer_discriminates) EXPECT_LT(best, 0.7 * best_flipped) << Name(c.category);
  }
}

}  // namespace
}  // namespace gcasp
