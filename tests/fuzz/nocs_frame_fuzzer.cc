// A whole NOCS frame through NocsDataset::ReadFrame: valid 640x480 colour, depth and mask images with
// instances 1 and 2; the input is split (FuzzedDataProvider) into the frame's _meta.txt and its ground-truth
// JSON (gts/val/results_val_00000_0000.json).
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "fuzz_util.h"
#include "gcasp/io/nocs_dataset.h"

namespace {

constexpr const char* kFrame = "CAMERA/val/00000/0000";

const std::filesystem::path& Root() {
  static const std::filesystem::path root = [] {
    const std::filesystem::path dir = gcasp::fuzz::ScratchDir() / "nocs";
    const std::filesystem::path prefix = dir / kFrame;
    std::filesystem::create_directories(prefix.parent_path());
    std::filesystem::create_directories(dir / "gts" / "val");
    cv::Mat color(480, 640, CV_8UC3, cv::Scalar(90, 120, 150));
    cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(900));
    cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(255));
    mask(cv::Rect(100, 100, 50, 40)).setTo(1);
    mask(cv::Rect(300, 200, 60, 60)).setTo(2);
    cv::imwrite(prefix.string() + "_color.png", color);
    cv::imwrite(prefix.string() + "_depth.png", depth);
    cv::imwrite(prefix.string() + "_mask.png", mask);
    return dir;
  }();
  return root;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& root = Root();
  FuzzedDataProvider provider(data, size);
  const std::string meta = provider.ConsumeRandomLengthString();
  const std::string gt = provider.ConsumeRemainingBytesAsString();
  gcasp::fuzz::WriteFile(root / (std::string(kFrame) + "_meta.txt"), meta);
  gcasp::fuzz::WriteFile(gcasp::NocsGroundTruthPath(root, kFrame), gt);
  try {
    const gcasp::NocsDataset dataset(root, {.read_coord = false, .read_imperfect_mask = false});
    const gcasp::FrameData frame = dataset.ReadFrame(kFrame);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, root);
  }
  return 0;
}
