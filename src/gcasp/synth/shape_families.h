// Parametric shape families of the six NOCS categories, each with the
// intra-class variety of real objects, in the NOCS canonical axes:
//   y up for all;
//   mug: handle towards +x;
//   laptop: width along z, keyboard towards +x, hinge at the -x edge of the
//           base, the screen rising from it and leaning back towards -x;
//   camera: lens towards +x, width along z, grip on the +z side;
//   bottle, bowl, can: rotationally symmetric about y (bottles may be oval).
// (Checked against the NOCS models and mean shapes in ../shared; see
// tests/synth/shape_families_test.cc.) Shapes are signed-distance functions
// in metres at real-world sizes; MeshShape turns one into a NOCS-normalised
// watertight mesh.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gcasp/core/category.h"
#include "gcasp/core/nocs.h"
#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/synth/sdf_primitives.h"

namespace gcasp {

struct ShapeParameter {
  std::string name;  // e.g. "body_radius_m", "opening_angle_deg"
  double value = 0.0;
};

struct ProceduralShape {
  Category category = Category::kBottle;
  // The family's sub-type, e.g. "wine" (bottle), "barrel" (mug), "dslr".
  std::string variant;
  uint64_t seed = 0;
  // The drawn parameters, for the record (params.json, ground truth).
  std::vector<ShapeParameter> parameters;
  // Signed distance in the model frame: metres, the NOCS axes above.
  Sdf sdf;
  // A box containing the whole surface, model frame.
  Eigen::AlignedBox3d bounds;
};

// The variants of a category's family.
std::vector<std::string> ShapeVariants(Category category);

// Draws a shape of `category` (variant drawn too when empty, else the
// named one; throws std::invalid_argument for an unknown variant).
// Deterministic for (category, seed, variant).
ProceduralShape GenerateShape(Category category, uint64_t seed, const std::string& variant = "");

struct ShapeMeshOptions {
  // Marching-cubes grid points along the longest side; >= 32. 160 resolves
  // walls of 3 mm on a mug (~4 cells) and gives ~50-200k faces.
  int resolution = 160;
  // Simplify the marching-cubes mesh by edge collapse to at most this many
  // faces (0: keep all); 0 or >= 100. Edge collapse can make the mesh
  // self-intersect and takes seconds, so it is off by default.
  int max_faces = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct CanonicalShape {
  // The surface in the NOCS frame (box centred at the origin, diagonal 1),
  // closed and outward oriented.
  TriangleMesh mesh;
  // model (metres) -> NOCS; box_diagonal is the metric size of the shape.
  NocsNormalization normalization;
  // Signed distance in the NOCS frame (NOCS units), from the analytic SDF.
  Sdf sdf_nocs;
};

// Meshes a shape by narrow-band sampling and marching cubes, then
// normalises it to the NOCS frame (by the mesh's own bounding box).
CanonicalShape MeshShape(const ProceduralShape& shape, const ShapeMeshOptions& options = {});

}  // namespace gcasp
