#include "gcasp/synth/scene_generator.h"

#include <gtest/gtest.h>

#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gcasp/core/backproject.h"
#include "gcasp/core/nocs.h"
#include "gcasp/io/nocs_dataset.h"
#include "gcasp/raycast/closest_point_tree.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;

const ShapePool& TestPool() {
  static const ShapePool pool = [] {
    ShapeMeshOptions mesh;
    mesh.resolution = 96;
    return ShapePool::Generate(2, 300, mesh);
  }();
  return pool;
}

const PooledShape* FindShape(const std::string& model) {
  for (const CategoryInfo& info : AllCategories()) {
    for (const PooledShape& p : TestPool().Of(info.category)) {
      if (std::string(info.shapenet_synset) + "/" + p.model_id == model) return &p;
    }
  }
  return nullptr;
}

SceneOptions NoiseFree() {
  SceneOptions options;
  options.sensor.enabled = false;
  options.min_objects = 3;
  options.max_objects = 5;
  return options;
}

// Noise-free depth back-projected under the ground-truth pose lies on the
// shape's surface, and the coord map agrees with the depth.
TEST(SceneGenerator, DepthLiesOnTheShapesUnderTheGroundTruth) {
  int checked = 0;
  for (int index = 0; index < 4; ++index) {
    const SyntheticFrame f = GenerateSceneFrame(TestPool(), NoiseFree(), 11, index, NocsRealIntrinsics());
    ASSERT_NO_THROW(f.frame.Check());
    for (const ObjectPose& gt : f.ground_truth) {
      const PooledShape* shape = FindShape(gt.model);
      ASSERT_NE(shape, nullptr) << gt.model;
      ClosestPointTree tree;
      tree.AddMesh(shape->shape->mesh(), 0);
      tree.Build();
      const BackprojectedPoints points =
          BackprojectDepth(f.depth_clean_m, f.frame.intrinsics, f.frame.InstanceMask(gt.instance_id));
      ASSERT_GT(points.points_in_camera.cols(), 0);
      const Sim3d object_from_camera = gt.camera_from_object.Inverse();
      double worst_surface = 0.0, worst_coord = 0.0;
      for (Eigen::Index i = 0; i < points.points_in_camera.cols(); ++i) {
        const Eigen::Vector3d p = points.points_in_camera.col(i);
        const double distance_m = tree.Closest(object_from_camera * p)->distance * gt.camera_from_object.scale;
        worst_surface = std::max(worst_surface, distance_m);
        const cv::Vec3f c = f.nocs_coord.at<cv::Vec3f>(points.pixels[i].y(), points.pixels[i].x());
        const Eigen::Vector3d from_coord = gt.camera_from_object * ObjectFromNocsColor({c[0], c[1], c[2]});
        worst_coord = std::max(worst_coord, (from_coord - p).norm());
      }
      EXPECT_LT(worst_surface, 0.001) << gt.model;  // the bound; float depth gives ~1e-5
      EXPECT_LT(worst_coord, 0.001) << gt.model;
      EXPECT_NEAR(gt.MetricSize().norm(), gt.camera_from_object.scale, 0.02 * gt.camera_from_object.scale);
      ++checked;
    }
  }
  EXPECT_GE(checked, 8);
}

