// `gcasp synth scenes`: synthetic tabletop RGB-D frames in the NOCS layout.
#include <iostream>
#include <optional>
#include <string>

#include "commands.h"
#include "gcasp/core/logging.h"
#include "gcasp/synth/scene_generator.h"

namespace gcasp {

std::function<int()> RegisterSynthScenesCommand(CLI::App& synth) {
  auto scenes = synth.add_subcommand("scenes", "Render synthetic tabletop RGB-D frames in the NOCS layout");
  struct Flags {
    SceneDatasetOptions options;
    std::string shapes;
    int pool = 16;
    std::optional<uint64_t> pool_seed;
    int pool_resolution = 128;
    bool no_noise = false;
  };
  auto f = std::make_shared<Flags>();
  scenes->add_option("--out", f->options.output_dir, "Dataset root to write")->capture_default_str();
  scenes->add_option("--count", f->options.count, "Frames to render")->capture_default_str();
  scenes->add_option("--seed", f->options.seed, "Seed (the dataset is a function of it)")->capture_default_str();
  scenes->add_option("--split", f->options.split, "Split name: train, val or test")->capture_default_str();
  scenes->add_option("--shapes", f->shapes, "Shape library from `gcasp synth shapes` (default: generate a pool)");
  scenes->add_option("--pool", f->pool, "Without --shapes: shapes generated per category")->capture_default_str();
  scenes->add_option("--pool-seed", f->pool_seed,
                     "Without --shapes: the pool's first shape seed (default 1000 x --seed; 0 with --pool <= 200: "
                     "the bundled shape models' training shapes)");
  scenes->add_option("--pool-resolution", f->pool_resolution, "Without --shapes: their marching-cubes resolution")
      ->capture_default_str();
  scenes->add_option("--max-objects", f->options.scene.max_objects, "Category objects per frame (at most)")
      ->capture_default_str();
  scenes->add_option("--max-distractors", f->options.scene.max_distractors, "Distractors per frame (at most)")
      ->capture_default_str();
  scenes->add_flag("--household-distractors", f->options.scene.household_distractors,
                   "Distractors also from everyday things: books, phones, pens, boxes, plates, two-part shapes");
  scenes->add_option("--touching", f->options.scene.touching_probability, "Share of objects placed touching another")
      ->capture_default_str();
  scenes->add_option("--lying", f->options.scene.lying_probability, "Share of objects lying on their side")
      ->capture_default_str();
  scenes->add_option("--tilted", f->options.scene.tilted_probability, "Share of objects tilted 10-35 degrees")
      ->capture_default_str();
  scenes->add_option("--frames-per-scene", f->options.frames_per_scene, "Frames per scene folder")
      ->capture_default_str();
  scenes->add_flag("--sequences", f->options.sequences,
                   "Each scene folder one static scene seen from a camera moving along an arc (with "
                   "camera_from_world per frame)");
  scenes
      ->add_option("--arc-step", f->options.scene.arc.step_deg,
                   "With --sequences: the azimuth step between frames, degrees (each scene 0.5-1 times it)")
      ->capture_default_str();
  scenes->add_flag("--no-sensor-noise", f->no_noise, "Noise-free, unquantised depth");
  scenes->add_flag("--clean-depth", f->options.write_clean_depth, "Also write <frame>_depth_clean.png (noise-free)");
  return [scenes, f]() {
    if (!scenes->parsed()) return -1;
    f->options.scene.sensor.enabled = !f->no_noise;
    f->options.Check();
    ShapeMeshOptions mesh;
    mesh.resolution = f->pool_resolution;
    const ShapePool pool = f->shapes.empty()
                               ? ShapePool::Generate(f->pool, f->pool_seed.value_or(f->options.seed * 1000), mesh)
                               : ShapePool::Load(f->shapes);
    const SceneDatasetSummary summary = GenerateSceneDataset(pool, f->options);
    std::cout << summary.num_frames << " frames (" << summary.num_failed << " failed";
    if (summary.num_locked > 0) std::cout << ", " << summary.num_locked << " left to another process that holds them";
    std::cout << "), " << summary.num_objects << " objects in " << summary.seconds << " s -> "
              << f->options.output_dir.string() << "\n";
    return summary.num_failed == 0 ? 0 : 1;
  };
}

}  // namespace gcasp
