#include "gcasp/io/capture.h"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gcasp/core/backproject.h"
#include "support/sdf_scene.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

class CaptureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir("capture");
    scene_ = testing::ExampleTabletop();
    testing::WriteExampleCapture(dir_, scene_, intrinsics_, 1);
  }
  void TearDown() override { fs::remove_all(dir_); }

  nlohmann::json Index() const {
    std::ifstream in(dir_ / "capture.json");
    return nlohmann::json::parse(in);
  }
  void WriteIndex(const nlohmann::json& j) const { std::ofstream(dir_ / "capture.json") << j.dump(); }

  fs::path dir_;
  testing::SdfScene scene_;
  Intrinsics intrinsics_ = {.width = 320, .height = 240, .fx = 300, .fy = 300, .cx = 160, .cy = 120};
};

TEST_F(CaptureTest, ReadsBackWhatTheSceneRendered) {
  const CaptureDataset dataset(dir_);
  ASSERT_EQ(dataset.NumFrames(), 1u);
  const FrameData data = dataset.ReadFrame(0);
  EXPECT_TRUE(data.problems.empty());
  EXPECT_NO_THROW(data.frame.Check());
  EXPECT_EQ(data.frame.intrinsics, intrinsics_);
  ASSERT_EQ(data.frame.instances.size(), 4u);
  const Sim3d camera_from_world = testing::LookAtTable(0.75, 40.0, -25.0);
  const Sim3d world_from_camera = camera_from_world.Inverse();
  for (size_t k = 0; k < scene_.objects().size(); ++k) {
    const testing::SceneObject& object = scene_.objects()[k];
    EXPECT_EQ(data.frame.instances[k].instance_id, object.instance_id);
    EXPECT_EQ(data.frame.instances[k].category, object.category);
    // Back-projected points lie on the object's surface: |SDF| is within the
    // millimetre quantisation of the depth (along the ray, so a bit more).
    const BackprojectedPoints points = BackprojectInstance(data.frame, object.instance_id);
    ASSERT_GT(points.points_in_camera.cols(), 100);
    double max_distance = 0.0;
    for (Eigen::Index i = 0; i < points.points_in_camera.cols(); ++i) {
      const double d =
          std::abs(scene_.ObjectDistance(k, world_from_camera * Eigen::Vector3d(points.points_in_camera.col(i))));
      max_distance = std::max(max_distance, d);
    }
    EXPECT_LT(max_distance, 0.0006) << Name(object.category);
  }
}

// world_from_camera is read as written (the example writes the camera it
// rendered from); a pose that scales or is not 4 rows of 4 names the field.
TEST_F(CaptureTest, TheCameraPoseIsReadAndCheckedWhereGiven) {
  const FrameData data = CaptureDataset(dir_).ReadFrame(0);
  ASSERT_TRUE(data.world_from_camera.has_value());
  const Sim3d world_from_camera = testing::LookAtTable(0.75, 40.0, -25.0).Inverse();
  EXPECT_LT((data.world_from_camera->ToMatrix() - world_from_camera.ToMatrix()).cwiseAbs().maxCoeff(), 1e-12);
  nlohmann::json j = Index();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      j["frames"][0]["world_from_camera"][r][c] = 2.0 * j["frames"][0]["world_from_camera"][r][c].get<double>();
  WriteIndex(j);
  std::string error = ErrorOf([&] { CaptureDataset{dir_}; });
  EXPECT_NE(error.find("capture.json: frames[0].world_from_camera scales by 2"), std::string::npos) << error;
  j["frames"][0]["world_from_camera"] = {1, 2, 3};
  WriteIndex(j);
  error = ErrorOf([&] { CaptureDataset{dir_}; });
  EXPECT_NE(error.find("frames[0].world_from_camera is not 4 rows of 4 numbers"), std::string::npos) << error;
  j["frames"][0].erase("world_from_camera");
  WriteIndex(j);
  EXPECT_FALSE(CaptureDataset(dir_).ReadFrame(0).world_from_camera.has_value());
}