TEST(SceneGenerator, DeterministicForTheSeed) {
  const SyntheticFrame a = GenerateSceneFrame(TestPool(), SceneOptions(), 5, 2, NocsCameraIntrinsics());
  const SyntheticFrame b = GenerateSceneFrame(TestPool(), SceneOptions(), 5, 2, NocsCameraIntrinsics());
  EXPECT_EQ(cv::norm(a.frame.color, b.frame.color, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.frame.depth_m, b.frame.depth_m, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(a.frame.instance_ids != b.frame.instance_ids), 0);
  const SyntheticFrame c = GenerateSceneFrame(TestPool(), SceneOptions(), 5, 3, NocsCameraIntrinsics());
  EXPECT_GT(cv::norm(a.frame.depth_m, c.frame.depth_m, cv::NORM_INF), 0.0);
}

// A sequence's frames see one static scene: the same objects at the same
// world poses, from cameras that move by about the arc's step per frame,
// and the depth of every frame lies on the objects where the world says.
TEST(SceneGenerator, SequenceFramesShareTheWorldAndMoveTheCamera) {
  SceneOptions options = NoiseFree();
  options.arc.step_deg = 10.0;
  std::vector<SyntheticFrame> frames;
  for (int k = 0; k < 4; ++k)
    frames.push_back(GenerateSequenceFrame(TestPool(), options, 9, 2, k, NocsRealIntrinsics()));
  // The world poses of the objects a frame sees, by instance id.
  auto world_poses = [](const SyntheticFrame& f) {
    std::map<int, Sim3d> poses;
    for (const ObjectPose& gt : f.ground_truth) {
      poses[gt.instance_id] = f.camera_from_world.Inverse() * gt.camera_from_object;
    }
    return poses;
  };
  const std::map<int, Sim3d> first = world_poses(frames[0]);
  ASSERT_FALSE(first.empty());
  int compared = 0;
  for (size_t k = 1; k < frames.size(); ++k) {
    for (const auto& [id, pose] : world_poses(frames[k])) {
      if (!first.count(id)) continue;
      EXPECT_LT((pose.translation - first.at(id).translation).norm(), 1e-9) << id;
      EXPECT_LT(pose.rotation.angularDistance(first.at(id).rotation), 1e-9) << id;
      EXPECT_NEAR(pose.scale, first.at(id).scale, 1e-12) << id;
      ++compared;
    }
    // Between consecutive cameras: a turn of 5-10 degrees of azimuth, the
    // elevation's drift and the shake make 3-15 degrees.
    const Sim3d step = frames[k].camera_from_world * frames[k - 1].camera_from_world.Inverse();
    const double turn_deg = step.rotation.angularDistance(Eigen::Quaterniond::Identity()) * 180.0 / M_PI;
    EXPECT_GT(turn_deg, 3.0) << k;
    EXPECT_LT(turn_deg, 15.0) << k;
    // The same room: the table's top (y = 0 in the world) is where the
    // frame's depth says, through its own camera.
    const SyntheticFrame& f = frames[k];
    const BackprojectedPoints points =
        BackprojectDepth(f.depth_clean_m, f.frame.intrinsics, f.frame.instance_ids == kNoInstance);
    const Sim3d world_from_camera = f.camera_from_world.Inverse();
    int on_table = 0;
    for (Eigen::Index i = 0; i < points.points_in_camera.cols(); ++i) {
      on_table += std::abs((world_from_camera * Eigen::Vector3d(points.points_in_camera.col(i))).y()) < 1e-3;
    }
    EXPECT_GT(on_table, 2000) << k;
  }
  EXPECT_GE(compared, 3);
  // Deterministic per (seed, scene, frame); another scene is another room.
  const SyntheticFrame again = GenerateSequenceFrame(TestPool(), options, 9, 2, 1, NocsRealIntrinsics());
  EXPECT_EQ(cv::norm(again.frame.depth_m, frames[1].frame.depth_m, cv::NORM_INF), 0.0);
  const SyntheticFrame other = GenerateSequenceFrame(TestPool(), options, 9, 3, 1, NocsRealIntrinsics());
  EXPECT_GT(cv::norm(other.frame.depth_m, frames[1].frame.depth_m, cv::NORM_INF), 0.0);
}

// A written sequence reads back in one world: every frame's objects, placed
// by the frame's world_from_camera, stand where the scene's first frame has
// them (to the millimetre the PNG-written poses keep).
TEST(SceneGenerator, WrittenSequencesReadBackInOneWorld) {
  const fs::path dir = testing::MakeTempDir("synth_sequences");
  SceneDatasetOptions options;
  options.output_dir = dir;
  options.count = 6;
  options.frames_per_scene = 3;
  options.sequences = true;
  options.seed = 4;
  options.scene = NoiseFree();
  ASSERT_EQ(GenerateSceneDataset(TestPool(), options).num_frames, 6);
  NocsDataset dataset(dir);
  std::map<std::string, std::map<int, Eigen::Vector3d>> first;  // scene folder -> id -> world centre
  int compared = 0;
  for (size_t i = 0; i < dataset.NumFrames(); ++i) {
    const FrameData data = dataset.ReadFrame(i);
    ASSERT_TRUE(data.world_from_camera.has_value());
    const std::string folder = fs::path(data.frame.name).parent_path().string();
    for (const ObjectPose& gt : data.ground_truth) {
      const Eigen::Vector3d centre = *data.world_from_camera * gt.camera_from_object.translation;
      auto [it, inserted] = first[folder].emplace(gt.instance_id, centre);
      if (!inserted) {
        EXPECT_LT((it->second - centre).norm(), 1e-6) << data.frame.name << " " << gt.instance_id;
        ++compared;
      }
    }
  }
  EXPECT_EQ(first.size(), 2u);
  EXPECT_GE(compared, 4);
}

// The smallest distance on the table between two category objects' centres, metres.
double NearestPair(const SyntheticFrame& f) {
  const Sim3d world_from_camera = f.camera_from_world.Inverse();
  double nearest = 1e9;
  for (size_t i = 0; i < f.ground_truth.size(); ++i) {
    for (size_t j = i + 1; j < f.ground_truth.size(); ++j) {
      Eigen::Vector3d d = world_from_camera * f.ground_truth[i].camera_from_object.translation -
                          world_from_camera * f.ground_truth[j].camera_from_object.translation;
      d.y() = 0;
      nearest = std::min(nearest, d.norm());
    }
  }
  return nearest;
}

// Household distractors are drawn, and objects placed touching others
// stand much nearer their nearest neighbour than objects placed anywhere free.
TEST(SceneGenerator, HouseholdDistractorsAndTouchingObjects) {
  SceneOptions apart = NoiseFree();
  apart.max_distractors = 4;
  SceneOptions touching = apart;
  touching.household_distractors = true;
  touching.touching_probability = 1.0;
  std::vector<double> nearest_apart, nearest_touching;
  int distractors = 0;
  for (int i = 0; i < 12; ++i) {
    const SyntheticFrame a = GenerateSceneFrame(TestPool(), apart, 11, i, NocsRealIntrinsics());
    const SyntheticFrame f = GenerateSceneFrame(TestPool(), touching, 11, i, NocsRealIntrinsics());
    if (a.ground_truth.size() > 1) nearest_apart.push_back(NearestPair(a));
    if (f.ground_truth.size() > 1) nearest_touching.push_back(NearestPair(f));
    distractors += static_cast<int>(f.distractor_ids.size());
  }
  EXPECT_GT(distractors, 12);
  ASSERT_GE(nearest_apart.size(), 6u);
  ASSERT_GE(nearest_touching.size(), 6u);
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median(nearest_touching), 0.6 * median(nearest_apart));
  EXPECT_LT(median(nearest_touching), 0.15);
  for (const ShapePool::Household& h : TestPool().household()) {
    EXPECT_GT(h.max_scale_m, h.min_scale_m);
    const double diagonal =
        (h.shape->mesh().vertices.rowwise().maxCoeff() - h.shape->mesh().vertices.rowwise().minCoeff()).norm();
    EXPECT_GT(diagonal, 0.9);
    EXPECT_LT(diagonal, 1.5);
  }
  touching.touching_probability = 1.5;
  EXPECT_THROW(touching.Check(), std::invalid_argument);
}

