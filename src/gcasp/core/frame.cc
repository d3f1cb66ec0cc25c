#include "gcasp/core/frame.h"

#include <stdexcept>
#include <string>

namespace gcasp {
namespace {

void CheckImage(const cv::Mat& image, const char* field, int type, const Intrinsics& intrinsics) {
  if (image.type() != type) {
    throw std::invalid_argument(std::string("RgbdFrame.") + field + " has OpenCV type " + std::to_string(image.type()) +
                                ", expected " + std::to_string(type));
  }
  if (image.cols != intrinsics.width || image.rows != intrinsics.height) {
    throw std::invalid_argument(std::string("RgbdFrame.") + field + " is " + std::to_string(image.cols) + "x" +
                                std::to_string(image.rows) + " but the intrinsics say " +
                                std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  }
}

}  // namespace

void RgbdFrame::Check() const {
  intrinsics.Check();
  CheckImage(depth_m, "depth_m", CV_32FC1, intrinsics);
  CheckImage(instance_ids, "instance_ids", CV_32SC1, intrinsics);
  if (!color.empty()) CheckImage(color, "color", CV_8UC3, intrinsics);
}

const InstanceAnnotation* RgbdFrame::FindInstance(int32_t instance_id) const {
  for (const InstanceAnnotation& instance : instances) {
    if (instance.instance_id == instance_id) return &instance;
  }
  return nullptr;
}

cv::Mat RgbdFrame::InstanceMask(int32_t instance_id) const { return instance_ids == instance_id; }

}  // namespace gcasp