TEST_F(CaptureTest, UnknownCategoryAndUnlistedMaskIdAreProblemsNotFailures) {
  nlohmann::json j = Index();
  j["frames"][0]["instances"][1]["category"] = "teapot";
  j["frames"][0]["instances"].erase(2);  // the bowl (id 3) is no longer listed
  WriteIndex(j);
  const FrameData data = CaptureDataset(dir_).ReadFrame(0);
  ASSERT_EQ(data.frame.instances.size(), 2u);
  EXPECT_EQ(data.frame.instances[0].instance_id, 1);
  EXPECT_EQ(data.frame.instances[1].instance_id, 4);
  ASSERT_EQ(data.problems.size(), 2u);
  EXPECT_NE(data.problems[0].find("instance 2: unknown category 'teapot'"), std::string::npos) << data.problems[0];
  EXPECT_NE(data.problems[1].find("mask id 3 has no instance entry"), std::string::npos) << data.problems[1];
}

TEST_F(CaptureTest, NonFiniteIntrinsicNamesTheField) {
  nlohmann::json j = Index();
  j["intrinsics"]["fy"] = -1.0;
  WriteIndex(j);
  const std::string error = ErrorOf([&] { CaptureDataset{dir_}; });
  EXPECT_NE(error.find("capture.json: intrinsics: Intrinsics.fy must be finite and > 0"), std::string::npos) << error;
  // JSON cannot hold NaN; a string in its place is named too.
  j["intrinsics"]["fy"] = "nan";
  WriteIndex(j);
  const std::string error2 = ErrorOf([&] { CaptureDataset{dir_}; });
  EXPECT_NE(error2.find("intrinsics.fy is missing or not a number"), std::string::npos) << error2;
}

TEST_F(CaptureTest, BadImagesNameTheFile) {
  const CaptureDataset dataset(dir_);
  cv::imwrite((dir_ / "depth/0000.png").string(), cv::Mat(240, 320, CV_8U, cv::Scalar(1)));
  std::string error = ErrorOf([&] { dataset.ReadFrame(0); });
  EXPECT_NE(error.find("depth/0000.png: depth must be 16-bit 1-channel"), std::string::npos) << error;
  EXPECT_NE(error.find("got 8-bit 1-channel"), std::string::npos) << error;
  cv::imwrite((dir_ / "depth/0000.png").string(), cv::Mat(100, 100, CV_16U, cv::Scalar(1)));
  error = ErrorOf([&] { dataset.ReadFrame(0); });
  EXPECT_NE(error.find("depth/0000.png: depth image is 100x100, expected 320x240"), std::string::npos) << error;
  cv::imwrite((dir_ / "depth/0000.png").string(), cv::Mat(240, 320, CV_16U, cv::Scalar(800)));
  fs::remove(dir_ / "mask/0000.png");
  error = ErrorOf([&] { dataset.ReadFrame(0); });
  EXPECT_NE(error.find("0000.png: file not found"), std::string::npos) << error;
}

TEST_F(CaptureTest, MalformedIndexNamesTheFile) {
  { std::ofstream(dir_ / "capture.json") << "{ not json"; }
  std::string error = ErrorOf([&] { CaptureDataset{dir_}; });
  EXPECT_NE(error.find("capture.json: invalid JSON"), std::string::npos) << error;
  nlohmann::json j = {{"frames", {{{"name", "a"}, {"depth", "d.png"}, {"mask", "m.png"}}}}};
  WriteIndex(j);
  error = ErrorOf([&] { CaptureDataset{dir_}; });
  EXPECT_NE(error.find("frames[0]: no intrinsics"), std::string::npos) << error;
}

