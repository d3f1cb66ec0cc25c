// A NOCS frame's PNG images (io/nocs_dataset.h, io/image_io.h): the input is the file; it is read as colour,
// depth, mask and coord map at the size its header declares (the size a camera's intrinsics would have to
// give), and once at another size, which must be refused before decoding.
#include <cstdint>
#include <opencv2/core.hpp>

#include "fuzz_util.h"
#include "gcasp/io/image_io.h"
#include "gcasp/io/nocs_dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = gcasp::fuzz::ScratchDir() / "0000_image.png";
  gcasp::fuzz::WriteFile(path, gcasp::fuzz::AsText(data, size));
  cv::Size declared;
  try {
    declared = gcasp::ReadImageSize(path);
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
  // Within the fuzzer's memory: a 4096 x 4096 coord map as floats is ~200 MB; larger declared sizes are only
  // checked against kMaxImagePixels.
  const int64_t pixels = static_cast<int64_t>(declared.width) * declared.height;
  if (pixels <= int64_t{1} << 24) {
    read([&] { gcasp::ReadColorRgb(path, declared); });
    read([&] { gcasp::ReadNocsDepth(path, declared.width, declared.height); });
    read([&] { gcasp::ReadNocsMask(path, declared.width, declared.height); });
    read([&] { gcasp::ReadNocsCoord(path, declared.width, declared.height); });
  } else if (pixels > gcasp::kMaxImagePixels) {
    read([&] { gcasp::ReadImageUnchanged(path, declared, "image"); });
  }
  read([&] { gcasp::ReadImageUnchanged(path, cv::Size(declared.width + 1, declared.height), "image"); });
  return 0;
}
