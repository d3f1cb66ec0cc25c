// The object classifier: saved and loaded it scores the same, a damaged
// weights file is refused naming it, and trained on candidates that differ
// in size and shape (small balls, tall cylinders, flat boxes) it tells them
// apart on fresh draws, resumes from its checkpoint to the same network,
// and its fitted temperature brings confidence to accuracy.
#include "gcasp/detect/object_classifier.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "gcasp/detect/classifier_training.h"

namespace gcasp {
namespace {
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gcasp_classifier_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The visible half of a shape 0.8 m in front of the camera: kind 0 a ball
// of radius 3 cm (class "can"), 1 a cylinder 4 cm wide and 25 cm tall
// ("bottle"), 2 a flat box 30 x 2 x 20 cm ("none").
ClassifierExample Shape(int kind, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ClassifierExample e;
  e.frame = "synthetic";
  e.label = kind == 0 ? Id(Category::kCan) - 1 : kind == 1 ? Id(Category::kBottle) - 1 : kNoneClass;
  e.points_in_camera.resize(3, 256);
  const Eigen::Vector3d centre(0.1 * u(rng), 0.1 * u(rng), 0.8);
  for (int i = 0; i < 256; ++i) {
    Eigen::Vector3d p;
    if (kind == 0) {
      p = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * 0.03;
      p.z() = -std::abs(p.z());
    } else if (kind == 1) {
      const double a = M_PI * (0.5 * u(rng) + 0.5);
      p = Eigen::Vector3d(0.02 * std::cos(a), 0.125 * u(rng), -0.02 * std::sin(a));
    } else {
      p = Eigen::Vector3d(0.15 * u(rng), 0.01 * u(rng), 0.1 * u(rng));
    }
    e.points_in_camera.col(i) = (centre + p).cast<float>();
  }
  e.up = Eigen::Vector3f(0, -1, 0);
  e.has_up = true;
  return e;
}

ClassifierExamples Examples(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  ClassifierExamples out;
  out.data_command = "test";
  for (int i = 0; i < count; ++i) out.examples.push_back(Shape(i % 3, rng));
  return out;
}

ClassifierTrainingOptions SmallTraining(const fs::path& dir) {
  ClassifierTrainingOptions o;
  o.examples_path = dir / "train.safetensors";
  o.held_out_path = dir / "held_out.safetensors";
  o.architecture.num_points = 64;
  o.architecture.width = 8;
  o.epochs = 3;
  o.batch = 8;
  o.threads = 1;
  o.checkpoint_path = dir / "train.ckpt";
  return o;
}

TEST(ObjectClassifier, SavedAndLoadedItScoresTheSameAndRefusesDamagedWeights) {
  const fs::path dir = TempDir("save");
  ObjectClassifier classifier({.num_points = 64, .width = 8}, 3);
  classifier.set_temperature(1.7);
  classifier.Save(dir, {.training_command = "test"});
  const ObjectClassifier loaded = ObjectClassifier::Load(dir);
  EXPECT_DOUBLE_EQ(loaded.provenance().temperature, 1.7);
  std::mt19937_64 rng(1);
  const ClassifierExample e = Shape(1, rng);
  const ClassScores a = classifier.Classify({e.points_in_camera.cast<double>(), Eigen::Vector3d(0, -1, 0)});
  const ClassScores b = loaded.Classify({e.points_in_camera.cast<double>(), Eigen::Vector3d(0, -1, 0)});
  for (int c = 0; c < kNumClasses; ++c) EXPECT_DOUBLE_EQ(a.probability[c], b.probability[c]);
  double sum = 0;
  for (const double p : a.probability) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-9);
  {
    std::fstream f(dir / "weights.safetensors", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-4, std::ios::end);
    f.write("\x01\x02\x03\x04", 4);
  }
  try {
    ObjectClassifier::Load(dir);
    FAIL() << "damaged weights were loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("weights.safetensors"), std::string::npos) << e.what();
  }
}

// A network with border_input hears the border share, one without does not;
// a manifest without the field (made before it) loads as one without.
TEST(ObjectClassifier, TheBorderShareIsAnInputWhereTheArchitectureSaysSo) {
  std::mt19937_64 rng(1);
  const ClassifierExample e = Shape(1, rng);
  const Eigen::Matrix3Xd points = e.points_in_camera.cast<double>();
  const Eigen::Vector3d up(0, -1, 0);
  for (const bool border_input : {true, false}) {
    const ObjectClassifier classifier({.num_points = 64, .width = 8, .border_input = border_input}, 3);
    const ClassScores whole = classifier.Classify({points, up, 0.0});
    const ClassScores cut = classifier.Classify({points, up, 0.4});
    double change = 0.0;
    for (int c = 0; c < kNumClasses; ++c) change += std::abs(whole.probability[c] - cut.probability[c]);
    if (border_input) {
      EXPECT_GT(change, 1e-6);
    } else {
      EXPECT_EQ(change, 0.0);
    }
  }
  const fs::path dir = TempDir("border");
  ObjectClassifier({.num_points = 64, .width = 8, .border_input = false}, 3).Save(dir, {.training_command = "test"});
  std::string manifest;
  {
    std::ifstream in(dir / "manifest.json");
    manifest.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string field = "\"border_input\": false,";
  const size_t at = manifest.find(field);
  ASSERT_NE(at, std::string::npos) << manifest;
  manifest.erase(at, field.size());
  std::ofstream(dir / "manifest.json") << manifest;
  EXPECT_FALSE(ObjectClassifier::Load(dir).architecture().border_input);
}

TEST(ObjectClassifier, ExamplesRoundTripThroughTheirFile) {
  const fs::path dir = TempDir("examples");
  const ClassifierExamples written = Examples(5, 2);
  WriteClassifierExamples(dir / "e.safetensors", written);
  const ClassifierExamples read = ReadClassifierExamples(dir / "e.safetensors");
  ASSERT_EQ(read.examples.size(), 5u);
  EXPECT_EQ(read.data_command, "test");
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(read.examples[i].label, written.examples[i].label);
    EXPECT_TRUE(read.examples[i].points_in_camera.isApprox(written.examples[i].points_in_camera));
    EXPECT_TRUE(read.examples[i].has_up);
  }
}

TEST(ObjectClassifier, TrainedItTellsShapesApartAndResumesToTheSameNetwork) {
  const fs::path dir = TempDir("train");
  WriteClassifierExamples(dir / "train.safetensors", Examples(240, 5));
  WriteClassifierExamples(dir / "held_out.safetensors", Examples(60, 6));
  ClassifierTrainingOptions o = SmallTraining(dir);
  const ClassifierTrainingResult whole = TrainObjectClassifier(o);
  ASSERT_TRUE(whole.finished);
  EXPECT_EQ(whole.steps_done, 3 * 30);
  EXPECT_GE(whole.held_out.accuracy, 0.95);
  EXPECT_LT(whole.held_out.calibration_error, 0.1);
  EXPECT_GT(whole.model.provenance().temperature, 0.25);
  EXPECT_LT(whole.model.provenance().temperature, 8.0);

  // The same run in two parts (a checkpoint between) makes the same network.
  fs::remove(o.checkpoint_path);
  ClassifierTrainingOptions first = o;
  first.max_minutes_this_run = 1e-9;  // stops after its first step
  const ClassifierTrainingResult part = TrainObjectClassifier(first);
  EXPECT_FALSE(part.finished);
  const ClassifierTrainingResult resumed = TrainObjectClassifier(o);
  ASSERT_TRUE(resumed.finished);
  std::mt19937_64 rng(9);
  for (int kind = 0; kind < 3; ++kind) {
    const ClassifierExample e = Shape(kind, rng);
    const ClassifierInput input{e.points_in_camera.cast<double>(), Eigen::Vector3d(0, -1, 0)};
    const ClassScores a = whole.model.Classify(input), b = resumed.model.Classify(input);
    for (int c = 0; c < kNumClasses; ++c) EXPECT_NEAR(a.probability[c], b.probability[c], 1e-5);
  }
  // Other options refuse the checkpoint, naming it.
  ClassifierTrainingOptions other = o;
  other.learning_rate = 1e-4;
  try {
    TrainObjectClassifier(other);
    FAIL() << "a checkpoint of other options was resumed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("train.ckpt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gcasp
