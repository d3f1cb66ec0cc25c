// The shape model on a family with a known answer: spheres of radius r in
// the NOCS frame, whose signed distance is |x| - r.
#include "gcasp/shape/shape_model.h"

#include <fstream>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/mesh/mesh_check.h"
#include "gcasp/shape/latent_fit.h"
#include "gcasp/shape/shape_mesh.h"
#include "gcasp/shape/shape_training.h"
#include "gcasp/shape/sphere_decoder.h"
#include "gcasp/synth/sdf_sampling.h"
#include "support/test_data.h"

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::vector<double> kRadii = {0.20, 0.26, 0.32, 0.38};

// DualSDF-style samples of the sphere of radius r.
SdfSamples SphereSamples(double r, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_real_distribution<float> uniform(-0.5f, 0.5f);
  SdfSamples s;
  s.num_near_coarse = s.num_near_fine = s.num_uniform = n;
  s.points.resize(3, 3 * n);
  s.distances.resize(3 * n);
  for (int i = 0; i < 3 * n; ++i) {
    Eigen::Vector3f p;
    if (i < 2 * n) {
      Eigen::Vector3f dir(normal(rng), normal(rng), normal(rng));
      const float sigma = i < n ? 0.0354f : 0.0112f;
      p = dir.normalized() * static_cast<float>(r) + sigma * Eigen::Vector3f(normal(rng), normal(rng), normal(rng));
    } else {
      do p = Eigen::Vector3f(uniform(rng), uniform(rng), uniform(rng));
      while (p.norm() > 0.5f);
    }
    s.points.col(i) = p;
    s.distances(i) = p.norm() - static_cast<float>(r);
  }
  return s;
}

fs::path MakeSphereLibrary(const std::string& name) {
  const fs::path dir = testing::MakeTempDir(name);
  for (size_t i = 0; i < kRadii.size(); ++i) {
    WriteSdfSamples(dir / "02876657" / ("bottle-sphere-" + std::to_string(i)) / "sdf_samples.bin",
                    SphereSamples(kRadii[i], 4000, i));
  }
  return dir;
}

ShapeTrainingOptions TinyOptions(const fs::path& library) {
  ShapeTrainingOptions o;
  o.library_dir = library;
  o.category = Category::kBottle;
  o.architecture.latent_dim = 8;
  o.architecture.num_spheres = 64;
  o.architecture.fine_depth = 4;
  o.architecture.fine_width = 64;
  o.architecture.coarse_depth = 1;
  o.architecture.coarse_width = 64;
  o.shapes_per_batch = 4;
  o.fine_points_per_shape = 512;
  o.coarse_points_per_shape = 256;
  o.network_learning_rate = 2e-3;
  o.latent_learning_rate = 1e-2;
  o.epochs = 400;
  return o;
}

// Mean |g_f - true distance| over near-surface points of sphere r.
double NearSurfaceError(const ShapeModel& model, const LatentCode& z, double r) {
  const SdfSamples s = SphereSamples(r, 2000, 99);
  const Eigen::Matrix3Xf near = s.points.leftCols(4000);
  const Eigen::VectorXf predicted = model.Sdf(z, near);
  return (predicted - s.distances.head(4000)).cwiseAbs().mean();
}

class TrainedSphereModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    library_ = new fs::path(MakeSphereLibrary("shape_spheres"));
    result_ = new ShapeTrainingResult(TrainShapeModel(TinyOptions(*library_)));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete library_;
  }
  static const ShapeModel& model() { return result_->model; }
  static fs::path* library_;
  static ShapeTrainingResult* result_;
};
fs::path* TrainedSphereModel::library_ = nullptr;
ShapeTrainingResult* TrainedSphereModel::result_ = nullptr;

TEST_F(TrainedSphereModel, FineDecoderLearnsEachTrainingShape) {
  ASSERT_TRUE(result_->finished);
  ASSERT_EQ(model().training_shape_ids().size(), kRadii.size());
  for (size_t i = 0; i < kRadii.size(); ++i) {
    const double error = NearSurfaceError(model(), model().TrainingLatent(static_cast<int>(i)), kRadii[i]);
    EXPECT_LT(error, 0.004) << "radius " << kRadii[i];
  }
  // The losses went down.
  EXPECT_LT(result_->epochs.back().fine_loss, 0.3 * result_->epochs.front().fine_loss);
}

