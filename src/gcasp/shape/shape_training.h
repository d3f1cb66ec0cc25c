// Training the shape model of one category as a variational auto-decoder
// (DualSDF, gCasp): each training shape has a latent (mean, log variance);
// z = mean + sigma * noise feeds both decoders, and the losses are
//   fine:    clamped L1 between g_f(z, x) and the sample's signed distance
//            (truncation 0.1, network units);
//   coarse:  clamped L1 between the spheres' smooth union and the t-shell
//            target |d| - t (t = 0.02): the coarse shape is a thin shell
//            around the surface, which spreads the spheres over it. Far from
//            the shell both sides clamp, so the loss only acts (one-sidedly)
//            where spheres reach points they should not, or fail to reach
//            the shell;
//   centres: mean squared excess of sphere centres beyond the bounding
//            ball (keeps unused spheres from drifting away);
//   KL:      the latents' divergence from N(0, I), with a small weight.
// Data: the shape library's sdf_samples.bin files (synth/shape_library.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gcasp/core/category.h"
#include "gcasp/shape/shape_model.h"

namespace gcasp {

struct ShapeTrainingOptions {
  // Shape library root (<library_dir>/<synset>/<model_id>/sdf_samples.bin).
  std::filesystem::path library_dir;
  Category category = Category::kBottle;
  // Use the shapes of the category with the `max_shapes` smallest seeds
  // (<= 0: all).
  int max_shapes = 0;
  ShapeModelArchitecture architecture;
  // Passes over the training shapes; >= 1.
  int epochs = 300;
  // Shapes per optimisation step; >= 1.
  int shapes_per_batch = 32;
  // Samples per shape and step for g_f (drawn 45 % near-coarse, 45 %
  // near-fine, 10 % uniform) and for g_c (half uniform, half near-coarse).
  int fine_points_per_shape = 1024;
  int coarse_points_per_shape = 512;
  // Adam learning rates of the networks and the latents; > 0. Both drop by
  // `lr_decay` at 60 % and again at 85 % of the epochs.
  double network_learning_rate = 5e-4;
  double latent_learning_rate = 3e-3;
  double lr_decay = 0.3;
  // Loss constants, network units (DualSDF's).
  double truncation = 0.1;
  double shell = 0.02;
  // Loss weights; >= 0.
  double coarse_weight = 1.0;
  double center_weight = 1.0;
  double kl_weight = 1e-5;
  // Seeds initialisation and every draw; the same seed and options give the
  // same model (with the same thread count).
  uint64_t seed = 0;
  // Checkpoint file; empty: none. An existing checkpoint of the same
  // options is resumed; one of other options is refused.
  std::filesystem::path checkpoint_path;
  // Write the checkpoint after every this many epochs (and at the end); >= 1.
  int checkpoint_every_epochs = 10;
  // Stop (after checkpointing) once this many epochs ran in this call
  // (<= 0: no limit); the next call resumes. For sessions with a time limit.
  int max_epochs_this_run = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ShapeTrainingEpoch {
  int epoch = 0;  // 1-based
  double fine_loss = 0.0, coarse_loss = 0.0, center_loss = 0.0, kl = 0.0;
  double seconds = 0.0;  // wall time of the epoch
};

struct ShapeTrainingResult {
  ShapeModel model;
  // Every epoch of this call (resumed epochs are not repeated).
  std::vector<ShapeTrainingEpoch> epochs;
  int epochs_done = 0;    // in total, including resumed ones
  bool finished = false;  // epochs_done == options.epochs
  double seconds = 0.0;   // total training wall time, including resumed runs
  int resumed_from_epoch = 0;
  // Points through g_f per second in this call.
  double fine_points_per_second = 0.0;
};

// Called after every epoch (for progress); may be empty.
using EpochCallback = std::function<void(const ShapeTrainingEpoch&, int total_epochs)>;

// The shape ids of a category in a library that have every file of
// `required` (e.g. sdf_samples.bin, model.obj), ordered by seed (the id's
// last "-<seed>"), at most `max_shapes` (<= 0: all); empty when none.
std::vector<std::string> ListLibraryShapes(const std::filesystem::path& library_dir, Category category, int max_shapes,
                                           const std::vector<std::string>& required);

// The training shape ids of a category in a library, by seed (throws
// std::runtime_error naming the folder when there are none).
std::vector<std::string> FindTrainingShapes(const std::filesystem::path& library_dir, Category category,
                                            int max_shapes);

// Trains (or resumes). Throws std::runtime_error naming the file for bad
// data or a checkpoint of other options.
ShapeTrainingResult TrainShapeModel(const ShapeTrainingOptions& options, const EpochCallback& on_epoch = {});

}  // namespace gcasp