TEST_F(CaptureTest, DepthScaleIsApplied) {
  nlohmann::json j = Index();
  j["depth_scale_m"] = 0.0005;  // half a millimetre per unit
  WriteIndex(j);
  const FrameData half = CaptureDataset(dir_).ReadFrame(0);
  j["depth_scale_m"] = 0.001;
  WriteIndex(j);
  const FrameData full = CaptureDataset(dir_).ReadFrame(0);
  cv::Mat ratio;
  cv::divide(half.frame.depth_m, full.frame.depth_m, ratio);
  double lo, hi;
  cv::minMaxLoc(ratio, &lo, &hi, nullptr, nullptr, full.frame.depth_m > 0);
  EXPECT_NEAR(lo, 0.5, 1e-6);
  EXPECT_NEAR(hi, 0.5, 1e-6);
}

TEST_F(CaptureTest, AFrameWithoutAMaskHasNoInstancesAndSaysWhy) {
  nlohmann::json j = Index();
  j["frames"][0].erase("mask");
  WriteIndex(j);
  const FrameData data = CaptureDataset(dir_).ReadFrame(0);
  EXPECT_TRUE(data.frame.instances.empty());
  EXPECT_NO_THROW(data.frame.Check());
  ASSERT_EQ(data.problems.size(), 1u);
  EXPECT_NE(data.problems[0].find("has no mask"), std::string::npos) << data.problems[0];
}

// Found with tests/fuzz/capture_fuzzer (UBSan, on a hand-written input): a float out of int's range (1e300) for an
// integer field was cast to int, undefined behaviour (UBSan aborts); a fraction was truncated silently.
TEST_F(CaptureTest, NonIntegerIntegersNameTheField) {
  const nlohmann::json original = Index();
  auto error_with = [&](const char* object, const char* key, double value) {
    nlohmann::json j = original;
    (object[0] ? j[object][key] : j[key]) = value;
    WriteIndex(j);
    return ErrorOf([&] { CaptureDataset{dir_}; });
  };
  std::string error = error_with("intrinsics", "width", 1e300);
  EXPECT_NE(error.find("capture.json: intrinsics.width = 1e+300 is not an integer"), std::string::npos) << error;
  error = error_with("intrinsics", "height", 240.5);
  EXPECT_NE(error.find("capture.json: intrinsics.height = 240.5 is not an integer"), std::string::npos) << error;
  error = error_with("", "mask_background", -1e300);
  EXPECT_NE(error.find("capture.json: mask_background = -1e+300 is not an integer"), std::string::npos) << error;
  // Integral floats are integers.
  EXPECT_EQ(error_with("intrinsics", "width", 320.0), "");
  EXPECT_EQ(CaptureDataset(dir_).NumFrames(), 1u);
}

// A typo'd key is warned about with the key it was meant to be, instead of silently taking the default.
TEST_F(CaptureTest, UnknownKeysAreWarnedWithTheNearestKnownOne) {
  nlohmann::json j = Index();
  j["depth_scale"] = 0.001;
  j["frames"][0]["colour"] = "color/0000.png";
  j["frames"][0]["instances"][0]["categroy"] = "can";
  WriteIndex(j);
  const CaptureDataset dataset(dir_);
  ASSERT_EQ(dataset.warnings().size(), 3u);
  EXPECT_NE(dataset.warnings()[0].find("unknown key 'depth_scale' (did you mean 'depth_scale_m'?)"), std::string::npos)
      << dataset.warnings()[0];
  EXPECT_NE(dataset.warnings()[1].find("frames[0]: unknown key 'colour' (did you mean 'color'?)"), std::string::npos)
      << dataset.warnings()[1];
  EXPECT_NE(dataset.warnings()[2].find("instances[0]: unknown key 'categroy' (did you mean 'category'?)"),
            std::string::npos)
      << dataset.warnings()[2];
}

// One mask id listed twice would make two objects of one mask: that frame is refused naming both entries.
TEST_F(CaptureTest, AnInstanceIdListedTwiceRefusesTheFrame) {
  nlohmann::json j = Index();
  const int id = j["frames"][0]["instances"][0]["id"];
  j["frames"][0]["instances"].push_back({{"id", id}, {"category", "mug"}});
  WriteIndex(j);
  const CaptureDataset dataset(dir_);
  const std::string error = ErrorOf([&] { dataset.ReadFrame(0); });
  EXPECT_NE(error.find("capture.json: frames[0].instances[4].id " + std::to_string(id) +
                       " is listed twice (also frames[0].instances[0])"),
            std::string::npos)
      << error;
}

