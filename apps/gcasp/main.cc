// gcasp: category-level object shape and pose estimation with semantic
// primitives, and the tools around it.
#include <malloc.h>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "flag_names.h"
#include "gcasp/core/logging.h"

namespace gcasp {
namespace {
std::string command_line;
}  // namespace

int RunChosen(const std::vector<Subcommand>& subcommands) {
  for (const auto& [sub, action] : subcommands) {
    if (sub->parsed()) return action();
  }
  return 1;
}

const std::string& CommandLine() { return command_line; }

void SetCommandLine(int argc, char** argv) {
  command_line = "gcasp";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool quote = arg.empty() || arg.find_first_of(" \t\"'$") != std::string::npos;
    command_line += " " + (quote ? "'" + arg + "'" : arg);
  }
}

}  // namespace gcasp

int main(int argc, char** argv) {
  // Keep freed memory in the heap instead of returning large blocks to the
  // kernel: per-frame images (and libtorch's tensors) are allocated over and
  // over, and fresh mmap'd pages cost a page fault and zeroing each time.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
  gcasp::SetCommandLine(argc, argv);
  CLI::App app{"gcasp: object-level scene reconstruction from RGB-D frames (gCasp, CoRL 2022)"};
  app.require_subcommand(1);
  int verbosity = 0;
  app.add_flag("-v,--verbose", verbosity, "More log output (repeat for more)");
  app.set_version_flag("--version", std::string("gcasp ") + GCASP_VERSION +
                                        (std::string(GCASP_GIT_DESCRIBE).empty()
                                             ? std::string()
                                             : std::string(" (configured from git ") + GCASP_GIT_DESCRIBE + ")"));

  std::vector<gcasp::Subcommand> commands;
  auto add = [&](const char* name, const char* description, auto register_fn) {
    CLI::App* sub = app.add_subcommand(name, description);
    commands.emplace_back(sub, register_fn(*sub));
  };
  add("reconstruct",
      "The whole job per frame: segment, estimate, mesh, export glTF/PLY, render against the depth; index.html",
      gcasp::RegisterReconstructCommand);
  add("report", "Rebuild summary.json, predictions.json and index.html of a reconstruct output (after shards)",
      gcasp::RegisterReportCommand);
  add("eval", "Score predictions against ground truth with the NOCS benchmark (mAP)", gcasp::RegisterEvalCommand);
  add("inspect", "Read a dataset (NOCS layout or capture folder) and report/visualise each object",
      gcasp::RegisterInspectCommand);
  add("bench", "Time a stage; prints one JSON object per line", gcasp::RegisterBenchCommand);
  add("render", "Render a dataset's objects (ground truth or predictions) against the observed depth; export glTF/PLY",
      gcasp::RegisterRenderCommand);
  add("synth", "Generate training data: procedural shapes and synthetic RGB-D scenes", gcasp::RegisterSynthCommand);
  add("train", "Train a network (shape: the shape model of a category; segment: the segmentation network)",
      gcasp::RegisterTrainCommand);
  add("estimate", "Shape, pose and size of every object of a NOCS-layout dataset (predictions for gcasp eval)",
      gcasp::RegisterEstimateCommand);
  add("ablate", "The estimator's ablations (shape source, descriptors, RANSAC, steps, label noise) on one dataset",
      gcasp::RegisterAblateCommand);
  add("segment", "Segmentation network tools (examples: training data; eval: accuracy)", gcasp::RegisterSegmentCommand);
  add("shape", "Shape model tools (report: measure and picture a trained model)", gcasp::RegisterShapeCommand);
  add("model", "Model folder tools (upgrade: older manifest versions to today's format)", gcasp::RegisterModelCommand);
  add("instances", "Objects of frames without masks (examples, train: the object classifier; eval: recall, accuracy)",
      gcasp::RegisterInstancesCommand);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a flag error exits kExitBadFlags, whatever CLI11's own code for it.
    const int code = app.exit(e);
    return code == 0 ? 0 : gcasp::kExitBadFlags;
  }
  gcasp::InitLogging(argv[0], verbosity);
  gcasp::SayWhenInterrupted();
  try {
    return gcasp::RunChosen(commands);
  } catch (const CLI::ParseError& e) {  // a flag's value found wrong when the command ran
    LOG(ERROR) << e.what();
    return gcasp::kExitBadFlags;
  } catch (const std::exception& e) {
    LOG(ERROR) << e.what();
    return gcasp::kExitNothingRan;
  }
}
