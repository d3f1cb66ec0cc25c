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

namespace {

Subcommand AddShapes(CLI::App& app) {
  struct Flags {
    ShapeLibraryOptions options;
    std::vector<std::string> categories;
    bool no_sdf = false;
    bool no_check = false;
    int sheet = 48;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("shapes", "Generate procedural shapes: meshes, parameters, SDF samples");
  sub->add_option("--out", f->options.output_dir, "Output folder (NOCS obj_models/<split> layout)")
      ->capture_default_str();
  sub->add_option("--count", f->options.count_per_category, "Shapes per category")->capture_default_str();
  sub->add_option("--seed", f->options.first_seed, "Seed of the first shape")->capture_default_str();
  sub->add_option("--categories", f->categories, "Categories (default: all six)");
  sub->add_option("--resolution", f->options.mesh.resolution, "Marching-cubes resolution")->capture_default_str();
  sub->add_flag("--no-sdf", f->no_sdf, "Do not write SDF samples");
  sub->add_flag("--no-check", f->no_check, "Skip the CGAL mesh checks");
  sub->add_option("--contact-sheet", f->sheet, "Shapes per category on contact_sheet_<category>.png (0: none)")
      ->capture_default_str();
  return {sub, [f] {
            if (!f->categories.empty()) {
              f->options.categories.clear();
              for (const std::string& name : f->categories) f->options.categories.push_back(ParseCategory(name));
            }
            f->options.write_sdf_samples = !f->no_sdf;
            f->options.check_meshes = !f->no_check;
            const std::vector<ShapeRecord> records = GenerateShapeLibrary(f->options);
            int failed = 0;
            for (const ShapeRecord& r : records) failed += r.error.empty() ? 0 : 1;
            if (f->sheet > 0) {
              for (Category category : f->options.categories) {
                const auto path = f->options.output_dir / ("contact_sheet_" + std::string(Name(category)) + ".png");
                WriteImageAtomically(path, MakeShapeLibrarySheet(f->options.output_dir, category, f->sheet));
              }
            }
            std::cout << records.size() << " shapes (" << failed << " failed) in " << f->options.output_dir.string()
                      << "\n";
            return failed == 0 ? 0 : 1;
          }};
}

// --sources into the options' switches; throws std::invalid_argument for an unknown source.
void SetCoverageSources(const std::vector<std::string>& sources, CoverageOptions* options) {
  if (sources.empty()) return;
  for (const std::string& s : sources) {
    if (s != "shapenet" && s != "real_scan" && s != "real_points" && s != "ycb") {
      throw std::invalid_argument("--sources: unknown source '" + s + "'");
    }
  }
  auto has = [&](const char* s) { return std::find(sources.begin(), sources.end(), s) != sources.end(); };
  options->use_shapenet = has("shapenet");
  options->use_real_scans = has("real_scan");
  options->use_real_points = has("real_points");
  options->use_ycb = has("ycb");
}

Subcommand AddCoverage(CLI::App& app) {
  struct Flags {
    CoverageOptions options;
    std::filesystem::path out = "outputs/coverage";
    std::vector<std::string> categories;
    std::vector<std::string> sources;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "coverage", "Chamfer distance of each real object in the shared data to the nearest generated shape");
  CoverageOptions& o = f->options;
  sub->add_option("--data", o.data_dir, "Real data root (nocs/obj_models, ycb)")->capture_default_str();
  sub->add_option("--out", f->out, "Output folder: report.json, contact_sheet.png")->capture_default_str();
  sub->add_option("--library", o.library_dir,
                  "Shape library of `gcasp synth shapes` (default: generate the shapes here)");
  sub->add_option("--count", o.count_per_category, "Generated shapes per category")->capture_default_str();
  sub->add_option("--seed", o.first_seed, "Seed of the first generated shape")->capture_default_str();
  sub->add_option("--resolution", o.resolution, "Marching-cubes resolution of generated shapes")->capture_default_str();
  sub->add_option("--samples", o.num_samples, "Surface samples per shape")->capture_default_str();
  sub->add_option("--coarse-samples", o.num_coarse_samples, "Samples of the coarse ranking pass")
      ->capture_default_str();
  sub->add_option("--candidates", o.num_candidates, "Pairs of the coarse pass refined")->capture_default_str();
  sub->add_option("--yaw-step", o.yaw_step_deg, "Yaw sweep step (degrees) for categories not symmetric about y; 0: off")
      ->capture_default_str();
  sub->add_option("--categories", f->categories, "Categories of real objects (default: all)");
  sub->add_option("--sources", f->sources, "Real sources among shapenet, real_scan, real_points, ycb (default: all)");
  sub->add_option("--filter", o.name_filter, "Only real objects whose name contains this");
  return {sub, [f] {
            for (const std::string& name : f->categories) f->options.categories.push_back(ParseCategory(name));
            SetCoverageSources(f->sources, &f->options);
            const CoverageResult result = RunCoverage(f->options);
            WriteTextAtomically(f->out / "report.json", CoverageReportJson(result, f->options));
            WriteImageAtomically(f->out / "contact_sheet.png", MakeCoverageSheet(result));
            for (const CoverageMatch& m : result.matches) {
              std::printf("%-44s %-7s %-12s %8.3f (%.3f + %.3f)  %s\n", m.name.c_str(),
                          std::string(Name(m.category)).c_str(), m.source.c_str(), m.chamfer * 1e3,
                          m.real_to_generated * 1e3, m.generated_to_real * 1e3, m.model_id.c_str());
            }
            std::cout << result.matches.size() << " real objects; report in " << f->out.string() << "\n";
            return 0;
          }};
}

}  // namespace

std::function<int()> RegisterSynthCommand(CLI::App& app) {
  app.require_subcommand(1);
  // `synth scenes` lives in synth_scenes_command.cc; its action returns -1
  // when it was not the chosen subcommand.
  auto scenes_action = RegisterSynthScenesCommand(app);
  const std::vector<Subcommand> subcommands = {AddShapes(app), AddCoverage(app)};
  return [scenes_action, subcommands] {
    if (const int status = scenes_action(); status >= 0) return status;
    return RunChosen(subcommands);
  };
}

}  // namespace gcasp
