#include "gcasp/core/frame.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace gcasp {
namespace {

constexpr int kWidth = 5;
constexpr int kHeight = 4;

RgbdFrame ValidFrame() {
  RgbdFrame frame;
  frame.name = "test/0000";
  frame.intrinsics = {.width = kWidth, .height = kHeight, .fx = 100.0, .fy = 100.0, .cx = 2.0, .cy = 1.5};
  frame.color = cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(1, 2, 3));
  frame.depth_m = cv::Mat(kHeight, kWidth, CV_32FC1, cv::Scalar(1.0f));
  frame.instance_ids = cv::Mat(kHeight, kWidth, CV_32SC1, cv::Scalar(kNoInstance));
  // Instance 0 at the top-left 2x2, instance 7 on the last row.
  frame.instance_ids(cv::Rect(0, 0, 2, 2)).setTo(0);
  frame.instance_ids.row(kHeight - 1).setTo(7);
  frame.instances = {{0, Category::kMug, "mug_model"}, {7, Category::kLaptop, ""}};
  return frame;
}

std::string CheckMessage(const RgbdFrame& frame) {
  try {
    frame.Check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RgbdFrameTest, ValidFramePasses) {
  EXPECT_NO_THROW(ValidFrame().Check());
  RgbdFrame no_colour = ValidFrame();
  no_colour.color = cv::Mat();
  EXPECT_NO_THROW(no_colour.Check());
}

TEST(RgbdFrameTest, CheckThrowsNamingTheImageWithTheWrongTypeOrSize) {
  struct Case {
    const char* field;
    cv::Mat RgbdFrame::*member;
    cv::Mat image;
  };
  const Case cases[] = {
      {"depth_m", &RgbdFrame::depth_m, cv::Mat(kHeight, kWidth, CV_64FC1, cv::Scalar(1.0))},
      {"depth_m", &RgbdFrame::depth_m, cv::Mat(kHeight, kWidth, CV_16UC1, cv::Scalar(1000))},
      {"depth_m", &RgbdFrame::depth_m, cv::Mat(kHeight + 1, kWidth, CV_32FC1, cv::Scalar(1.0f))},
      {"depth_m", &RgbdFrame::depth_m, cv::Mat()},
      {"instance_ids", &RgbdFrame::instance_ids, cv::Mat(kHeight, kWidth, CV_16UC1, cv::Scalar(0))},
      {"instance_ids", &RgbdFrame::instance_ids, cv::Mat(kHeight, kWidth - 1, CV_32SC1, cv::Scalar(0))},
      {"instance_ids", &RgbdFrame::instance_ids, cv::Mat()},
      {"color", &RgbdFrame::color, cv::Mat(kHeight, kWidth, CV_8UC4, cv::Scalar(0))},
      {"color", &RgbdFrame::color, cv::Mat(kHeight, kWidth, CV_8UC1, cv::Scalar(0))},
      {"color", &RgbdFrame::color, cv::Mat(kWidth, kHeight, CV_8UC3, cv::Scalar(0))},
  };
  for (const Case& c : cases) {
    RgbdFrame frame = ValidFrame();
    frame.*c.member = c.image;
    const std::string message = CheckMessage(frame);
    ASSERT_FALSE(message.empty()) << c.field << " " << c.image.rows << "x" << c.image.cols << " type " << c.image.type()
                                  << " accepted";
    EXPECT_NE(message.find(c.field), std::string::npos) << message;
  }
}

TEST(RgbdFrameTest, CheckValidatesTheIntrinsics) {
  RgbdFrame frame = ValidFrame();
  frame.intrinsics.fx = 0.0;
  EXPECT_NE(CheckMessage(frame).find("Intrinsics.fx"), std::string::npos);
  // Images that match each other but not the intrinsics are rejected.
  frame = ValidFrame();
  frame.intrinsics.width = kWidth + 1;
  EXPECT_FALSE(CheckMessage(frame).empty());
}

TEST(RgbdFrameTest, InstanceMask) {
  const RgbdFrame frame = ValidFrame();
  const cv::Mat mask_0 = frame.InstanceMask(0);
  ASSERT_EQ(mask_0.type(), CV_8UC1);
  ASSERT_EQ(mask_0.size(), cv::Size(kWidth, kHeight));
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      const bool in_0 = u < 2 && v < 2;
      const bool in_7 = v == kHeight - 1;
      EXPECT_EQ(mask_0.at<uint8_t>(v, u), in_0 ? 255 : 0) << u << "," << v;
      EXPECT_EQ(frame.InstanceMask(7).at<uint8_t>(v, u), in_7 ? 255 : 0) << u << "," << v;
      EXPECT_EQ(frame.InstanceMask(kNoInstance).at<uint8_t>(v, u), !in_0 && !in_7 ? 255 : 0);
    }
  }
  EXPECT_EQ(cv::countNonZero(frame.InstanceMask(0)), 4);
  EXPECT_EQ(cv::countNonZero(frame.InstanceMask(7)), kWidth);
  EXPECT_EQ(cv::countNonZero(frame.InstanceMask(3)), 0);
}

TEST(RgbdFrameTest, FindInstance) {
  const RgbdFrame frame = ValidFrame();
  const InstanceAnnotation* mug = frame.FindInstance(0);
  ASSERT_NE(mug, nullptr);
  EXPECT_EQ(mug, &frame.instances[0]);
  EXPECT_EQ(mug->category, Category::kMug);
  EXPECT_EQ(mug->model, "mug_model");
  const InstanceAnnotation* laptop = frame.FindInstance(7);
  ASSERT_NE(laptop, nullptr);
  EXPECT_EQ(laptop->category, Category::kLaptop);
  EXPECT_EQ(frame.FindInstance(1), nullptr);
  EXPECT_EQ(frame.FindInstance(kNoInstance), nullptr);
  EXPECT_EQ(RgbdFrame().FindInstance(0), nullptr);
}

TEST(ObjectPoseTest, MetricSizeIsScaleTimesNocsSize) {
  ObjectPose pose;
  pose.camera_from_object.scale = 0.25;
  pose.nocs_size = Eigen::Vector3d(0.4, 0.8, 0.2);
  EXPECT_EQ(pose.MetricSize(), Eigen::Vector3d(0.1, 0.2, 0.05));
}

}  // namespace
}  // namespace gcasp
