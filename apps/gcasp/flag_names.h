// The library's checks name the Options field at fault
// ("ReconstructOptions.max_frames must be >= 0"); a user knows the flags.
// Each command that reports such a message maps its fields to its flags.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace gcasp {

// Option field as the library's messages name it -> the flag that sets it.
using FlagNames = std::vector<std::pair<std::string, std::string>>;

// `message` with each field of `names` replaced by its flag; the longest
// field first, so that "ReconstructOptions.shard.count" is not taken for
// "ReconstructOptions.shard".
std::string WithFlagNames(std::string message, FlagNames names);

// `action`, with an option that fails its check (std::invalid_argument)
// logged in the flags' words and exit status kExitBadFlags.
std::function<int()> SayingFlagErrors(FlagNames names, std::function<int()> action);

// Exit statuses of the commands (README, "Exit statuses").
inline constexpr int kExitAllDone = 0;     // every frame (or item) done
inline constexpr int kExitNothingRan = 1;  // bad input, or no frame could be done
inline constexpr int kExitBadFlags = 2;    // a flag is missing, unknown or out of range
inline constexpr int kExitSomeFailed = 3;  // some frames failed, the rest are done
// Stopped by a signal: 128 + its number (130 for SIGINT, 143 for SIGTERM).

// Makes SIGINT and SIGTERM print what they interrupted and end the process
// (status 128 + signal). main() calls it for every command.
void SayWhenInterrupted();

// Makes SIGINT and SIGTERM ask the command to stop between frames
// (core/interrupt.h), with a message; a second one stops at once. For the
// commands whose loops ask (gcasp reconstruct).
void StopBetweenFramesOnSignals();

}  // namespace gcasp
