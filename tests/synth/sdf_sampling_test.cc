#include "gcasp/synth/sdf_sampling.h"

#include <fstream>

#include <gtest/gtest.h>

#include "gcasp/synth/shape_families.h"
#include "mesh/mesh_fixtures.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

CanonicalShape TestShape(Category category, uint64_t seed) {
  ShapeMeshOptions options;
  options.resolution = 96;
  return MeshShape(GenerateShape(category, seed), options);
}

// The sign is right everywhere: pseudo-normal signs agree with ray parity
// and with the analytic shape, away from the mesh's approximation error.
TEST(SdfSampling, SignsAgreeWithIndependentInsideTests) {
  for (const CategoryInfo& info : AllCategories()) {
    const CanonicalShape shape = TestShape(info.category, 3);
    SdfSamplingOptions options;
    options.num_near_coarse = 4000;
    options.num_near_fine = 4000;
    options.num_uniform = 4000;
    const SdfSamples pseudo = SampleSdf(shape.mesh, options);
    options.sign_method = SignMethod::kRayParity;
    const SdfSamples parity = SampleSdf(shape.mesh, options);
    ASSERT_EQ(pseudo.points.cols(), 12000);
    int disagree_parity = 0, disagree_analytic = 0, checked = 0;
    double worst_distance_error = 0.0;
    for (Eigen::Index i = 0; i < pseudo.points.cols(); ++i) {
      ASSERT_EQ(pseudo.points.col(i), parity.points.col(i));  // same seed, same points
      EXPECT_FLOAT_EQ(std::abs(pseudo.distances(i)), std::abs(parity.distances(i)));
      disagree_parity += (pseudo.distances(i) < 0) != (parity.distances(i) < 0);
      const double analytic = shape.sdf_nocs(pseudo.points.col(i).cast<double>());
      // The mesh deviates from the analytic surface by about a grid cell.
      if (std::abs(analytic) > 0.01) {
        ++checked;
        disagree_analytic += (pseudo.distances(i) < 0) != (analytic < 0);
      }
      if (std::abs(pseudo.distances(i)) < 0.05) {
        // Near the surface the analytic SDF is a true distance for most
        // primitives; it is a bound (<=) for unions/intersections.
        worst_distance_error = std::max(worst_distance_error, std::abs(analytic) - std::abs(pseudo.distances(i)));
      }
    }
    EXPECT_EQ(disagree_parity, 0) << info.name;
    EXPECT_EQ(disagree_analytic, 0) << info.name << " of " << checked;
    EXPECT_LT(worst_distance_error, 0.01) << info.name;
  }
}

TEST(SdfSampling, PerturbationScalesAndRoundTrip) {
  const CanonicalShape shape = TestShape(Category::kCan, 1);
  SdfSamplingOptions options;
  options.num_near_coarse = 20000;
  options.num_near_fine = 20000;
  options.num_uniform = 5000;
  const SdfSamples samples = SampleSdf(shape.mesh, options);
  // |distance| of a Gaussian offset from a locally flat surface has mean
  // sigma * sqrt(2 / pi) (the surface's curvature lowers it a little).
  double coarse = 0, fine = 0;
  for (int i = 0; i < 20000; ++i)
    coarse += std::abs(samples.distances(i)), fine += std::abs(samples.distances(20000 + i));
  coarse /= 20000;
  fine /= 20000;
  EXPECT_NEAR(fine, options.sigma_fine * std::sqrt(2.0 / M_PI), 0.15 * options.sigma_fine);
  EXPECT_NEAR(coarse, options.sigma_coarse * std::sqrt(2.0 / M_PI), 0.25 * options.sigma_coarse);
  for (int i = 40000; i < 45000; ++i) EXPECT_LE(samples.points.col(i).norm(), 0.5 + 1e-6);

  const auto dir = testing::MakeTempDir("sdf_samples");
  WriteSdfSamples(dir / "s.bin", samples);
  const SdfSamples back = ReadSdfSamples(dir / "s.bin");
  EXPECT_EQ(back.num_near_coarse, 20000);
  EXPECT_EQ(back.num_uniform, 5000);
  EXPECT_EQ(back.points, samples.points);
  EXPECT_EQ(back.distances, samples.distances);
  { std::ofstream(dir / "bad.bin") << "not samples"; }
  EXPECT_THROW(ReadSdfSamples(dir / "bad.bin"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

// The sample positions are a function of the seed that does not change
// between versions of gcasp, nor with the compiler's choice of argument
// order (datasets and the bundled models' training data are reproduced from
// their commands; the distributions are those of the standard library,
// here libstdc++'s): the first samples of each kind for seed 7, as gcasp
// has always drawn them.
TEST(SdfSampling, TheStreamForASeedIsFixed) {
  const TriangleMesh box = testing::BoxMesh({-0.3, -0.2, -0.1}, {0.3, 0.2, 0.1});
  ASSERT_NO_THROW(box.Check());
  SdfSamplingOptions options;
  options.num_near_coarse = options.num_near_fine = options.num_uniform = 2;
  options.seed = 7;
  const SdfSamples samples = SampleSdf(box, options);
  // x, y, z, signed distance: two near coarse, two near fine, two uniform.
  const float expected[6][4] = {{0.241662249f, 0.122549206f, 0.0430837758f, -0.0569162257f},
                                {-0.192767978f, -0.135699555f, 0.131028831f, 0.0310288314f},
                                {0.189130664f, 0.106750719f, 0.0834389254f, -0.0165610723f},
                                {0.104298763f, -0.0891383812f, -0.112693131f, 0.0126931304f},
                                {0.399564087f, -0.0660704747f, 0.203090101f, 0.143319845f},
                                {-0.338755339f, -0.220318362f, 0.169365376f, 0.0820144266f}};
  ASSERT_EQ(samples.points.cols(), 6);
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k)
      EXPECT_FLOAT_EQ(samples.points(k, i), expected[i][k]) << "sample " << i << " axis " << k;
    EXPECT_FLOAT_EQ(samples.distances(i), expected[i][3]) << "sample " << i;
  }
  // And they are right for this box: e.g. sample 3 lies 0.1127 - 0.1 below its bottom (z).
  EXPECT_NEAR(samples.distances(3), -0.1 - samples.points(2, 3), 1e-7);
}

TEST(SdfSampling, OptionsAreChecked) {
  SdfSamplingOptions options;
  options.sigma_fine = 0.0;
  try {
    options.Check();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SdfSamplingOptions.sigma_fine"), std::string::npos);
  }
}

TEST(NormalizeToNocs, CentresAndScales) {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 4);
  mesh.vertices << 1, 3, 1, 1, 0, 0, 4, 0, -1, -1, -1, 1;
  mesh.faces.resize(3, 4);
  mesh.faces << 0, 0, 0, 1, 1, 2, 3, 2, 2, 3, 1, 3;
  const TriangleMesh n = NormalizeToNocs(mesh);
  EXPECT_NEAR(n.Bounds().diagonal().norm(), 1.0, 1e-12);
  EXPECT_NEAR(n.Bounds().center().norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace gcasp
