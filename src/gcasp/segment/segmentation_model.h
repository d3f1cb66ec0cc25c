// The part segmentation network (gCasp §3.2): labels each observed point of
// an object with one of its category model's N_c semantic primitives (g_c's
// spheres) or dust. One network serves all six categories: the category
// enters as a one-hot code. libtorch stays in this folder's .cc files.
//
// Input: `num_points` points drawn from the object's cloud (all of them
// when it has fewer, some twice) in the cloud frame of segment_input.h,
// with the architecture's axes.
// Output: N_c + 1 logits per point, the last one dust. Inference is
// deterministic: the same points give the same labels (a fixed-seed draw,
// batch norms frozen).
//
// Two architectures, chosen by measurement (docs/method.md, "Segmentation network"):
//   kPointNet: shared per-point MLPs, a max-pooled global feature, a
//              per-point head on [local features, global feature, category];
//   kEdgeConv: the same with its first layer an EdgeConv (DGCNN) over each
//              point's k nearest neighbours, so local geometry enters.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gcasp/core/category.h"
#include "gcasp/segment/segment_input.h"

namespace gcasp {

enum class SegmentationKind { kPointNet, kEdgeConv };
const char* Name(SegmentationKind kind);
// Throws std::invalid_argument listing the valid names.
SegmentationKind ParseSegmentationKind(const std::string& name);

struct SegmentationArchitecture {
  SegmentationKind kind = SegmentationKind::kPointNet;
  // Points per object; >= 16.
  int num_points = 1024;
  // N_c of the shape models whose spheres the labels name; >= 4.
  int num_primitives = 256;
  // Base width w: local features w and 2w, global 8w, head 4w and 2w; >= 8.
  int width = 32;
  // kEdgeConv: neighbours per point; in [2, 64].
  int neighbours = 16;
  // The cloud frame's axes (segment_input.h); kGravity networks take the
  // object's up direction with its points.
  CloudAxes axes = CloudAxes::kView;

  // Throws std::invalid_argument naming the field.
  void Check() const;
  bool operator==(const SegmentationArchitecture&) const = default;
};

// Where a network came from, saved beside its weights as manifest.json.
struct SegmentationProvenance {
  std::string training_command;
  std::string data_command;
  uint64_t seed = 0;
  int epochs = 0;
  int64_t steps = 0;
  double training_seconds = 0.0;
  // Held-out metrics by name (accuracy, dust precision/recall, ...).
  std::vector<std::pair<std::string, double>> metrics;
  // The sha256 of each category's shape model weights whose spheres the
  // labels were made from: labels mean nothing for other shape models.
  std::map<Category, std::string> shape_models_sha256;
  // The categories the network was trained on, each once, in Category
  // order; empty: all six. Segment refuses the others.
  std::vector<Category> categories;
  std::string notes;
  // As checked by Load (Save writes the sha256 of what it saves).
  std::string weights_sha256;
};

// Labels of the points the network saw.
struct PointLabels {
  // Per label, the column of the input cloud it belongs to.
  std::vector<int> source_index;
  // A primitive index in [0, N_c) or kDustLabel (segment/primitive_labels.h).
  std::vector<int> labels;
  // The softmax probability of each label, in (0, 1].
  std::vector<float> confidences;
};

class SegmentationModel {
 public:
  // A freshly initialised network (deterministic for the seed).
  SegmentationModel(const SegmentationArchitecture& architecture, uint64_t seed);
  ~SegmentationModel();
  SegmentationModel(SegmentationModel&&) noexcept;
  SegmentationModel& operator=(SegmentationModel&&) noexcept;

  // Loads <dir>/manifest.json and the weights it names. Throws
  // std::runtime_error naming the file when the manifest is missing or of
  // another format or version, the weights' sha256 differs from the
  // manifest's, or a tensor's shape does not match the architecture.
  static SegmentationModel Load(const std::filesystem::path& dir);
  // Writes <dir>/weights.safetensors and <dir>/manifest.json, each
  // atomically.
  void Save(const std::filesystem::path& dir, const SegmentationProvenance& provenance) const;

  const SegmentationArchitecture& architecture() const;
  const SegmentationProvenance& provenance() const;

  // Labels `num_points` points drawn from the object's cloud (3xN camera
  // frame, metres, N >= 1). A kGravity network turns the cloud so that
  // `up_in_camera` (the support plane's normal; null: AssumedUpInCamera())
  // is its -y; a kView network ignores it. Throws std::invalid_argument for an empty cloud
  // or a category the network was not trained on (provenance().categories).
  // Runs the network on one libtorch thread, so that the labels do not
  // depend on the process's thread count: it sets libtorch's (process-wide)
  // thread count for the call, so calls must not overlap in time.
  PointLabels Segment(Category category, const Eigen::Matrix3Xd& points_in_camera,
                      const Eigen::Vector3d* up_in_camera = nullptr) const;
  // Whether Segment labels this category (provenance().categories).
  bool Serves(Category category) const;

  // For the training code of this folder only.
  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  explicit SegmentationModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The default folder of the network under a models root: <root>/segment.
std::filesystem::path SegmentationModelDir(const std::filesystem::path& models_root);

}  // namespace gcasp