// The sensor model: noise grows with depth as configured, depth is in
// millimetre steps, and pixels drop out (edges, grazing angles, holes).
TEST(SceneGenerator, SensorModel) {
  SceneOptions options;
  options.sensor.max_holes = 0;
  double sum_sq = 0.0, sum_expected = 0.0;
  long n = 0, dropped = 0, valid_clean = 0;
  for (int index = 0; index < 3; ++index) {
    const SyntheticFrame f = GenerateSceneFrame(TestPool(), options, 21, index, NocsCameraIntrinsics());
    for (int v = 0; v < f.depth_clean_m.rows; ++v) {
      for (int u = 0; u < f.depth_clean_m.cols; ++u) {
        const float clean = f.depth_clean_m.at<float>(v, u), noisy = f.frame.depth_m.at<float>(v, u);
        if (clean <= 0.0f || clean > 3.0f) continue;
        ++valid_clean;
        if (noisy == 0.0f) {
          ++dropped;
          continue;
        }
        const double millimetres = noisy * 1000.0;
        ASSERT_NEAR(millimetres, std::round(millimetres), 1e-3);
        const double sigma = options.sensor.noise_base_m +
                             options.sensor.noise_quadratic * std::pow(clean - options.sensor.noise_z0_m, 2);
        sum_sq += std::pow(noisy - clean, 2);
        sum_expected += sigma * sigma + 1.0 / 12.0 * 1e-6;  // plus quantisation
        ++n;
      }
    }
  }
  ASSERT_GT(n, 10000);
  EXPECT_NEAR(std::sqrt(sum_sq / n), std::sqrt(sum_expected / n), 0.1 * std::sqrt(sum_expected / n));
  const double dropout = static_cast<double>(dropped) / valid_clean;
  EXPECT_GT(dropout, 0.005);
  EXPECT_LT(dropout, 0.2);
}

TEST(SceneGenerator, ImperfectMasksStayNearTheExactOnes) {
  const SceneOptions options;
  for (int index = 0; index < 3; ++index) {
    const SyntheticFrame f = GenerateSceneFrame(TestPool(), options, 31, index, NocsCameraIntrinsics());
    for (const ObjectPose& gt : f.ground_truth) {
      const cv::Mat exact = f.frame.instance_ids == gt.instance_id;
      const cv::Mat imperfect = f.imperfect_ids == gt.instance_id;
      if (cv::countNonZero(imperfect) == 0) continue;  // painted over by a later instance
      // Within the exact mask's box grown by the largest dilation.
      cv::Rect box = cv::boundingRect(exact);
      const int g = options.mask.max_dilation_px;
      box = cv::Rect(box.x - g, box.y - g, box.width + 2 * g, box.height + 2 * g);
      const cv::Rect outer = cv::boundingRect(imperfect);
      EXPECT_EQ((outer & box), outer) << "instance " << gt.instance_id;
    }
  }
}

