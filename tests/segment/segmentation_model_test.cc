// The segmentation network's interface, files and training, on a problem
// with a known answer: points on a sphere labelled by their octant, plus
// far background points labelled dust.
#include "gcasp/segment/segmentation_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <random>

#include "gcasp/core/file_util.h"
#include "gcasp/segment/primitive_labels.h"
#include "gcasp/segment/segment_training.h"

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

// An object on the optical axis (so the cloud frame is the camera's): 90 %
// of the points on a sphere of radius 0.1 m labelled by their octant, 10 %
// background 0.4 m behind it.
SegmentExample OctantExample(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d center(0, 0, 0.8 + 0.3 * u(rng));
  const int n = 150;
  SegmentExample e;
  e.category = static_cast<Category>(1 + static_cast<int>(rng() % kNumCategories));
  e.points_in_camera.resize(3, n);
  e.labels.resize(1, n);
  for (int i = 0; i < n; ++i) {
    if (i % 10 == 9) {
      e.points_in_camera.col(i) = (center + Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.4)).cast<float>();
      e.labels(0, i) = kDustLabel;
      continue;
    }
    const Eigen::Vector3d d = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    e.points_in_camera.col(i) = (center + 0.1 * d).cast<float>();
    e.labels(0, i) = static_cast<int16_t>((d.x() > 0) + 2 * (d.y() > 0) + 4 * (d.z() > 0));
  }
  return e;
}

SegmentExamples OctantExamples(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  SegmentExamples data;
  data.yaw_steps = 1;
  data.num_primitives = 8;
  data.shape_models_sha256 = {{Category::kCan, "0123"}};
  for (int i = 0; i < count; ++i) data.examples.push_back(OctantExample(rng));
  return data;
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gcasp_segmentation_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

SegmentationArchitecture SmallArchitecture() {
  SegmentationArchitecture a;
  a.num_points = 64;
  a.num_primitives = 8;
  a.width = 8;
  return a;
}

SegmentTrainingOptions OctantTraining(const fs::path& dir) {
  WriteSegmentExamples(dir / "train.bin", OctantExamples(320, 1));
  WriteSegmentExamples(dir / "held_out.bin", OctantExamples(40, 2));
  SegmentTrainingOptions o;
  o.examples_path = dir / "train.bin";
  o.held_out_path = dir / "held_out.bin";
  o.architecture = SmallArchitecture();
  o.epochs = 4;
  o.batch = 8;
  o.learning_rate = 1e-2;
  o.threads = 1;
  return o;
}

TEST(SegmentationModel, SegmentLabelsTheDrawnPointsDeterministically) {
  const SegmentationModel model(SmallArchitecture(), 3);
  std::mt19937_64 rng(5);
  const Eigen::Matrix3Xd points = OctantExample(rng).points_in_camera.cast<double>();
  const PointLabels a = model.Segment(Category::kMug, points);
  const PointLabels b = model.Segment(Category::kMug, points);
  ASSERT_EQ(a.labels.size(), 64u);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.confidences, b.confidences);
  EXPECT_EQ(a.source_index, b.source_index);
  for (size_t i = 0; i < a.labels.size(); ++i) {
    EXPECT_GE(a.labels[i], kDustLabel);
    EXPECT_LT(a.labels[i], 8);
    EXPECT_GT(a.confidences[i], 0.0f);
    EXPECT_LE(a.confidences[i], 1.0f);
    EXPECT_LT(a.source_index[i], points.cols());
  }
  // Fewer points than the network takes: every point is used.
  const PointLabels few = model.Segment(Category::kMug, points.leftCols(10));
  EXPECT_EQ(std::set<int>(few.source_index.begin(), few.source_index.end()).size(), 10u);
  EXPECT_THROW(model.Segment(Category::kMug, Eigen::Matrix3Xd(3, 0)), std::invalid_argument);
}

