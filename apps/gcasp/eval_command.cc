#include <iostream>
#include <string>

#include "commands.h"
#include "flag_names.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/eval/eval_input.h"
#include "gcasp/eval/map.h"

namespace gcasp {

std::function<int()> RegisterEvalCommand(CLI::App& app) {
  struct Flags {
    std::string input;
    std::string json;
    std::string iou = "legacy";
  };
  auto flags = std::make_shared<Flags>();
  app.add_option("--input", flags->input, "Frames of ground truth and predictions (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--json", flags->json, "Write the table as JSON here");
  app.add_option("--iou", flags->iou, "3D IoU formula: legacy (the reference's, as published tables) or exact")
      ->check(CLI::IsMember({"legacy", "exact"}));
  return [flags]() {
    MapOptions options;
    options.iou_mode = flags->iou == "exact" ? IouMode::kExact : IouMode::kLegacy;
    const std::vector<EvalFrame> frames = ReadEvalFrames(flags->input);
    size_t num_gt = 0, num_pred = 0;
    for (const EvalFrame& f : frames) num_gt += f.gt_categories.size(), num_pred += f.pred_categories.size();
    if (num_gt == 0) {
      LOG(ERROR) << flags->input << ": no ground truth in its " << frames.size() << " frames (" << num_pred
                 << " predictions): nothing to score. gcasp eval needs data with ground truth (NOCS gts/, or "
                    "gcasp's synthetic scenes); gcasp reconstruct's predictions.json has it only where the data has";
      return kExitNothingRan;
    }
    const MapResult result = ComputeMap(frames, options);
    std::cout << "NOCS benchmark, " << frames.size() << " frames, " << flags->iou << " 3D IoU (AP in %)\n"
              << MapResultToTable(result);
    if (!flags->json.empty()) {
      WriteTextAtomically(flags->json, MapResultToJson(result));
      LOG(INFO) << "wrote " << flags->json;
    }
    return 0;
  };
}

}  // namespace gcasp