bool SamePixels(const cv::Mat& a, const cv::Mat& b) {
  return !a.empty() && a.type() == b.type() && a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

// Every PNG of a written frame decodes to the frame's own pixels: colour in
// OpenCV's BGR order, depth in uint16 millimetres, masks and coordinates as
// the NOCS encodings.
TEST(SceneGenerator, WrittenPngsHoldTheFramesPixels) {
  const fs::path dir = testing::MakeTempDir("synth_png");
  const SyntheticFrame data = GenerateSceneFrame(TestPool(), SceneOptions(), 5, 2, NocsCameraIntrinsics());
  WriteSceneFrame(dir, "val", 0, 0, data, /*write_clean_depth=*/true);
  const fs::path prefix = dir / SceneFrameName(data.frame.intrinsics, "val", 0, 0);
  auto read = [&](const char* suffix) { return cv::imread(prefix.string() + suffix, cv::IMREAD_UNCHANGED); };
  cv::Mat bgr, depth_mm, clean_mm;
  cv::cvtColor(data.frame.color, bgr, cv::COLOR_RGB2BGR);
  data.frame.depth_m.convertTo(depth_mm, CV_16U, 1000.0);
  data.depth_clean_m.convertTo(clean_mm, CV_16U, 1000.0);
  EXPECT_TRUE(SamePixels(read("_color.png"), bgr));
  EXPECT_TRUE(SamePixels(read("_depth.png"), depth_mm));
  EXPECT_TRUE(SamePixels(read("_depth_clean.png"), clean_mm));
  EXPECT_TRUE(SamePixels(read("_mask.png"), EncodeNocsMask(data.frame.instance_ids)));
  EXPECT_TRUE(SamePixels(read("_mask_imperfect.png"), EncodeNocsMask(data.imperfect_ids)));
  EXPECT_TRUE(SamePixels(read("_coord.png"), EncodeNocsCoord(data.nocs_coord)));
  // Written atomically: no temporary is left beside the files.
  for (const auto& entry : fs::directory_iterator(prefix.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  fs::remove_all(dir);
}

// Written in the NOCS layout, the foundation's reader reads it back.
TEST(SceneGenerator, WrittenDatasetReadsBack) {
  const fs::path dir = testing::MakeTempDir("synth_scenes");
  SceneDatasetOptions options;
  options.output_dir = dir;
  options.count = 4;
  options.frames_per_scene = 2;
  options.seed = 3;
  const SceneDatasetSummary summary = GenerateSceneDataset(TestPool(), options);
  EXPECT_EQ(summary.num_frames, 4);
  EXPECT_EQ(summary.num_failed, 0);
  NocsDataset dataset(dir);
  ASSERT_EQ(dataset.NumFrames(), 4u);
  int objects = 0;
  for (size_t i = 0; i < dataset.NumFrames(); ++i) {
    const FrameData data = dataset.ReadFrame(i);
    EXPECT_TRUE(data.problems.empty()) << data.problems.front();
    ASSERT_FALSE(data.nocs_coord.empty());
    EXPECT_EQ(data.ground_truth.size(), data.frame.instances.size());
    ASSERT_TRUE(data.world_from_camera.has_value());
    for (const ObjectPose& gt : data.ground_truth) {
      ++objects;
      EXPECT_NE(data.frame.FindInstance(gt.instance_id), nullptr);
      // The mesh NOCS keeps for it is there.
      const std::string part = data.frame.intrinsics == NocsRealIntrinsics() ? "real_train" : "train";
      EXPECT_TRUE(fs::exists(dir / "obj_models" / part / gt.model / "model.obj")) << gt.model;
      // Depth (noisy) vs coord map under the pose, as in real NOCS frames.
      const BackprojectedPoints points = BackprojectInstance(data.frame, gt.instance_id);
      std::vector<double> distances;
      for (Eigen::Index k = 0; k < points.points_in_camera.cols(); ++k) {
        const cv::Vec3f c = data.nocs_coord.at<cv::Vec3f>(points.pixels[k].y(), points.pixels[k].x());
        if (c == cv::Vec3f(0, 0, 0)) continue;
        distances.push_back(
            (gt.camera_from_object * ObjectFromNocsColor({c[0], c[1], c[2]}) - points.points_in_camera.col(k)).norm());
      }
      if (distances.size() < 50) continue;
      std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
      EXPECT_LT(distances[distances.size() / 2], 0.006) << gt.model;
    }
  }
  EXPECT_EQ(objects, summary.num_objects);
  // Resuming keeps complete frames.
  const SceneDatasetSummary again = GenerateSceneDataset(TestPool(), options);
  EXPECT_EQ(again.num_frames, 4);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gcasp
