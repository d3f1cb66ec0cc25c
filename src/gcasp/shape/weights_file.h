// Internal to gcasp's libtorch code (shape/ and segment/): a trained network's weights file, a safetensors file
// of float32 tensors (core/tensor_file.h), read and written as both model loaders do. Includes torch: never
// include it from a public header.
#pragma once

#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gcasp {

// A network's tensors by name; read into in place.
using NamedTensors = std::vector<std::pair<std::string, torch::Tensor>>;

// Every tensor of `module` by name: its parameters, then its buffers (batch
// norms' statistics and step counters), as a training checkpoint holds them.
NamedTensors ModuleTensors(const torch::nn::Module& module);
// Its float32 ones, as a weights file holds them: BatchNorm's int64 step
// counters (num_batches_tracked) are read only without a momentum, and
// gcasp's networks have one.
NamedTensors ModuleWeights(const torch::nn::Module& module);

// Checks that `weights` exists and has the manifest's `sha256`, then reads it (ReadWeights). Throws
// std::runtime_error naming the file.
void LoadWeightsFile(const std::filesystem::path& weights, const std::string& sha256, const NamedTensors& tensors);

// Copies every tensor of `tensors` from the safetensors file `weights`. Throws std::runtime_error naming the file
// when it is not a safetensors file of finite float32 tensors (ReadTensorFile), lacks a tensor, holds one of
// another shape or one that `tensors` has not. The part of LoadWeightsFile after the checksum.
void ReadWeights(const std::filesystem::path& weights, const NamedTensors& tensors);

// Writes `tensors` (float32) as the safetensors file `weights`, atomically. Throws FileWriteError.
void SaveWeights(const std::filesystem::path& weights, const NamedTensors& tensors);

// Rewrites the libtorch archive `archive` (the weights.pt of model manifests before version 2) as the safetensors
// file `weights`, every tensor as stored, in the archive's order (BatchNorm's int64 step counters, named
// *.num_batches_tracked, left out: not weights). For `gcasp model upgrade`: libtorch's importer
// parses the archive, a TorchScript parser among its steps, so only for the user's own files. Throws
// std::runtime_error naming `archive` when it is not a libtorch archive of float32 tensors.
void ConvertLibtorchWeights(const std::filesystem::path& archive, const std::filesystem::path& weights);

}  // namespace gcasp