TEST_F(TrainedSphereModel, SpheresLieOnTheShell) {
  // The t-shell target puts g_c's union on a thin shell around the
  // surface: the surface is near it (64 spheres cannot cover a thin shell
  // completely), the centre far outside it.
  for (size_t i = 0; i < kRadii.size(); ++i) {
    const LatentCode z = model().TrainingLatent(static_cast<int>(i));
    const SdfSamples s = SphereSamples(kRadii[i], 500, 5);
    Eigen::Matrix3Xf surface = s.points.leftCols(500);
    for (int c = 0; c < surface.cols(); ++c) surface.col(c) = surface.col(c).normalized() * kRadii[i];
    const Eigen::VectorXf on_surface = model().CoarseSdf(z, surface);
    EXPECT_LT(on_surface.cwiseAbs().mean(), 0.02) << "radius " << kRadii[i];
    // Beyond the truncation (0.05 NOCS) the loss only asks for "at least".
    EXPECT_GT(model().CoarseSdf(z, Eigen::Matrix3Xf::Zero(3, 1))(0), 0.04) << "radius " << kRadii[i];
    // Every sphere's centre within a few shell widths of the surface.
    double off = 0;
    for (const Sphere& sphere : model().Spheres(z)) off += std::abs(sphere.center.norm() - kRadii[i]);
    EXPECT_LT(off / model().architecture().num_spheres, 0.05) << "radius " << kRadii[i];
  }
}

TEST_F(TrainedSphereModel, MeshIsWatertightAndOnTheSurface) {
  for (size_t i = 0; i < kRadii.size(); ++i) {
    const LatentMeshResult mesh = ExtractLatentMesh(model(), model().TrainingLatent(static_cast<int>(i)));
    ASSERT_FALSE(mesh.mesh.Empty());
    // Closed and outward (the erosion after the thin-part dilation can fold
    // marching cubes' slivers, so self-intersection is not asked).
    const MeshCheck check = CheckMesh(mesh.mesh, /*check_self_intersections=*/false);
    EXPECT_TRUE(check.manifold && check.closed && check.outward) << check.Summary();
    double error = 0;
    for (int v = 0; v < mesh.mesh.NumVertices(); ++v) error += std::abs(mesh.mesh.vertices.col(v).norm() - kRadii[i]);
    EXPECT_LT(error / mesh.mesh.NumVertices(), 0.006) << "radius " << kRadii[i];
    // Near the surface only: fewer evaluations than the full 50^3 grid.
    EXPECT_LT(mesh.num_evaluations, 50 * 50 * 50 / 2);
  }
}

TEST_F(TrainedSphereModel, LatentFittingRecoversAHeldOutShape) {
  const double r = 0.29;  // between two training radii
  const SdfSamples s = SphereSamples(r, 3000, 7);
  const LatentFitResult fit = FitLatentToSdf(model(), s.points, s.distances);
  EXPECT_EQ(fit.summary.iterations, 300);
  EXPECT_LT(fit.summary.final_loss, fit.summary.initial_loss);
  EXPECT_LT(NearSurfaceError(model(), fit.z, r), 0.006);
  // From surface points only.
  Eigen::Matrix3Xf surface = s.points.leftCols(1000);
  for (int c = 0; c < surface.cols(); ++c) surface.col(c) = surface.col(c).normalized() * r;
  const LatentFitResult from_surface = FitLatentToSurface(model(), surface);
  EXPECT_LT(NearSurfaceError(model(), from_surface.z, r), 0.008);
}

