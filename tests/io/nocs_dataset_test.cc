#include "gcasp/io/nocs_dataset.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gcasp/core/backproject.h"
#include "gcasp/core/nocs.h"
#include "gcasp/core/statistics.h"
#include "gcasp/geometry/similarity.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;

// Distances between back-projected depth and coord map under a pose.
std::vector<double> CoordDepthDistances(const FrameData& data, int instance_id, const Sim3d& camera_from_object) {
  const BackprojectedPoints points = BackprojectInstance(data.frame, instance_id);
  std::vector<double> distances;
  for (Eigen::Index i = 0; i < points.points_in_camera.cols(); ++i) {
    const cv::Vec3f c = data.nocs_coord.at<cv::Vec3f>(points.pixels[i].y(), points.pixels[i].x());
    if (c == cv::Vec3f(0, 0, 0)) continue;
    const Eigen::Vector3d in_object = ObjectFromNocsColor({c[0], c[1], c[2]});
    distances.push_back((camera_from_object * in_object - points.points_in_camera.col(i)).norm());
  }
  return distances;
}

// A small synthetic frame in NOCS layout under `root` (CAMERA/val/00000/0000):
// depth 800 mm everywhere in the CAMERA 3-channel encoding, instance 1 (a
// mug) and instance 2 (a bottle) as squares, the given meta text.
void WriteSyntheticNocsFrame(const fs::path& root, const std::string& meta, int mask_extra_id = -1) {
  const fs::path dir = root / "CAMERA/val/00000";
  fs::create_directories(dir);
  cv::Mat color(480, 640, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::imwrite((dir / "0000_color.png").string(), color);
  // 800 mm = 3 * 256 + 32: G = 3, R = 32 in BGR order.
  cv::Mat depth(480, 640, CV_8UC3, cv::Scalar(0, 3, 32));
  cv::imwrite((dir / "0000_depth.png").string(), depth);
  cv::Mat mask(480, 640, CV_8UC3, cv::Scalar(255, 255, 255));
  mask(cv::Rect(100, 100, 20, 20)).setTo(cv::Scalar(1, 1, 1));
  mask(cv::Rect(300, 200, 10, 30)).setTo(cv::Scalar(2, 2, 2));
  if (mask_extra_id >= 0) mask(cv::Rect(500, 400, 5, 5)).setTo(cv::Scalar::all(mask_extra_id));
  cv::imwrite((dir / "0000_mask.png").string(), mask);
  std::ofstream(dir / "0000_meta.txt") << meta;
}

TEST(NocsDataset, CameraDepthEncodingAndMaskIds) {
  const fs::path root = testing::MakeTempDir("nocs_synth");
  WriteSyntheticNocsFrame(root, "1 6 03797390 abc\n2 1 02876657 def\n");
  NocsDataset dataset(root);
  ASSERT_EQ(dataset.NumFrames(), 1u);
  EXPECT_EQ(dataset.FrameName(0), "CAMERA/val/00000/0000");
  const FrameData data = dataset.ReadFrame(0);
  EXPECT_TRUE(data.problems.empty());
  EXPECT_EQ(data.frame.intrinsics, NocsCameraIntrinsics());
  EXPECT_FLOAT_EQ(data.frame.depth_m.at<float>(0, 0), 0.8f);
  ASSERT_EQ(data.frame.instances.size(), 2u);
  EXPECT_EQ(data.frame.instances[0].instance_id, 1);
  EXPECT_EQ(data.frame.instances[0].category, Category::kMug);
  EXPECT_EQ(data.frame.instances[0].model, "03797390/abc");
  EXPECT_EQ(data.frame.instances[1].category, Category::kBottle);
  EXPECT_EQ(cv::countNonZero(data.frame.InstanceMask(1)), 400);
  EXPECT_EQ(cv::countNonZero(data.frame.InstanceMask(2)), 300);
  EXPECT_EQ(data.frame.instance_ids.at<int32_t>(0, 0), kNoInstance);
  EXPECT_NO_THROW(data.frame.Check());
  fs::remove_all(root);
}

TEST(NocsDataset, BadInstancesAreDroppedAndTheRestKept) {
  const fs::path root = testing::MakeTempDir("nocs_bad_instance");
  // Instance 2 has an unknown class; mask id 7 has no meta line; one line is garbage.
  WriteSyntheticNocsFrame(root, "1 6 03797390 abc\n2 9 02876657 def\nnot a line\n", 7);
  const FrameData data = NocsDataset(root).ReadFrame(0);
  ASSERT_EQ(data.frame.instances.size(), 1u);
  EXPECT_EQ(data.frame.instances[0].instance_id, 1);
  ASSERT_EQ(data.problems.size(), 4u);
  const std::string all = data.problems[0] + data.problems[1] + data.problems[2] + data.problems[3];
  EXPECT_NE(all.find("0000_meta.txt:2: unknown class id 9"), std::string::npos) << all;
  EXPECT_NE(all.find("0000_meta.txt:3: cannot parse"), std::string::npos) << all;
  EXPECT_NE(all.find("mask id 7 has no line"), std::string::npos) << all;
  // Instance 2 is in the mask but its meta line was rejected.
  EXPECT_NE(all.find("mask id 2 has no line"), std::string::npos) << all;
  fs::remove_all(root);
}

TEST(NocsDataset, MissingAndMalformedFilesNameTheFile) {
  const fs::path root = testing::MakeTempDir("nocs_bad_files");
  WriteSyntheticNocsFrame(root, "1 6 03797390 abc\n");
  const fs::path dir = root / "CAMERA/val/00000";
  const NocsDataset dataset(root);

  fs::remove(dir / "0000_mask.png");
  try {
    dataset.ReadFrame(0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0000_mask.png: file not found"), std::string::npos) << e.what();
  }
  WriteSyntheticNocsFrame(root, "1 6 03797390 abc\n");
  cv::imwrite((dir / "0000_depth.png").string(), cv::Mat(240, 320, CV_16U, cv::Scalar(800)));
  try {
    dataset.ReadFrame(0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0000_depth.png: depth image is 320x240, expected 640x480"), std::string::npos)
        << e.what();
  }
  cv::imwrite((dir / "0000_depth.png").string(), cv::Mat(480, 640, CV_8U, cv::Scalar(80)));
  try {
    dataset.ReadFrame(0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0000_depth.png: depth image is 8-bit 1-channel"), std::string::npos)
        << e.what();
  }
  { std::ofstream(dir / "0000_depth.png") << "not a png"; }
  try {
    dataset.ReadFrame(0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0000_depth.png: not a PNG or JPEG image"), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

TEST(NocsDataset, NotANocsRootIsAnError) {
  const fs::path root = testing::MakeTempDir("nocs_empty");
  EXPECT_THROW(NocsDataset{root}, std::runtime_error);
  fs::remove_all(root);
}

TEST(NocsDataset, RealCameraFrameAgreesWithGroundTruth) {
  GCASP_REQUIRE_SHARED(root, "data/nocs");
  const NocsDataset dataset(root);
  const FrameData data = dataset.ReadFrame("CAMERA/val/00000/0000");
  EXPECT_TRUE(data.problems.empty());
  ASSERT_FALSE(data.nocs_coord.empty());
  // Annotated instances present in the mask (meta lines with class != 0).
  std::vector<int> ids;
  for (const InstanceAnnotation& instance : data.frame.instances) ids.push_back(instance.instance_id);
  EXPECT_FALSE(ids.empty());
  // Every ground-truth instance: depth and coord map agree under its pose.
  ASSERT_EQ(data.ground_truth.size(), 2u);
  for (const ObjectPose& gt : data.ground_truth) {
    ASSERT_NE(gt.instance_id, kNoInstance);
    const InstanceAnnotation* instance = data.frame.FindInstance(gt.instance_id);
    ASSERT_NE(instance, nullptr);
    EXPECT_EQ(instance->category, gt.category);
    EXPECT_EQ(gt.category, Category::kLaptop);
    EXPECT_NEAR(gt.nocs_size.norm(), 1.0, 0.02);
    const std::vector<double> distances = CoordDepthDistances(data, gt.instance_id, gt.camera_from_object);
    ASSERT_GT(distances.size(), 1000u);
    const double median = Median(distances);
    RecordProperty("median_mm_instance_" + std::to_string(gt.instance_id), std::to_string(1e3 * median));
    std::cout << "instance " << gt.instance_id << ": median coord/depth distance " << 1e3 * median << " mm over "
              << distances.size() << " pixels\n";
    EXPECT_LT(median, 0.002);  // measured: 0.81 and 0.92 mm (coord maps are 8-bit)
  }
}

TEST(NocsDataset, ComposedDepthMatchesObjectDepth) {
  GCASP_REQUIRE_SHARED(root, "data/nocs/camera_full_depths");
  const FrameData objects_only = NocsDataset(root.parent_path()).ReadFrame("CAMERA/val/00000/0000");
  const FrameData composed =
      NocsDataset(root.parent_path(), {.use_composed_depth = true}).ReadFrame("CAMERA/val/00000/0000");
  const double valid_objects = cv::countNonZero(objects_only.frame.depth_m > 0);
  const double valid_composed = cv::countNonZero(composed.frame.depth_m > 0);
  EXPECT_GT(valid_composed, 2 * valid_objects);  // the real background fills in
  // On the annotated instances the two depths agree.
  for (const InstanceAnnotation& instance : objects_only.frame.instances) {
    const cv::Mat mask = objects_only.frame.InstanceMask(instance.instance_id) & (objects_only.frame.depth_m > 0) &
                         (composed.frame.depth_m > 0);
    if (cv::countNonZero(mask) == 0) continue;
    cv::Mat diff;
    cv::absdiff(objects_only.frame.depth_m, composed.frame.depth_m, diff);
    EXPECT_LT(cv::mean(diff, mask)[0], 0.002) << "instance " << instance.instance_id;
  }
}

TEST(NocsDataset, RealFrameCoordMapAlignsWithDepth) {
  GCASP_REQUIRE_SHARED(root, "data/nocs/Real/train/scene_1");
  const fs::path nocs_root = root.parent_path().parent_path().parent_path();
  const FrameData data = NocsDataset(nocs_root).ReadFrame("Real/train/scene_1/0000");
  EXPECT_EQ(data.frame.intrinsics, NocsRealIntrinsics());
  ASSERT_EQ(data.frame.instances.size(), 5u);
  EXPECT_EQ(data.frame.instances[0].category, Category::kMug);
  EXPECT_EQ(data.frame.instances[0].model, "mug2_scene3_norm");
  // No ground truth for REAL train frames here: recover each pose from the
  // coord map by RANSAC and check that the model's metric size comes out.
  for (const InstanceAnnotation& instance : data.frame.instances) {
    const BackprojectedPoints points = BackprojectInstance(data.frame, instance.instance_id);
    std::vector<Eigen::Vector3d> src, dst;
    for (Eigen::Index i = 0; i < points.points_in_camera.cols(); ++i) {
      const cv::Vec3f c = data.nocs_coord.at<cv::Vec3f>(points.pixels[i].y(), points.pixels[i].x());
      if (c == cv::Vec3f(0, 0, 0)) continue;
      src.push_back(ObjectFromNocsColor({c[0], c[1], c[2]}));
      dst.push_back(points.points_in_camera.col(i));
    }
    ASSERT_GT(src.size(), 500u) << instance.model;
    Eigen::Matrix3Xd s(3, src.size()), d(3, dst.size());
    for (size_t i = 0; i < src.size(); ++i) s.col(i) = src[i], d.col(i) = dst[i];
    RansacSim3Options options;
    options.inlier_threshold = 0.01;
    const auto fit = EstimateSim3Ransac(s, d, options);
    ASSERT_TRUE(fit.has_value()) << instance.model;
    EXPECT_GT(fit->num_inliers, 0.8 * src.size()) << instance.model;
    EXPECT_LT(fit->inlier_rmse, 0.005) << instance.model;
    // The scale is the metric box diagonal of the scanned model.
    const fs::path extents_file = nocs_root / "obj_models/real_train" / (instance.model + ".txt");
    if (!fs::exists(extents_file)) continue;
    std::ifstream in(extents_file);
    Eigen::Vector3d extents;
    in >> extents.x() >> extents.y() >> extents.z();
    EXPECT_NEAR(fit->target_from_source.scale, extents.norm(), 0.1 * extents.norm()) << instance.model;
  }
}

// Found with tests/fuzz/nocs_frame_fuzzer (UBSan, on hand-written inputs): a class or instance id of 1e300 in the
// ground truth was cast to int (undefined behaviour; UBSan aborts).
TEST(NocsDataset, NonIntegerIdsInTheGroundTruthNameTheFile) {
  const fs::path root = testing::MakeTempDir("nocs_gt_ids");
  WriteSyntheticNocsFrame(root, "1 6 03797390 abc\n2 1 02876657 def\n");
  const NocsDataset dataset(root);
  const fs::path gt_path = NocsGroundTruthPath(root, "CAMERA/val/00000/0000");
  fs::create_directories(gt_path.parent_path());
  const nlohmann::json rt = {{0.1, 0, 0, 0}, {0, 0.1, 0, 0}, {0, 0, 0.1, 0.8}, {0, 0, 0, 1}};
  nlohmann::json gt = {{"gt_class_ids", {1e300}}, {"gt_RTs", {rt}}, {"gt_scales", {{0.3, 0.9, 0.3}}}};
  auto error = [&] {
    std::ofstream(gt_path) << gt.dump();
    try {
      dataset.ReadFrame(0);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string message = error();
  EXPECT_NE(message.find(gt_path.string() + ": malformed ground truth: gt_class_ids[0] = 1e+300 is not an integer"),
            std::string::npos)
      << message;
  gt["gt_class_ids"] = {6};
  gt["instance_ids"] = {-1e300};
  message = error();
  EXPECT_NE(message.find(gt_path.string() + ": malformed ground truth: instance_ids[0] = -1e+300 is not an integer"),
            std::string::npos)
      << message;
  gt["instance_ids"] = {1};
  EXPECT_EQ(error(), "");
  fs::remove_all(root);
}

// Found by tests/fuzz/nocs_image_fuzzer (its own find, crash-17f8aac9...): an image whose header claims a width
// beyond OpenCV's limit (here "BM", a BMP header, before PNG bytes) made cv::imread throw cv::Exception, which
// escaped the readers without the file's name. Such a file is no longer given to OpenCV at all.
TEST(NocsDataset, ImageBeyondOpenCvsSizeLimitNamesTheFile) {
  const fs::path dir = testing::MakeTempDir("nocs_huge_png");
  const fs::path path = dir / "0000_depth.png";
  static const char kPng[] =
      "\x42\x4d\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x04\x00\x31"
      "\x01\x02\x08\x01\x18\x00\x00\x00\x00\x00\x03\x08\x00\x00\x00\x00\x91\x9f\xf1\x1a\x00\x00\x00\x10"
      "\x49\x44\x41\x54\x78\x9c\x63\xf8\xcf\xc8\xf4\x9f\x01\x4e\x00\x00\x2d\x24\x06\x04\x88\x11\x3f\x8a"
      "\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";
  std::ofstream(path, std::ios::binary).write(kPng, sizeof(kPng) - 1);
  std::string message;
  try {
    ReadNocsDepth(path, 640, 480);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_EQ(message, path.string() + ": not a PNG or JPEG image");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gcasp
