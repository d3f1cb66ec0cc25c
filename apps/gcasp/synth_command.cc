#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "commands.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/qa/contact_sheet.h"
#include "gcasp/qa/coverage_sheet.h"
#include "gcasp/synth/coverage.h"
#include "gcasp/synth/shape_library.h"

namespace gcasp {

std::function<int()> RegisterSynthCommand(CLI::App& app) {
  app.require_subcommand(1);
  // `synth scenes` lives in synth_scenes_command.cc; its action returns -1
  // when it was not the chosen subcommand.
  auto scenes_action = RegisterSynthScenesCommand(app);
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

  auto coverage = app.add_subcommand(
      "coverage", "Chamfer distance of each real object in the shared data to the nearest generated shape");
  struct CoverageFlags {
    CoverageOptions options;
    std::filesystem::path out = "outputs/coverage";
    std::vector<std::string> categories;
    std::vector<std::string> sources;
  };
  auto cf = std::make_shared<CoverageFlags>();
  coverage->add_option("--data", cf->options.data_dir, "Real data root (nocs/obj_models, ycb)")->capture_default_str();
  coverage->add_option("--out", cf->out, "Output folder: report.json, contact_sheet.png")->capture_default_str();
  coverage->add_option("--library", cf->options.library_dir,
                       "Shape library of `gcasp synth shapes` (default: generate the shapes here)");
  coverage->add_option("--count", cf->options.count_per_category, "Generated shapes per category")
      ->capture_default_str();
  coverage->add_option("--seed", cf->options.first_seed, "Seed of the first generated shape")->capture_default_str();
  coverage->add_option("--resolution", cf->options.resolution, "Marching-cubes resolution of generated shapes")
      ->capture_default_str();
  coverage->add_option("--samples", cf->options.num_samples, "Surface samples per shape")->capture_default_str();
  coverage->add_option("--coarse-samples", cf->options.num_coarse_samples, "Samples of the coarse ranking pass")
      ->capture_default_str();
  coverage->add_option("--candidates", cf->options.num_candidates, "Pairs of the coarse pass refined")
      ->capture_default_str();
  coverage->add_option("--yaw-step", cf->options.yaw_step_deg,
                       "Yaw sweep step (degrees) for categories not symmetric about y; 0: off")
      ->capture_default_str();
  coverage->add_option("--categories", cf->categories, "Categories of real objects (default: all)");
  coverage->add_option("--sources", cf->sources, "Real sources among shapenet, real_scan, real_points, ycb (default: all)");
  coverage->add_option("--filter", cf->options.name_filter, "Only real objects whose name contains this");

  return [shapes, sf, coverage, cf, scenes_action]() {
    if (const int status = scenes_action(); status >= 0) return status;
    if (coverage->parsed()) {
      for (const std::string& name : cf->categories) cf->options.categories.push_back(ParseCategory(name));
      if (!cf->sources.empty()) {
        auto has = [&](const char* s) { return std::find(cf->sources.begin(), cf->sources.end(), s) != cf->sources.end(); };
        for (const std::string& s : cf->sources) {
          if (s != "shapenet" && s != "real_scan" && s != "real_points" && s != "ycb") {
            throw std::invalid_argument("--sources: unknown source '" + s + "'");
          }
        }
        cf->options.use_shapenet = has("shapenet");
        cf->options.use_real_scans = has("real_scan");
        cf->options.use_real_points = has("real_points");
        cf->options.use_ycb = has("ycb");
      }
      const CoverageResult result = RunCoverage(cf->options);
      WriteTextAtomically(cf->out / "report.json", CoverageReportJson(result, cf->options));
      WriteImageAtomically(cf->out / "contact_sheet.png", MakeCoverageSheet(result));
      for (const CoverageMatch& m : result.matches) {
        std::printf("%-44s %-7s %-12s %8.3f (%.3f + %.3f)  %s\n", m.name.c_str(),
                    std::string(Name(m.category)).c_str(), m.source.c_str(), m.chamfer * 1e3,
                    m.real_to_generated * 1e3, m.generated_to_real * 1e3, m.model_id.c_str());
      }
      std::cout << result.matches.size() << " real objects; report in " << cf->out.string() << "\n";
      return 0;
    }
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
