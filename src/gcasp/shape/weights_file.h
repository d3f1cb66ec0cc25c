// Internal to gcasp's libtorch code (shape/ and segment/): a trained
// network's weights file, read as both model loaders read it. Includes
// torch: never include it from a public header.
#pragma once

#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gcasp {

// A network's tensors by name, as saved; read into in place.
using NamedTensors = std::vector<std::pair<std::string, torch::Tensor>>;

// Checks that `weights` exists and has the manifest's `sha256`, then reads
// it (ReadWeightsArchive). Throws std::runtime_error naming the file.
void LoadWeightsFile(const std::filesystem::path& weights, const std::string& sha256, const NamedTensors& tensors);

// Copies every tensor of `tensors` from the libtorch archive `weights`.
// Throws std::runtime_error naming the file when it is not a libtorch
// archive, lacks a tensor or holds one of another shape. The part of
// LoadWeightsFile after the checksum (fuzzed on its own:
// tests/fuzz/weights_fuzzer.cc).
void ReadWeightsArchive(const std::filesystem::path& weights, const NamedTensors& tensors);

}  // namespace gcasp
