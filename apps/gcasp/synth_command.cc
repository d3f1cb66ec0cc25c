#include <iostream>
#include <string>

#include "commands.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/qa/contact_sheet.h"
#include "gcasp/synth/shape_library.h"

namespace gcasp {

std::function<int()> RegisterSynthCommand(CLI::App& app) {
  app.require_subcommand(1);
  auto shapes = app.add_subcommand("shapes", "Generate procedural shapes: meshes, parameters, SDF samples");
  struct ShapeFlags {
    ShapeLibraryOptions options;
    std::vector<std::string> categories;
    bool no_sdf = false;
    bool no_check = false;
    int sheet = 48;
  };
  auto sf = std::make_shared<ShapeFlags>();
  shapes->add_option("--out", sf->options.output_dir, "Output folder (NOCS obj_models/<split> layout)")
      ->capture_default_str();
  shapes->add_option("--count", sf->options.count_per_category, "Shapes per category")->capture_default_str();
  shapes->add_option("--seed", sf->options.first_seed, "Seed of the first shape")->capture_default_str();
  shapes->add_option("--categories", sf->categories, "Categories (default: all six)");
  shapes->add_option("--resolution", sf->options.mesh.resolution, "Marching-cubes resolution")->capture_default_str();
  shapes->add_flag("--no-sdf", sf->no_sdf, "Do not write SDF samples");
  shapes->add_flag("--no-check", sf->no_check, "Skip the CGAL mesh checks");
  shapes->add_option("--contact-sheet", sf->sheet, "Shapes per category on contact_sheet_<category>.png (0: none)")
      ->capture_default_str();

  return [shapes, sf]() {
    if (shapes->parsed()) {
      if (!sf->categories.empty()) {
        sf->options.categories.clear();
        for (const std::string& name : sf->categories) sf->options.categories.push_back(ParseCategory(name));
      }
      sf->options.write_sdf_samples = !sf->no_sdf;
      sf->options.check_meshes = !sf->no_check;
      const std::vector<ShapeRecord> records = GenerateShapeLibrary(sf->options);
      int failed = 0;
      for (const ShapeRecord& r : records) failed += r.error.empty() ? 0 : 1;
      if (sf->sheet > 0) {
        for (Category category : sf->options.categories) {
          const auto path = sf->options.output_dir / ("contact_sheet_" + std::string(Name(category)) + ".png");
          WriteImageAtomically(path, MakeShapeLibrarySheet(sf->options.output_dir, category, sf->sheet));
        }
      }
      std::cout << records.size() << " shapes (" << failed << " failed) in " << sf->options.output_dir.string()
                << "\n";
      return failed == 0 ? 0 : 1;
    }
    return 1;
  };
}

}  // namespace gcasp
