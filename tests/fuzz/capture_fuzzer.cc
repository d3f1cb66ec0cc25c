// capture.json of a capture folder (io/capture.h): the index is the input; the folder holds small valid images
// (4x3) under the names the seeds use, so that frames that parse are read as well.
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "fuzz_util.h"
#include "gcasp/io/capture.h"

namespace {

const std::filesystem::path& Root() {
  static const std::filesystem::path root = [] {
    const std::filesystem::path dir = gcasp::fuzz::ScratchDir() / "capture";
    std::filesystem::create_directories(dir);
    cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(800));
    cv::Mat mask(3, 4, CV_8UC1, cv::Scalar(0));
    mask.at<uint8_t>(1, 1) = 1;
    mask.at<uint8_t>(1, 2) = 2;
    cv::Mat mask16;
    mask.convertTo(mask16, CV_16U);
    cv::Mat color(3, 4, CV_8UC3, cv::Scalar(10, 20, 30));
    cv::imwrite((dir / "depth.png").string(), depth);
    cv::imwrite((dir / "mask.png").string(), mask);
    cv::imwrite((dir / "mask16.png").string(), mask16);
    cv::imwrite((dir / "color.png").string(), color);
    cv::imwrite((dir / "color.jpg").string(), color);
    return dir;
  }();
  return root;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& root = Root();
  gcasp::fuzz::WriteFile(root / gcasp::CaptureDataset::kIndexFile, gcasp::fuzz::AsText(data, size));
  try {
    const gcasp::CaptureDataset dataset(root);
    for (size_t i = 0; i < dataset.NumFrames() && i < 4; ++i) {
      try {
        const gcasp::FrameData frame = dataset.ReadFrame(i);
      } catch (const std::runtime_error& e) {
        gcasp::fuzz::CheckNamesFile(e, root);
      }
    }
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, root / gcasp::CaptureDataset::kIndexFile);
  }
  return 0;
}
