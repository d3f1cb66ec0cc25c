#include <iostream>
#include <string>

#include "commands.h"
#include "flag_names.h"
#include "gcasp/core/logging.h"
#include "gcasp/io/dataset.h"
#include "gcasp/qa/inspect.h"

namespace gcasp {

std::function<int()> RegisterInspectCommand(CLI::App& app) {
  struct Flags {
    std::string data;
    InspectOptions options;
    bool no_point_clouds = false;
    bool no_overlay = false;
  };
  auto flags = std::make_shared<Flags>();
  app.add_option("--data", flags->data, "Dataset folder: NOCS layout or capture folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", flags->options.output_dir, "Output folder")->capture_default_str();
  app.add_option("--max-frames", flags->options.max_frames, "Inspect at most this many frames (0 = all)")
      ->capture_default_str();
  app.add_option("--min-points", flags->options.min_valid_points, "Flag instances with fewer valid depth points")
      ->capture_default_str();
  app.add_flag("--no-point-clouds", flags->no_point_clouds, "Do not write per-object PLY files");
  app.add_flag("--no-overlay", flags->no_overlay, "Do not write overlay.png");
  const FlagNames names = {{"InspectOptions.output_dir", "--out"},
                           {"InspectOptions.min_valid_points", "--min-points"},
                           {"InspectOptions.max_frames", "--max-frames"}};
  return SayingFlagErrors(names, [flags]() {
    flags->options.write_point_clouds = !flags->no_point_clouds;
    flags->options.write_overlay = !flags->no_overlay;
    const auto dataset = OpenDataset(flags->data);
    LOG(INFO) << dataset->Describe();
    const InspectSummary summary = InspectDataset(*dataset, flags->options);
    for (const FrameReport& frame : summary.frames) {
      if (!frame.ok) {
        std::cout << frame.name << ": FAILED: " << frame.error << "\n";
        continue;
      }
      std::cout << frame.name << ": " << frame.instances.size() << " instances, " << frame.num_ground_truth
                << " with ground truth, valid depth " << static_cast<int>(100 * frame.valid_depth_fraction) << "%\n";
      for (const InstanceReport& r : frame.instances) {
        std::cout << "  " << r.instance_id << " " << Name(r.category) << ": " << r.num_valid_points << "/"
                  << r.num_mask_pixels << " valid points, depth " << r.depth_min_m << ".." << r.depth_max_m << " m";
        if (r.gt_coord_depth_median_m) {
          constexpr double kMillimetresPerMetre = 1000.0;
          std::cout << ", GT vs depth median " << kMillimetresPerMetre * *r.gt_coord_depth_median_m << " mm";
        }
        std::cout << "\n";
      }
      for (const std::string& problem : frame.problems) std::cout << "  problem: " << problem << "\n";
    }
    std::cout << summary.frames.size() << " frames (" << summary.num_failed_frames << " failed), "
              << summary.num_instances << " instances; report in "
              << (flags->options.output_dir / "report.json").string() << "\n";
    if (summary.frames.empty() || summary.num_failed_frames == static_cast<int>(summary.frames.size())) {
      return kExitNothingRan;
    }
    return summary.num_failed_frames > 0 ? kExitSomeFailed : kExitAllDone;
  });
}

}  // namespace gcasp
