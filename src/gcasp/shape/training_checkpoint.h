// Internal to gcasp's libtorch code (shape/ and segment/): the training
// checkpoint both trainers write and resume. Includes torch: never include
// it from a public header.
//
// A checkpoint holds the model's tensors ("model.<name>"), the optimizer's
// state, a key of every option that determines the trained model, a
// progress counter (epochs or steps, under `counter_name`) and the training
// seconds so far. It is written atomically. A training run holds the
// checkpoint's lock (LockTrainingCheckpoint) from start to end.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gcasp/core/file_lock.h"

namespace gcasp {

using CheckpointTensors = std::vector<std::pair<std::string, torch::Tensor>>;

void SaveTrainingCheckpoint(const std::filesystem::path& path, const CheckpointTensors& tensors,
                            torch::optim::Optimizer& optimizer, int64_t options_key, const std::string& counter_name,
                            int64_t counter, double seconds);

// Loads a checkpoint into `tensors` (copied in place) and `optimizer`;
// returns its counter and seconds. Throws std::runtime_error naming the file
// when it is not a checkpoint of this kind, was made with other options
// (another key), or lacks a tensor or has one of another shape.
// Writes `archive` to `path` atomically through FileSink, so that a full disk
// is a FileWriteError naming `path` (torch's file writer names neither).
void SaveArchiveAtomically(const std::filesystem::path& path, torch::serialize::OutputArchive& archive);

// Takes the lock of a checkpoint, the file `<checkpoint>.lock` beside it,
// for one training run, and removes the temporaries a killed run left of
// the checkpoint. Throws std::runtime_error naming the lock file when
// another process holds it (two trainers on one checkpoint would overwrite
// each other's progress).
FileLock LockTrainingCheckpoint(const std::filesystem::path& checkpoint);

// The key a checkpoint keeps of the options that determine the trained
// model: FNV-1a of their JSON text, as every trainer writes it.
int64_t TrainingOptionsKey(std::string_view options_json);

// Appends `line` and a newline to the training log `path` (its folder
// made when missing). Throws FileWriteError naming the file.
void AppendTrainingLog(const std::filesystem::path& path, std::string_view line);

std::pair<int64_t, double> LoadTrainingCheckpoint(const std::filesystem::path& path, const CheckpointTensors& tensors,
                                                  torch::optim::Optimizer& optimizer, int64_t options_key,
                                                  const std::string& counter_name);

}  // namespace gcasp
