// A NOCS frame's _meta.txt (io/nocs_dataset.h: ReadNocsMeta).
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "gcasp/io/nocs_dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = gcasp::fuzz::ScratchDir() / "0000_meta.txt";
  gcasp::fuzz::WriteFile(path, gcasp::fuzz::AsText(data, size));
  std::vector<std::string> problems;
  try {
    const std::vector<gcasp::NocsMetaEntry> entries = gcasp::ReadNocsMeta(path, &problems);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, path);
  }
  for (const std::string& problem : problems) {
    if (problem.find(path.string()) == std::string::npos) {
      std::fprintf(stderr, "problem does not name %s: %s\n", path.c_str(), problem.c_str());
      std::abort();
    }
  }
  return 0;
}
