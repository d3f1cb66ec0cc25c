// The report of a trained shape model (issue "generative shape model: must
// show"): chamfer distances of training shapes from their own latents, of
// held-out shapes and real objects by latent fitting, and of the mean shape;
// the consistency of g_c's spheres; pictures of all of it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "gcasp/shape/shape_eval.h"

namespace gcasp {

struct ShapeReportOptions {
  // The model folder (manifest.json, weights.safetensors).
  std::filesystem::path model_dir;
  // The shape library it was trained on (ground-truth meshes).
  std::filesystem::path library_dir;
  // A library of shapes not used in training (empty: skip held-out).
  std::filesystem::path held_out_dir;
  // Real data root with nocs/obj_models and ycb (empty or absent: skip).
  std::filesystem::path real_data_dir;
  // Where report.json, sheet.png and spheres.png go.
  std::filesystem::path output_dir;
  // Training shapes reconstructed from their latents; >= 0.
  int num_training = 30;
  // Held-out shapes fitted; >= 0.
  int num_held_out = 30;
  // Training latents over which sphere consistency is measured; >= 2.
  int num_consistency = 100;
  // Random shapes (latent Gaussian of the training codes) pictured; >= 0.
  int num_random = 7;
  // Library shapes used to find real objects' orientation (coverage); >= 1.
  int real_orientation_shapes = 60;
  ShapeEvalOptions eval;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ShapeReport {
  Category category = Category::kBottle;
  std::vector<ShapeReconstruction> training, held_out, mean_vs_held_out, real;
  SphereConsistency consistency;
  // Real objects not fitted, with why.
  std::vector<std::string> skipped;
};

// Runs everything and writes the files. One shape that fails is reported
// (its error) and the rest go on.
ShapeReport RunShapeReport(const ShapeReportOptions& options);

// A picture of spheres coloured by index (the same colour = the same
// semantic primitive in every picture), NOCS frame, like RenderThumbnail.
cv::Mat RenderSpheresThumbnail(const std::vector<Sphere>& spheres, int size = 192);

}  // namespace gcasp
