#include "gcasp/shape/weights_file.h"

#include <sstream>
#include <stdexcept>

#include "gcasp/core/file_util.h"

namespace gcasp {

void LoadWeightsFile(const std::filesystem::path& weights, const std::string& sha256, const NamedTensors& tensors) {
  if (!std::filesystem::exists(weights)) {
    throw std::runtime_error(weights.string() + ": weights file named by the manifest is missing");
  }
  const std::string actual = Sha256OfFile(weights);
  if (actual != sha256) {
    throw std::runtime_error(weights.string() + ": sha256 " + actual + " differs from the manifest's " + sha256);
  }
  ReadWeightsArchive(weights, tensors);
}

namespace {

// libtorch's message: c10::Error's without its backtrace; the others' (torch::jit::ErrorReport from the TorchScript
// parser of an archive's code/ files, std::exceptions of its zip reader) as they are.
std::string Message(const std::exception& e) {
  const auto* error = dynamic_cast<const c10::Error*>(&e);
  return error ? error->what_without_backtrace() : e.what();
}

}  // namespace

void ReadWeightsArchive(const std::filesystem::path& weights, const NamedTensors& tensors) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(weights.string());
  } catch (const std::exception& e) {
    throw std::runtime_error(weights.string() + ": not a libtorch archive: " + Message(e));
  }
  torch::NoGradGuard no_grad;
  for (const auto& [name, tensor] : tensors) {
    torch::Tensor stored;
    bool found = false;
    try {
      found = archive.try_read(name, stored);
    } catch (const std::exception& e) {
      throw std::runtime_error(weights.string() + ": tensor '" + name + "' unreadable: " + Message(e));
    }
    if (!found) throw std::runtime_error(weights.string() + ": tensor '" + name + "' missing");
    if (stored.sizes() != tensor.sizes() || stored.scalar_type() != tensor.scalar_type()) {
      std::ostringstream message;
      message << weights.string() << ": tensor '" << name << "' has shape " << stored.sizes() << " ("
              << stored.scalar_type() << "), the manifest's architecture needs " << tensor.sizes() << " ("
              << tensor.scalar_type() << ")";
      throw std::runtime_error(message.str());
    }
    tensor.copy_(stored);
  }
}

}  // namespace gcasp
