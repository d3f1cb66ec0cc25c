// The object classifier: names an object candidate's points one of the six
// categories or "none of ours" (a distractor, a piece of background, two
// objects in one candidate). libtorch stays in this folder's .cc files.
//
// Input: `num_points` points of the candidate in its cloud frame
// (segment/segment_input.h: centred, turned to the camera ray, unit
// extent) and, since that frame takes the size and "up" away, five numbers
// more: log(extent / 0.1 m) and the support plane's normal in the cloud
// frame with a flag saying whether there is one; and, where the
// architecture has border_input, a sixth: the share of the candidate's
// outline on the image border (an object the image cuts is a whole object
// of ours, a piece that the candidates parted is not). A PointNet (shared
// per-point MLPs 3 → w → 2w → 8w, max-pooled) whose global feature and the
// five numbers go through a head 4w → 2w → 7. Output: probabilities of the
// six categories and of "none", softmax of the logits divided by a
// temperature fitted on held-out candidates after training (so that a
// score of 0.9 is right about 9 times in 10). Deterministic inference: a
// fixed-seed draw of the points, batch norms frozen, one libtorch thread.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gcasp/core/category.h"

namespace gcasp {

// Classes: Id(category) - 1 for the six categories, kNoneClass for none.
inline constexpr int kNoneClass = kNumCategories;
inline constexpr int kNumClasses = kNumCategories + 1;
// "bottle", ..., "mug" or "none".
std::string ClassName(int class_index);

struct ClassifierArchitecture {
  // Points per candidate; >= 16.
  int num_points = 512;
  // Base width w of the MLPs; >= 8.
  int width = 32;
  // Whether the network sees the candidate's border share (manifests
  // without the field: false).
  bool border_input = true;

  // Throws std::invalid_argument naming the field.
  void Check() const;
  bool operator==(const ClassifierArchitecture&) const = default;
};

// Where a classifier came from, saved beside its weights as manifest.json.
struct ClassifierProvenance {
  std::string training_command;
  std::string data_command;
  uint64_t seed = 0;
  int epochs = 0;
  int64_t steps = 0;
  double training_seconds = 0.0;
  // The softmax temperature (> 0; 1 before calibration).
  double temperature = 1.0;
  // Held-out metrics by name.
  std::vector<std::pair<std::string, double>> metrics;
  std::string notes;
  // As checked by Load.
  std::string weights_sha256;
};

// The network's view of one candidate.
struct ClassifierInput {
  // The candidate's points, 3xN camera frame, metres, N >= 1.
  Eigen::Matrix3Xd points_in_camera;
  // The support plane's unit normal in the camera frame, if there is one.
  std::optional<Eigen::Vector3d> up_in_camera;
  // Share of the candidate's outline on the image border, in [0, 1]
  // (Candidate::border_share); networks without border_input ignore it.
  double border_share = 0.0;
};

struct ClassScores {
  // Calibrated probabilities, summing to 1, by class index.
  std::array<double, kNumClasses> probability{};
  // The most probable class and its probability.
  int best = kNoneClass;
  double best_probability = 0.0;
  // The most probable of the six categories and its probability (also
  // when `best` is none).
  Category best_category = Category::kBottle;
  double best_category_probability = 0.0;
};

class ObjectClassifier {
 public:
  // A freshly initialised network (deterministic for the seed).
  ObjectClassifier(const ClassifierArchitecture& architecture, uint64_t seed);
  ~ObjectClassifier();
  ObjectClassifier(ObjectClassifier&&) noexcept;
  ObjectClassifier& operator=(ObjectClassifier&&) noexcept;

  // Loads <dir>/manifest.json and the weights it names. Throws
  // std::runtime_error naming the file when the manifest is missing or of
  // another format or version, or the weights' sha256 or a tensor's shape
  // does not match.
  static ObjectClassifier Load(const std::filesystem::path& dir);
  // Writes <dir>/weights.safetensors and <dir>/manifest.json atomically.
  void Save(const std::filesystem::path& dir, const ClassifierProvenance& provenance) const;

  const ClassifierArchitecture& architecture() const;
  const ClassifierProvenance& provenance() const;
  void set_temperature(double temperature);

  // Scores one candidate. Throws std::invalid_argument for an empty cloud.
  // Sets libtorch's (process-wide) thread count to one for the call:
  // calls must not overlap in time.
  ClassScores Classify(const ClassifierInput& input) const;
  // The scores of `logits` (kNumClasses of them) at this temperature.
  ClassScores ScoresFromLogits(const float* logits) const;

  // For this folder's training code only.
  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  explicit ObjectClassifier(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The default folder of the classifier under a models root: <root>/classify.
std::filesystem::path ClassifierModelDir(const std::filesystem::path& models_root);

}  // namespace gcasp