TEST(SegmentationModel, SavesAndLoadsTheSameNetworkAndRefusesTamperedWeights) {
  const fs::path dir = TempDir("save");
  SegmentationArchitecture arch = SmallArchitecture();
  arch.kind = SegmentationKind::kEdgeConv;
  arch.neighbours = 6;
  const SegmentationModel model(arch, 4);
  SegmentationProvenance provenance;
  provenance.training_command = "gcasp train segment --examples x";
  provenance.metrics = {{"accuracy", 0.5}};
  provenance.shape_models_sha256 = {{Category::kBowl, "feed"}};
  model.Save(dir, provenance);
  const SegmentationModel loaded = SegmentationModel::Load(dir);
  EXPECT_EQ(loaded.architecture(), arch);
  EXPECT_EQ(loaded.provenance().training_command, provenance.training_command);
  EXPECT_EQ(loaded.provenance().shape_models_sha256, provenance.shape_models_sha256);
  EXPECT_EQ(loaded.provenance().metrics, provenance.metrics);
  std::mt19937_64 rng(6);
  const Eigen::Matrix3Xd points = OctantExample(rng).points_in_camera.cast<double>();
  EXPECT_EQ(loaded.Segment(Category::kBowl, points).confidences, model.Segment(Category::kBowl, points).confidences);

  {
    std::fstream weights(dir / "weights.safetensors", std::ios::in | std::ios::out | std::ios::binary);
    weights.seekp(200);
    weights.put('\x7f');
  }
  try {
    SegmentationModel::Load(dir);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / "weights.safetensors").string()));
    EXPECT_THAT(e.what(), HasSubstr("sha256"));
  }
  EXPECT_THROW(SegmentationModel::Load(dir / "absent"), std::runtime_error);
  // A weights file out of the network's folder is refused unread (Load used to hash /dev/zero forever).
  const std::string manifest = ReadTextFile(dir / "manifest.json");
  const std::string named = "\"file\": \"weights.safetensors\"";
  ASSERT_NE(manifest.find(named), std::string::npos) << manifest;
  for (const std::string file : {"/dev/zero", "../save/weights.safetensors", "sub/weights.safetensors"}) {
    std::string changed = manifest;
    changed.replace(changed.find(named), named.size(), "\"file\": \"" + file + "\"");
    WriteTextAtomically(dir / "manifest.json", changed);
    EXPECT_THAT([&] { SegmentationModel::Load(dir); },
                ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("is not a file name in the network's folder")))
        << file;
  }
  fs::remove_all(dir);
}

TEST(SegmentTraining, LearnsOctantsAndDustInAFewHundredSteps) {
  const fs::path dir = TempDir("learn");
  const SegmentTrainingResult result = TrainSegmentationModel(OctantTraining(dir));
  EXPECT_TRUE(result.finished);
  EXPECT_EQ(result.steps_done, 4 * (320 / 8));
  EXPECT_EQ(result.held_out.num_objects, 40);
  EXPECT_GT(result.held_out.accuracy, 0.9);
  EXPECT_GT(result.held_out.dust_precision, 0.9);
  EXPECT_GT(result.held_out.dust_recall, 0.9);
  EXPECT_EQ(result.shape_models_sha256.at(Category::kCan), "0123");
  fs::remove_all(dir);
}

// Octant labels in the world (y down along gravity) seen by cameras rolled
// by up to 90 degrees about their axis, each example with its up direction.
SegmentExamples RolledOctantExamples(int count, uint64_t seed) {
  SegmentExamples data = OctantExamples(count, seed);
  std::mt19937_64 rng(seed + 100);
  std::uniform_real_distribution<double> angle(-1.5708, 1.5708);
  for (SegmentExample& e : data.examples) {
    const Eigen::Matrix3f roll = Eigen::AngleAxisf(static_cast<float>(angle(rng)), Eigen::Vector3f::UnitZ()).matrix();
    const Eigen::Vector3f center(0.0f, 0.0f, e.points_in_camera.row(2).mean());
    e.points_in_camera = (roll * (e.points_in_camera.colwise() - center)).colwise() + center;
    e.up_in_camera = roll * -Eigen::Vector3f::UnitY();
  }
  return data;
}