// Depth in the wrong units (metres stored with the millimetre scale, or the scale of another sensor) gives a
// median depth no sensor sees: the frame fails naming the key to fix and the scale that would fit.
TEST_F(CaptureTest, DepthInTheWrongUnitsNamesTheKeyToFix) {
  nlohmann::json j = Index();
  j["depth_scale_m"] = 1.0;  // the example's depth is in millimetres
  WriteIndex(j);
  std::string error = ErrorOf([&] { CaptureDataset(dir_).ReadFrame(0); });
  EXPECT_NE(error.find("depth/0000.png: the median depth is"), std::string::npos) << error;
  EXPECT_NE(error.find("fix depth_scale_m in"), std::string::npos) << error;
  EXPECT_NE(error.find("0.001 would put it at"), std::string::npos) << error;
  j["depth_scale_m"] = 1e-6;
  WriteIndex(j);
  error = ErrorOf([&] { CaptureDataset(dir_).ReadFrame(0); });
  EXPECT_NE(error.find("fix depth_scale_m"), std::string::npos) << error;
  cv::imwrite((dir_ / "depth/0000.png").string(), cv::Mat(240, 320, CV_16U, cv::Scalar(0)));
  j["depth_scale_m"] = 0.001;
  WriteIndex(j);
  error = ErrorOf([&] { CaptureDataset(dir_).ReadFrame(0); });
  EXPECT_NE(error.find("every depth pixel is 0"), std::string::npos) << error;
}

// Intrinsics of another resolution or with swapped fields are refused naming the field and the image size.
TEST_F(CaptureTest, IntrinsicsMustFitTheImage) {
  const nlohmann::json original = Index();
  auto error_with = [&](const char* key, double value) {
    nlohmann::json j = original;
    j["intrinsics"][key] = value;
    WriteIndex(j);
    return ErrorOf([&] { CaptureDataset{dir_}; });
  };
  std::string error = error_with("cx", 1600);
  EXPECT_NE(error.find("intrinsics.cx = 1600 is outside the image (the image is 320x240)"), std::string::npos) << error;
  error = error_with("fx", 3);
  EXPECT_NE(error.find("intrinsics.fx = 3 px is not a focal length of this image"), std::string::npos) << error;
  error = error_with("fy", 700);
  EXPECT_NE(error.find("differ by more than a factor of 2"), std::string::npos) << error;
  // An empty frame name would put the frame's files beside the run's own.
  nlohmann::json j = original;
  j["frames"][0]["name"] = "";
  WriteIndex(j);
  error = ErrorOf([&] { CaptureDataset{dir_}; });
  EXPECT_NE(error.find("frames[0].name is empty"), std::string::npos) << error;
}

// The fingerprint follows the frame's input: the same bytes give the same text, a changed depth pixel or
// depth_scale_m another.
TEST_F(CaptureTest, TheFingerprintChangesExactlyWhenTheInputDoes) {
  const std::string before = CaptureDataset(dir_).FrameFingerprint(0);
  EXPECT_EQ(CaptureDataset(dir_).FrameFingerprint(0), before);
  cv::Mat depth = cv::imread((dir_ / "depth/0000.png").string(), cv::IMREAD_UNCHANGED);
  depth.at<uint16_t>(120, 160) += 1;
  cv::imwrite((dir_ / "depth/0000.png").string(), depth);
  const std::string changed = CaptureDataset(dir_).FrameFingerprint(0);
  EXPECT_NE(changed, before);
  nlohmann::json j = Index();
  j["depth_scale_m"] = 0.00101;
  WriteIndex(j);
  EXPECT_NE(CaptureDataset(dir_).FrameFingerprint(0), changed);
}

}  // namespace
}  // namespace gcasp
