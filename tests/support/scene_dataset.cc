#include "support/scene_dataset.h"

#include "gcasp/synth/scene_generator.h"

namespace gcasp::testing {

void WriteSmallSceneDataset(const std::filesystem::path& dir, const SmallSceneDataset& dataset) {
  std::filesystem::remove_all(dir);
  ShapeMeshOptions mesh;
  mesh.resolution = 64;
  const ShapePool pool = ShapePool::Generate(dataset.shapes_per_category, dataset.first_shape_seed, mesh);
  SceneDatasetOptions options;
  options.output_dir = dir;
  options.split = dataset.split;
  options.count = dataset.frames;
  options.seed = dataset.seed;
  options.scene.min_objects = options.scene.max_objects = dataset.objects;
  options.scene.max_distractors = dataset.max_distractors;
  GenerateSceneDataset(pool, options);
}

}  // namespace gcasp::testing
