#include "gcasp/segment/segment_examples.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gcasp/segment/primitive_labels.h"

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

SegmentExamples TwoExamples() {
  SegmentExamples data;
  data.yaw_steps = 3;
  data.num_primitives = 10;
  data.shape_models_sha256 = {{Category::kMug, "abc"}, {Category::kCan, "def"}};
  data.data_command = "gcasp synth scenes --seed 1";
  for (int i = 0; i < 2; ++i) {
    SegmentExample e;
    e.frame = "CAMERA/train/00000/000" + std::to_string(i);
    e.instance_id = 3 + i;
    e.category = i == 0 ? Category::kMug : Category::kCan;
    e.symmetric = i == 1;
    e.points_in_camera = Eigen::Matrix3Xf::Random(3, 5 + i);
    if (i == 0) e.up_in_camera = Eigen::Vector3f(0.0f, -0.6f, -0.8f);
    e.labels.resize(3, 5 + i);
    for (int k = 0; k < 3; ++k) {
      for (int p = 0; p < 5 + i; ++p) e.labels(k, p) = static_cast<int16_t>(p == 0 ? kDustLabel : (p + k) % 10);
    }
    data.examples.push_back(e);
  }
  return data;
}

fs::path TempPath(const std::string& name) { return fs::temp_directory_path() / ("gcasp_segment_" + name); }

TEST(SegmentExamples, RoundTripExactly) {
  const SegmentExamples data = TwoExamples();
  const fs::path path = TempPath("roundtrip.bin");
  WriteSegmentExamples(path, data);
  const SegmentExamples back = ReadSegmentExamples(path);
  EXPECT_EQ(back.yaw_steps, 3);
  EXPECT_EQ(back.num_primitives, 10);
  EXPECT_EQ(back.shape_models_sha256, data.shape_models_sha256);
  EXPECT_EQ(back.data_command, data.data_command);
  ASSERT_EQ(back.examples.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.examples[i].frame, data.examples[i].frame);
    EXPECT_EQ(back.examples[i].instance_id, data.examples[i].instance_id);
    EXPECT_EQ(back.examples[i].category, data.examples[i].category);
    EXPECT_EQ(back.examples[i].symmetric, data.examples[i].symmetric);
    EXPECT_EQ(back.examples[i].points_in_camera, data.examples[i].points_in_camera);
    EXPECT_EQ(back.examples[i].labels, data.examples[i].labels);
    EXPECT_EQ(back.examples[i].up_in_camera, data.examples[i].up_in_camera);
  }
  fs::remove(path);
}

TEST(SegmentExamples, ATruncatedOrForeignFileIsRefusedNamingIt) {
  const fs::path path = TempPath("truncated.bin");
  WriteSegmentExamples(path, TwoExamples());
  fs::resize_file(path, fs::file_size(path) - 7);
  try {
    ReadSegmentExamples(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("truncated"));
  }
  std::ofstream(path, std::ios::binary) << "GCSDF001 not these";
  EXPECT_THROW(ReadSegmentExamples(path), std::runtime_error);
  fs::remove(path);
  EXPECT_THROW(ReadSegmentExamples(path), std::runtime_error);
}

TEST(SegmentExamples, LabelsOutOfRangeAreRefused) {
  SegmentExamples data = TwoExamples();
  data.examples[1].labels(2, 3) = 10;  // num_primitives is 10
  const fs::path path = TempPath("range.bin");
  WriteSegmentExamples(path, data);
  EXPECT_THROW(ReadSegmentExamples(path), std::runtime_error);
  fs::remove(path);
}

TEST(SegmentExamples, AnOlderFileOrAnUpThatIsNotAUnitVectorIsRefused) {
  const fs::path path = TempPath("older.bin");
  WriteSegmentExamples(path, TwoExamples());
  {
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(7);
    file.put('1');  // GCSEG001
  }
  EXPECT_THAT([&] { ReadSegmentExamples(path); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("make it again with `gcasp segment examples`")));
  SegmentExamples data = TwoExamples();
  data.examples[0].up_in_camera = Eigen::Vector3f(0.0f, -1.0f, -1.0f);
  WriteSegmentExamples(path, data);
  EXPECT_THAT([&] { ReadSegmentExamples(path); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("example 0 has an up direction")));
  fs::remove(path);
}

TEST(SegmentExamples, WritingLabelsOfTheWrongShapeIsRefused) {
  SegmentExamples data = TwoExamples();
  data.examples[0].labels.resize(2, 5);
  EXPECT_THROW(WriteSegmentExamples(TempPath("shape.bin"), data), std::invalid_argument);
  EXPECT_FALSE(fs::exists(TempPath("shape.bin")));
}

}  // namespace
}  // namespace gcasp