// Sdf runs g_f on blocks of points shared among the threads, the last one
// padded: any batch gives each point the value it has alone.
TEST_F(TrainedSphereModel, SdfOfABatchEqualsSdfOfEachPoint) {
  const LatentCode z = model().TrainingLatent(1);
  for (int n : {1, 31, 256, 257, 1000}) {
    SCOPED_TRACE("batch of " + std::to_string(n));
    const Eigen::Matrix3Xf points = SphereSamples(0.3, n, 5).points.leftCols(n);
    const Eigen::VectorXf batch = model().Sdf(z, points);
    ASSERT_EQ(batch.size(), n);
    float worst = 0.0f;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(batch(i) - model().Sdf(z, points.col(i))(0)));
    EXPECT_LT(worst, 1e-6f);
  }
  EXPECT_EQ(model().Sdf(z, Eigen::Matrix3Xf(3, 0)).size(), 0);
}

TEST_F(TrainedSphereModel, SaveLoadRoundTripAndManifestChecks) {
  const fs::path dir = testing::MakeTempDir("shape_model_save");
  ShapeModelProvenance provenance;
  provenance.training_command = "gcasp train shape --test";
  provenance.epochs = 400;
  provenance.final_losses = {{"fine", 0.01}};
  model().Save(dir / "m", provenance);
  const ShapeModel loaded = ShapeModel::Load(dir / "m");
  EXPECT_EQ(loaded.category(), Category::kBottle);
  EXPECT_EQ(loaded.architecture(), model().architecture());
  EXPECT_EQ(loaded.provenance().training_command, "gcasp train shape --test");
  const LatentCode z = model().TrainingLatent(2);
  EXPECT_EQ(loaded.TrainingLatent(2), z);
  const Eigen::Matrix3Xf points = SphereSamples(0.3, 100, 3).points;
  EXPECT_EQ(loaded.Sdf(z, points), model().Sdf(z, points));

  EXPECT_THAT([&] { ShapeModel::Load(dir / "missing"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("no model manifest")));
  // A manifest of another version.
  fs::copy(dir / "m", dir / "v3");
  auto manifest = nlohmann::json::parse(ReadTextFile(dir / "v3" / "manifest.json"));
  manifest["version"] = 3;
  WriteTextAtomically(dir / "v3" / "manifest.json", manifest.dump());
  EXPECT_THAT([&] { ShapeModel::Load(dir / "v3"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("version 3, this build reads version 2")));
  // An architecture that does not match the tensors.
  fs::copy(dir / "m", dir / "arch");
  manifest = nlohmann::json::parse(ReadTextFile(dir / "arch" / "manifest.json"));
  manifest["architecture"]["fine_width"] = 32;
  WriteTextAtomically(dir / "arch" / "manifest.json", manifest.dump());
  EXPECT_THAT([&] { ShapeModel::Load(dir / "arch"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("has shape")));
  // Weights changed after the manifest was written.
  fs::copy(dir / "m", dir / "tampered");
  { std::ofstream(dir / "tampered" / "weights.safetensors", std::ios::app | std::ios::binary) << 'x'; }
  EXPECT_THAT([&] { ShapeModel::Load(dir / "tampered"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("sha256")));
  // A weights file out of the model's folder is refused unread (Load used to hash /dev/zero forever).
  fs::copy(dir / "m", dir / "outside");
  manifest = nlohmann::json::parse(ReadTextFile(dir / "outside" / "manifest.json"));
  for (const char* file : {"/dev/zero", "../m/weights.safetensors", "sub/weights.safetensors", "..", ""}) {
    manifest["weights"]["file"] = file;
    WriteTextAtomically(dir / "outside" / "manifest.json", manifest.dump());
    EXPECT_THAT([&] { ShapeModel::Load(dir / "outside"); },
                ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("is not a file name in the model's folder")))
        << file;
  }
}

TEST_F(TrainedSphereModel, EigenSphereDecoderMatchesTheNetwork) {
  const SphereDecoder decoder = SphereDecoder::FromModel(model());
  EXPECT_EQ(decoder.latent_dim(), 8);
  EXPECT_EQ(decoder.num_spheres(), 64);
  const LatentCode z = model().TrainingLatent(1);
  const std::vector<Sphere> expected = model().Spheres(z), actual = decoder.Spheres(z);
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) {
    EXPECT_LT((actual[i].center - expected[i].center).norm(), 1e-5);
    EXPECT_NEAR(actual[i].radius, expected[i].radius, 1e-5);
  }
  // Centres of a subset, and their gradient against central differences of
  // L = sum(w . c).
  const std::vector<int> indices = {3, 17, 40, 63};
  SphereDecoder::State state;
  const Eigen::Matrix3Xf centers = decoder.Centers(z, indices, &state);
  for (size_t q = 0; q < indices.size(); ++q) {
    EXPECT_LT((centers.col(static_cast<Eigen::Index>(q)) - expected[static_cast<size_t>(indices[q])].center).norm(),
              1e-5);
  }
  const Eigen::Matrix3Xf w = Eigen::Matrix3Xf::Random(3, 4);
  const LatentCode gradient = decoder.Backward(state, w);
  for (int d = 0; d < z.size(); ++d) {
    const float h = 1e-2f;
    LatentCode plus = z, minus = z;
    plus(d) += h;
    minus(d) -= h;
    SphereDecoder::State s2;
    const double numeric = ((decoder.Centers(plus, indices, &s2).cwiseProduct(w)).sum() -
                            (decoder.Centers(minus, indices, &s2).cwiseProduct(w)).sum()) /
                           (2 * h);
    EXPECT_NEAR(gradient(d), numeric, 2e-3 + 1e-2 * std::abs(numeric)) << "dimension " << d;
  }
}

TEST_F(TrainedSphereModel, SampledLatentsFollowTheTrainingGaussian) {
  const ShapeModel& model = result_->model;
  std::mt19937_64 rng(4);
  const LatentCode mean = model.LatentMean();
  LatentCode sum = LatentCode::Zero(mean.size());
  constexpr int kDraws = 4000;
  for (int i = 0; i < kDraws; ++i) sum += SampleLatent(model, rng);
  const Eigen::VectorXf std_dev = model.LatentCovariance().diagonal().cwiseSqrt();
  // The sample mean within 4 standard errors of the training mean.
  EXPECT_TRUE(
      ((sum / kDraws - mean).cwiseAbs().array() <= 4.0f * std_dev.array() / std::sqrt(float(kDraws)) + 1e-6f).all());
}

TEST(ShapeTraining, ResumedTrainingEqualsUninterruptedTraining) {
  const fs::path library = MakeSphereLibrary("shape_resume");
  ShapeTrainingOptions options = TinyOptions(library);
  options.epochs = 6;
  const ShapeTrainingResult straight = TrainShapeModel(options);

  options.checkpoint_path = library / "ckpt.pt";
  options.checkpoint_every_epochs = 2;
  options.max_epochs_this_run = 3;
  const ShapeTrainingResult first = TrainShapeModel(options);
  EXPECT_FALSE(first.finished);
  EXPECT_EQ(first.epochs_done, 3);
  const ShapeTrainingResult second = TrainShapeModel(options);
  EXPECT_TRUE(second.finished);
  EXPECT_EQ(second.resumed_from_epoch, 3);
  EXPECT_EQ(second.epochs.size(), 3u);
  const Eigen::Matrix3Xf points = SphereSamples(0.3, 200, 1).points;
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((second.model.TrainingLatent(i) - straight.model.TrainingLatent(i)).cwiseAbs().maxCoeff(), 1e-6);
    const LatentCode z = straight.model.TrainingLatent(i);
    EXPECT_LT((second.model.Sdf(z, points) - straight.model.Sdf(z, points)).cwiseAbs().maxCoeff(), 1e-6);
  }
  // A checkpoint of other options is refused, naming the file.
  options.seed = 1;
  EXPECT_THAT([&] { TrainShapeModel(options); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("ckpt.pt: checkpoint of other training options")));
}

TEST(ShapeTraining, OptionsAndDataErrorsNameTheProblem) {
  ShapeModelArchitecture architecture;
  architecture.num_spheres = 100;
  EXPECT_THAT([&] { architecture.Check(); }, ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("num_spheres")));
  ShapeTrainingOptions options;
  options.library_dir = testing::MakeTempDir("shape_empty_library");
  EXPECT_THAT([&] { TrainShapeModel(options); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("no shapes with sdf_samples.bin")));
  options.epochs = 0;
  EXPECT_THAT([&] { TrainShapeModel(options); }, ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("epochs")));
}

}  // namespace
}  // namespace gcasp