TEST(SegmentTraining, AGravityNetworkLearnsLabelsThatFollowUpWhereAViewNetworkCannot) {
  const fs::path dir = TempDir("gravity");
  SegmentTrainingOptions o = OctantTraining(dir);
  WriteSegmentExamples(dir / "train.bin", RolledOctantExamples(320, 1));
  WriteSegmentExamples(dir / "held_out.bin", RolledOctantExamples(40, 2));
  o.architecture.axes = CloudAxes::kGravity;
  o.checkpoint_path = dir / "gravity.ckpt";
  const SegmentTrainingResult gravity = TrainSegmentationModel(o);
  o.architecture.axes = CloudAxes::kView;
  o.checkpoint_path = dir / "view.ckpt";
  const SegmentTrainingResult view = TrainSegmentationModel(o);
  EXPECT_GT(gravity.held_out.accuracy, 0.9);
  EXPECT_LT(view.held_out.accuracy, gravity.held_out.accuracy - 0.2);
  // The gravity network's axes are saved and loaded with it.
  gravity.model.Save(dir / "model", {});
  EXPECT_EQ(SegmentationModel::Load(dir / "model").architecture().axes, CloudAxes::kGravity);
  fs::remove_all(dir);
}

TEST(SegmentTraining, MoreExamplesFilesAreAppendedWhenTheyMatch) {
  const fs::path dir = TempDir("more");
  SegmentTrainingOptions o = OctantTraining(dir);
  WriteSegmentExamples(dir / "train.bin", OctantExamples(160, 1));
  WriteSegmentExamples(dir / "more.bin", OctantExamples(160, 3));
  o.more_examples_paths = {dir / "more.bin"};
  o.epochs = 1;
  EXPECT_EQ(TrainSegmentationModel(o).steps_done, 320 / 8);
  SegmentExamples other = OctantExamples(16, 4);
  other.shape_models_sha256 = {{Category::kCan, "4567"}};
  WriteSegmentExamples(dir / "other.bin", other);
  o.more_examples_paths = {dir / "other.bin"};
  o.checkpoint_path = dir / "other.ckpt";
  EXPECT_THAT([&] { TrainSegmentationModel(o); }, ::testing::ThrowsMessage<std::runtime_error>(
                                                      HasSubstr((dir / "other.bin").string() + ": its yaw steps")));
  fs::remove_all(dir);
}

TEST(SegmentationModel, AManifestWithoutAxesIsAViewNetwork) {
  const fs::path dir = TempDir("axes");
  SegmentationModel(SmallArchitecture(), 3).Save(dir, {});
  std::string manifest = ReadTextFile(dir / "manifest.json");
  const std::string axes = "\"axes\": \"view\",";
  ASSERT_NE(manifest.find(axes), std::string::npos) << manifest;
  manifest.erase(manifest.find(axes), axes.size());
  WriteTextAtomically(dir / "manifest.json", manifest);
  EXPECT_EQ(SegmentationModel::Load(dir).architecture().axes, CloudAxes::kView);
  manifest = ReadTextFile(dir / "manifest.json");
  manifest.replace(manifest.find("\"kind\""), 6, "\"axes\": \"sideways\", \"kind\"");
  WriteTextAtomically(dir / "manifest.json", manifest);
  EXPECT_THAT([&] { SegmentationModel::Load(dir); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("unknown cloud axes 'sideways'")));
  fs::remove_all(dir);
}

TEST(SegmentTraining, AnInterruptedRunResumedEqualsAnUninterruptedOne) {
  const fs::path dir = TempDir("resume");
  SegmentTrainingOptions o = OctantTraining(dir);
  o.epochs = 2;
  const SegmentTrainingResult whole = TrainSegmentationModel(o);
  o.checkpoint_path = dir / "run.ckpt";
  o.max_steps_this_run = 30;  // stops inside the first epoch
  const SegmentTrainingResult first = TrainSegmentationModel(o);
  EXPECT_FALSE(first.finished);
  EXPECT_EQ(first.steps_done, 30);
  o.max_steps_this_run = 0;
  const SegmentTrainingResult resumed = TrainSegmentationModel(o);
  EXPECT_TRUE(resumed.finished);
  std::mt19937_64 rng(7);
  const Eigen::Matrix3Xd points = OctantExample(rng).points_in_camera.cast<double>();
  EXPECT_EQ(resumed.model.Segment(Category::kCan, points).confidences,
            whole.model.Segment(Category::kCan, points).confidences);
  // A checkpoint of other options is refused.
  o.learning_rate *= 2;
  EXPECT_THROW(TrainSegmentationModel(o), std::runtime_error);
  fs::remove_all(dir);
}

