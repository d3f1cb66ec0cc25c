// A NOCS frame's PNG images (io/nocs_dataset.h, io/image_io.h): the input is the file; it is read as colour,
// depth, mask and coord map at the size it decodes to.
#include <cstdint>
#include <opencv2/core.hpp>

#include "fuzz_util.h"
#include "gcasp/io/image_io.h"
#include "gcasp/io/nocs_dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = gcasp::fuzz::ScratchDir() / "0000_image.png";
  gcasp::fuzz::WriteFile(path, gcasp::fuzz::AsText(data, size));
  int width = 0, height = 0;
  try {
    const cv::Mat image = gcasp::ReadImageUnchanged(path);
    width = image.cols;
    height = image.rows;
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, path);
    return 0;
  }
  auto read = [&](auto reader) {
    try {
      reader();
    } catch (const std::runtime_error& e) {
      gcasp::fuzz::CheckNamesFile(e, path);
    }
  };
  read([&] { gcasp::ReadColorRgb(path); });
  read([&] { gcasp::ReadNocsDepth(path, width, height); });
  read([&] { gcasp::ReadNocsMask(path, width, height); });
  read([&] { gcasp::ReadNocsCoord(path, width, height); });
  return 0;
}
