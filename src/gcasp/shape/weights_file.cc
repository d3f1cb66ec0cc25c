#include "gcasp/shape/weights_file.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/tensor_file.h"

namespace gcasp {
namespace fs = std::filesystem;

void LoadWeightsFile(const fs::path& weights, const std::string& sha256, const NamedTensors& tensors) {
  if (!fs::exists(weights)) {
    throw std::runtime_error(weights.string() + ": weights file named by the manifest is missing");
  }
  const std::string actual = Sha256OfFile(weights);
  if (actual != sha256) {
    throw std::runtime_error(weights.string() + ": sha256 " + actual + " differs from the manifest's " + sha256);
  }
  ReadWeights(weights, tensors);
}

namespace {

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::ostringstream text;
  text << c10::IntArrayRef(shape);
  return text.str();
}

}  // namespace

void ReadWeights(const fs::path& weights, const NamedTensors& tensors) {
  TensorFile file = ReadTensorFile(weights);
  std::map<std::string, StoredTensor*> stored;
  for (StoredTensor& tensor : file.tensors) stored[tensor.name] = &tensor;
  torch::NoGradGuard no_grad;
  for (const auto& [name, tensor] : tensors) {
    const auto it = stored.find(name);
    if (it == stored.end()) throw std::runtime_error(weights.string() + ": tensor '" + name + "' missing");
    StoredTensor& s = *it->second;
    if (c10::IntArrayRef(s.shape) != tensor.sizes()) {
      throw std::runtime_error(weights.string() + ": tensor '" + name + "' has shape " + ShapeText(s.shape) +
                               ", the manifest's architecture needs " + ShapeText(tensor.sizes().vec()));
    }
    if (!s.values.empty()) tensor.copy_(torch::from_blob(s.values.data(), tensor.sizes(), torch::kFloat32));
    stored.erase(it);
  }
  if (!stored.empty()) {
    throw std::runtime_error(weights.string() + ": tensor '" + stored.begin()->first +
                             "' is not part of the manifest's architecture");
  }
}

void SaveWeights(const fs::path& weights, const NamedTensors& tensors) {
  TensorFile file;
  for (const auto& [name, tensor] : tensors) {
    const torch::Tensor values = tensor.detach().to(torch::kCPU, torch::kFloat32).contiguous();
    StoredTensor& s = file.tensors.emplace_back();
    s.name = name;
    s.shape = values.sizes().vec();
    s.values.resize(values.numel());
    if (!s.values.empty()) std::memcpy(s.values.data(), values.data_ptr<float>(), s.values.size() * sizeof(float));
  }
  WriteTensorFileAtomically(weights, file);
}

namespace {

// libtorch's message: c10::Error's without its backtrace; the others' (torch::jit::ErrorReport from the TorchScript
// parser of an archive's code/ files, std::exceptions of its zip reader) as they are.
std::string Message(const std::exception& e) {
  const auto* error = dynamic_cast<const c10::Error*>(&e);
  return error ? error->what_without_backtrace() : e.what();
}

}  // namespace

void ConvertLibtorchWeights(const fs::path& archive_path, const fs::path& weights) {
  NamedTensors tensors;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(archive_path.string());
    for (const std::string& key : archive.keys()) {
      torch::Tensor tensor;
      if (!archive.try_read(key, tensor)) throw std::runtime_error("'" + key + "' is not a tensor");
      const bool step_counter = key.ends_with(".num_batches_tracked") && tensor.scalar_type() == torch::kInt64;
      if (step_counter) continue;  // BatchNorm's, not a weight (ModuleWeights)
      if (tensor.scalar_type() != torch::kFloat32) throw std::runtime_error("tensor '" + key + "' is not float32");
      tensors.emplace_back(key, tensor);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(archive_path.string() + ": not a libtorch archive of float32 tensors: " + Message(e));
  }
  SaveWeights(weights, tensors);
}

NamedTensors ModuleTensors(const torch::nn::Module& module) {
  NamedTensors tensors;
  for (const auto& item : module.named_parameters()) tensors.emplace_back(item.key(), item.value());
  for (const auto& item : module.named_buffers()) tensors.emplace_back(item.key(), item.value());
  return tensors;
}

NamedTensors ModuleWeights(const torch::nn::Module& module) {
  NamedTensors tensors = ModuleTensors(module);
  std::erase_if(tensors, [](const auto& named) { return named.second.scalar_type() != torch::kFloat32; });
  return tensors;
}

}  // namespace gcasp
