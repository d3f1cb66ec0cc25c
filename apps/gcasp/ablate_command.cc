// gcasp ablate: the estimator's ablations on one dataset (one pass over the
// frames, then every variant).
#include <set>
#include <sstream>

#include "commands.h"
#include "gcasp/core/logging.h"
#include "gcasp/pipeline/estimate_study.h"

namespace gcasp {

std::function<int()> RegisterAblateCommand(CLI::App& app) {
  struct Flags {
    EstimateStudyOptions options;
    ObjectEstimateOptions base;
    int heavy_frames = 10;
    std::string only;
  };
  auto flags = std::make_shared<Flags>();
  EstimateStudyOptions& o = flags->options;
  app.add_option("--data", o.dataset.data_dir, "NOCS-layout synthetic dataset root (with ground truth)")->required();
  app.add_option("--out", o.output_dir, "Output folder: study.md, study.json, <variant>.json")->required();
  app.add_option("--models", o.dataset.models_root, "Shape models root")->capture_default_str();
  app.add_option("--max-frames", o.dataset.max_frames, "Frames (0: all)")->capture_default_str();
  app.add_option("--heavy-frames", flags->heavy_frames, "Frames for the 1e6-descriptor variants")
      ->capture_default_str();
  app.add_option("--oracle-cache", o.dataset.oracle_cache, "z* cache file (default: <out>/oracle_latents.json)");
  app.add_option("--only", flags->only, "Comma-separated variant names (default: all)");
  app.add_option("--iterations", flags->base.shape.iterations, "Base variant: shape optimisation steps")
      ->capture_default_str();
  app.add_option("--lr", flags->base.shape.learning_rate, "Base variant: learning rate")->capture_default_str();
  app.add_option("--segmentation", o.dataset.segmentation_model,
                 "Segmentation network for the network-label rows (skipped when it has no manifest)")
      ->capture_default_str();
  app.add_option("--seed", o.dataset.seed, "Seed")->capture_default_str();
  return [flags]() -> int {
    EstimateStudyOptions options = flags->options;
    if (options.dataset.oracle_cache.empty()) options.dataset.oracle_cache = options.output_dir / "oracle_latents.json";
    const bool network = std::filesystem::exists(options.dataset.segmentation_model / "manifest.json");
    if (!network) {
      LOG(WARNING) << options.dataset.segmentation_model.string()
                   << ": no segmentation network; the network rows are left out";
    }
    std::vector<EstimateVariant> all = PaperAblations(flags->base, flags->heavy_frames, network);
    if (flags->only.empty()) {
      options.variants = std::move(all);
    } else {
      std::set<std::string> wanted;
      std::stringstream list(flags->only);
      for (std::string name; std::getline(list, name, ',');) wanted.insert(name);
      for (auto& v : all) {
        if (wanted.erase(v.name)) options.variants.push_back(std::move(v));
      }
      if (!wanted.empty()) throw std::invalid_argument("--only: unknown variant '" + *wanted.begin() + "'");
    }
    const EstimateStudyResult result = RunEstimateStudy(options);
    LOG(INFO) << "wrote " << (options.output_dir / "study.md").string() << " (" << result.variants.size()
              << " variants, " << result.num_objects << " objects, " << result.problems.size() << " problems)";
    return 0;
  };
}

}  // namespace gcasp
