// A NOCS frame's annotation: the input is split (FuzzedDataProvider) into the frame's _meta.txt and its
// ground-truth JSON, read by ReadNocsMeta and ReadNocsGroundTruth as NocsDataset::ReadFrame does, for a frame
// whose mask holds instances 1 and 2 (the images: nocs_image_fuzzer; decoding 640x480 PNGs every run made a
// whole-frame target 100x slower).
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <set>
#include <string>

#include "fuzz_util.h"
#include "gcasp/io/nocs_dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path root = gcasp::fuzz::ScratchDir() / "nocs";
  const std::string name = "CAMERA/val/00000/0000";
  const std::filesystem::path meta_path = root / (name + "_meta.txt");
  const std::filesystem::path gt_path = gcasp::NocsGroundTruthPath(root, name);
  FuzzedDataProvider provider(data, size);
  gcasp::fuzz::WriteFile(meta_path, provider.ConsumeRandomLengthString());
  gcasp::fuzz::WriteFile(gt_path, provider.ConsumeRemainingBytesAsString());
  std::vector<std::string> problems;
  try {
    const std::vector<gcasp::NocsMetaEntry> meta = gcasp::ReadNocsMeta(meta_path, &problems);
    gcasp::RgbdFrame frame;
    frame.name = name;
    for (const gcasp::NocsMetaEntry& entry : meta) {
      const auto category = gcasp::CategoryFromId(entry.class_id);
      if ((entry.instance_id == 1 || entry.instance_id == 2) && category) {
        frame.instances.push_back({entry.instance_id, *category, entry.model});
      }
    }
    const std::vector<gcasp::ObjectPose> poses =
        gcasp::ReadNocsGroundTruth(gt_path, meta, std::set<int>{1, 2}, frame, &problems);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, root);
  }
  for (const std::string& problem : problems) {
    if (problem.find(root.string()) == std::string::npos) {
      std::fprintf(stderr, "problem does not name %s: %s\n", root.c_str(), problem.c_str());
      std::abort();
    }
  }
  return 0;
}