TEST(SegmentTraining, AWarmRestartStartsFromTheInitialNetwork) {
  const fs::path dir = TempDir("warm");
  SegmentTrainingOptions o = OctantTraining(dir);
  o.epochs = 2;
  const SegmentTrainingResult trained = TrainSegmentationModel(o);
  ASSERT_GT(trained.held_out.accuracy, 0.8);
  SegmentationProvenance provenance;
  provenance.shape_models_sha256 = trained.shape_models_sha256;
  trained.model.Save(dir / "initial", provenance);
  // One small step from it keeps what it learnt (BatchNorm's statistics
  // move a little); one from the seed's initialisation knows nothing yet.
  o.max_steps_this_run = 1;
  o.learning_rate = 1e-5;
  const SegmentTrainingResult cold = TrainSegmentationModel(o);
  EXPECT_LT(cold.held_out.accuracy, 0.4);
  o.initial_model = dir / "initial";
  const SegmentTrainingResult warm = TrainSegmentationModel(o);
  EXPECT_NEAR(warm.held_out.accuracy, trained.held_out.accuracy, 0.02);
  ASSERT_TRUE(warm.initial_model);
  EXPECT_EQ(warm.initial_model->weights_sha256, SegmentationModel::Load(dir / "initial").provenance().weights_sha256);
  // Another architecture or other shape models are refused, naming the folder.
  o.architecture.width = 16;
  EXPECT_THAT([&] { TrainSegmentationModel(o); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("architecture")));
  o.architecture = SmallArchitecture();
  provenance.shape_models_sha256 = {{Category::kCan, "other"}};
  trained.model.Save(dir / "initial", provenance);
  EXPECT_THAT([&] { TrainSegmentationModel(o); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("other shape models")));
  fs::remove_all(dir);
}

TEST(SegmentTraining, ANetworkOfSomeCategoriesTrainsOnThemAndLabelsNoOther) {
  const fs::path dir = TempDir("categories");
  SegmentTrainingOptions o = OctantTraining(dir);
  o.epochs = 1;
  o.categories = {Category::kMug, Category::kCan};  // sorted by the trainer
  const auto count = [](const SegmentExamples& data) {
    return std::count_if(data.examples.begin(), data.examples.end(), [](const SegmentExample& e) {
      return e.category == Category::kCan || e.category == Category::kMug;
    });
  };
  const int64_t train = count(OctantExamples(320, 1)), held_out = count(OctantExamples(40, 2));
  ASSERT_GT(train, 16);
  const SegmentTrainingResult result = TrainSegmentationModel(o);
  EXPECT_EQ(result.steps_done, train / 8);
  EXPECT_EQ(result.held_out.num_objects, held_out);
  EXPECT_EQ(result.held_out.accuracy_per_category.count(Category::kBottle), 0u);
  EXPECT_EQ(result.categories, (std::vector<Category>{Category::kCan, Category::kMug}));
  SegmentationProvenance provenance;
  provenance.categories = result.categories;
  result.model.Save(dir / "net", provenance);
  const SegmentationModel loaded = SegmentationModel::Load(dir / "net");
  EXPECT_EQ(loaded.provenance().categories, result.categories);
  EXPECT_EQ(EvaluateSegmentation(loaded, OctantExamples(40, 2), 0).num_objects, held_out);  // the others skipped
  std::mt19937_64 rng(7);
  const Eigen::Matrix3Xd points = OctantExample(rng).points_in_camera.cast<double>();
  EXPECT_EQ(loaded.Segment(Category::kMug, points).labels.size(), 64u);
  EXPECT_THAT([&] { loaded.Segment(Category::kBottle, points); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("the network was trained on can and mug only, not on bottle")));
  // An all-category network's manifest has no list; a list out of order is refused.
  SegmentationModel(SmallArchitecture(), 0).Save(dir / "all", {});
  EXPECT_TRUE(SegmentationModel::Load(dir / "all").provenance().categories.empty());
  provenance.categories = {Category::kMug, Category::kCan};
  result.model.Save(dir / "net", provenance);
  EXPECT_THAT([&] { SegmentationModel::Load(dir / "net"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("training.categories is not in category order")));
  o.categories = {Category::kCan, Category::kCan};
  EXPECT_THAT([&] { TrainSegmentationModel(o); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("categories names a category twice")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gcasp
