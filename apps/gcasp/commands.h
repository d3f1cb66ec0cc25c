// Subcommands of the gcasp executable. Each registers its flags on the
// parent app, parses them into the library's Options and calls a library
// function; no logic of its own.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace gcasp {

// Each returns the action to run when the subcommand was chosen; the action
// returns the process exit code.
std::function<int()> RegisterEvalCommand(CLI::App& app);
std::function<int()> RegisterInspectCommand(CLI::App& app);
std::function<int()> RegisterBenchCommand(CLI::App& app);
std::function<int()> RegisterSynthCommand(CLI::App& app);
// Adds `scenes` to the synth subcommand; the action returns -1 when not chosen.
std::function<int()> RegisterSynthScenesCommand(CLI::App& synth);
std::function<int()> RegisterRenderCommand(CLI::App& app);
std::function<int()> RegisterTrainCommand(CLI::App& app);
std::function<int()> RegisterShapeCommand(CLI::App& app);
std::function<int()> RegisterEstimateCommand(CLI::App& app);
std::function<int()> RegisterAblateCommand(CLI::App& app);
std::function<int()> RegisterSegmentCommand(CLI::App& app);
std::function<int()> RegisterReconstructCommand(CLI::App& app);
std::function<int()> RegisterReportCommand(CLI::App& app);
std::function<int()> RegisterModelCommand(CLI::App& app);
std::function<int()> RegisterInstancesCommand(CLI::App& app);

// A subcommand and its action; for a command with several, the action of
// the one chosen (exit code 1 when none was: require_subcommand prevents it).
using Subcommand = std::pair<CLI::App*, std::function<int()>>;
int RunChosen(const std::vector<Subcommand>& subcommands);

// The command line this process was started with (for manifests).
const std::string& CommandLine();
void SetCommandLine(int argc, char** argv);

}  // namespace gcasp
