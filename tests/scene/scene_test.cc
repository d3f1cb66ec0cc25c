#include "gcasp/scene/scene.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <set>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/io/dataset.h"
#include "gcasp/mesh/mesh_check.h"
#include "gcasp/mesh/mesh_io.h"
#include "gcasp/scene/model_lookup.h"
#include "gcasp/scene/scene_export.h"
#include "render/tabletop_meshes.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;
using testing::MakeTempDir;

nlohmann::json ReadGlbJson(const fs::path& path) {
  const std::string data = ReadTextFile(path);
  uint32_t header[5];
  EXPECT_GE(data.size(), sizeof(header));
  std::memcpy(header, data.data(), sizeof(header));
  EXPECT_EQ(header[0], 0x46546C67u);  // glTF
  EXPECT_EQ(header[1], 2u);
  EXPECT_EQ(header[2], data.size());
  EXPECT_EQ(header[4], 0x4E4F534Au);  // JSON chunk first
  return nlohmann::json::parse(data.substr(20, header[3]));
}

const nlohmann::json* FindNode(const nlohmann::json& gltf, const std::string& name) {
  for (const auto& node : gltf["nodes"]) {
    if (node.value("name", "") == name) return &node;
  }
  return nullptr;
}

Scene Tabletop() { return testing::TabletopScene(testing::SmallIntrinsics(), testing::TabletopView()); }

TEST(BoxMeshTest, ClosedOutwardWithTheRightVolume) {
  const TriangleMesh box = BoxMesh(Eigen::Vector3d(0.5, 0.3, 0.2));
  EXPECT_NEAR(box.SignedVolume(), 0.5 * 0.3 * 0.2, 1e-12);
  const MeshCheck check = CheckMesh(box);
  EXPECT_TRUE(check.Watertight()) << check.Summary();
  EXPECT_TRUE(box.Bounds().isApprox(
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.25, -0.15, -0.1), Eigen::Vector3d(0.25, 0.15, 0.1))));
  EXPECT_THROW(BoxMesh(Eigen::Vector3d(0.1, 0.0, 0.1)), std::invalid_argument);
}

TEST(SceneTest, NamesAreUniqueAndNameTheCategory) {
  Scene scene = Tabletop();
  EXPECT_EQ(scene.ObjectName(0), "1_can");
  EXPECT_EQ(scene.ObjectName(3), "4_mug");
  scene.objects[1].pose.instance_id = 1;  // repeated
  EXPECT_EQ(scene.ObjectName(0), "object0_can");
  EXPECT_EQ(scene.ObjectName(1), "object1_bottle");
  scene.objects[2].pose.instance_id = kNoInstance;
  EXPECT_EQ(scene.ObjectName(2), "object2_bowl");
}

TEST(SceneTest, ObjectsInCameraArePosedAndColoured) {
  const Scene scene = Tabletop();
  const TriangleMesh can = scene.ObjectInCamera(0);
  ASSERT_EQ(can.vertex_colors.cols(), can.NumVertices());
  const auto c = CategoryColor(Category::kCan);
  EXPECT_EQ(can.vertex_colors(0, 0), c[0]);
  EXPECT_EQ(can.vertex_colors(2, can.NumVertices() - 1), c[2]);
  EXPECT_TRUE(can.vertices.col(5).isApprox(scene.objects[0].pose.camera_from_object *
                                           Eigen::Vector3d(scene.objects[0].mesh_in_object.vertices.col(5))));
  // The can (radius 3.3 cm, height 12.2 cm) keeps its metric size.
  const Eigen::Vector3d metric = scene.objects[0].pose.MetricSize();
  EXPECT_NEAR(metric.y(), 0.122, 0.004);
  EXPECT_NEAR(metric.x(), 0.066, 0.004);
  const TriangleMesh merged = scene.MergedInCamera();
  int vertices = 0;
  for (const SceneObject& o : scene.objects) vertices += o.mesh_in_object.NumVertices();
  EXPECT_EQ(merged.NumVertices(), vertices);
  EXPECT_EQ(merged.vertex_colors.cols(), vertices);
}

TEST(SceneTest, CheckRejectsEmptyMeshes) {
  Scene scene = Tabletop();
  scene.objects[2].mesh_in_object = TriangleMesh();
  EXPECT_THROW(scene.Check(), std::invalid_argument);
}

// --- model lookup -------------------------------------------------------

TEST(ModelLookupTest, FollowsTheNocsObjModelsLayout) {
  const fs::path root = MakeTempDir("model_lookup");
  const TriangleMesh box = BoxMesh(Eigen::Vector3d(0.5, 0.6, 0.62));
  WriteMeshPly(root / "obj_models/val/02876657/abc/box.ply", box);
  fs::rename(root / "obj_models/val/02876657/abc/box.ply", root / "obj_models/val/02876657/abc/model.obj.ply");
  // model.obj must be an OBJ: write one by hand.
  std::ofstream obj(root / "obj_models/val/02876657/abc/model.obj");
  for (int v = 0; v < box.NumVertices(); ++v) obj << "v " << box.vertices.col(v).transpose() << "\n";
  for (int f = 0; f < box.NumFaces(); ++f) obj << "f " << (box.faces.col(f).array() + 1).transpose() << "\n";
  obj.close();
  fs::create_directories(root / "obj_models/real_test");
  fs::copy_file(root / "obj_models/val/02876657/abc/model.obj", root / "obj_models/real_test/mug_x.obj");

  ObjectPose pose;
  pose.model = "02876657/abc";
  EXPECT_EQ(FindObjectModel(root, "CAMERA/val/00001/0003", pose), root / "obj_models/val/02876657/abc/model.obj");
  // Another split falls back to wherever the model is.
  EXPECT_EQ(FindObjectModel(root, "CAMERA/train/00001/0003", pose), root / "obj_models/val/02876657/abc/model.obj");
  pose.model = "mug_x";
  EXPECT_EQ(FindObjectModel(root, "Real/test/scene_1/0000", pose), root / "obj_models/real_test/mug_x.obj");
  pose.model = "missing";
  EXPECT_FALSE(FindObjectModel(root, "Real/test/scene_1/0000", pose));
  pose.model = "";
  EXPECT_FALSE(FindObjectModel(root, "CAMERA/val/00001/0003", pose));
  EXPECT_FALSE(FindObjectModel(root / "nowhere", "CAMERA/val/00001/0003", pose));
}

TEST(ModelLookupTest, NormalisesMetricModelsAndChecksTheirSidecar) {
  const fs::path dir = MakeTempDir("model_normalise");
  // A metric box 10 x 20 x 5 cm centred at (1, 2, 3).
  TriangleMesh box = BoxMesh(Eigen::Vector3d(0.1, 0.2, 0.05));
  box = box.Transformed(Sim3d(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 3)));
  WriteMeshPly(dir / "thing.ply", box);
  WriteTextAtomically(dir / "thing.txt", "0.1\n0.2\n0.05\n");
  const ObjectModel model = LoadObjectModel(dir / "thing.ply");
  const double diagonal = std::sqrt(0.1 * 0.1 + 0.2 * 0.2 + 0.05 * 0.05);
  EXPECT_NEAR(model.normalization.box_diagonal, diagonal, 1e-6);
  EXPECT_TRUE(model.normalization.box_center.isApprox(Eigen::Vector3d(1, 2, 3), 1e-6));
  const Eigen::AlignedBox3d bounds = model.mesh_in_object.Bounds();
  EXPECT_NEAR(bounds.diagonal().norm(), 1.0, 1e-6);
  EXPECT_LT(bounds.center().norm(), 1e-6);
  EXPECT_TRUE(model.warnings.empty());
  WriteTextAtomically(dir / "thing.txt", "0.1\n0.3\n0.05\n");
  const ObjectModel disagreeing = LoadObjectModel(dir / "thing.ply");
  ASSERT_EQ(disagreeing.warnings.size(), 1u);
  EXPECT_NE(disagreeing.warnings[0].find("thing.txt"), std::string::npos);
  EXPECT_THROW(LoadObjectModel(dir / "missing.obj"), std::runtime_error);
}

TEST(ModelLookupTest, RealNocsModelsMatchTheirAnnotations) {
  GCASP_REQUIRE_SHARED(root, "data/nocs");
  const auto dataset = OpenDataset(root);
  ObjectModelCache cache;
  int camera_objects = 0, real_models = 0;
  for (size_t i = 0; i < dataset->NumFrames(); ++i) {
    const FrameData data = dataset->ReadFrame(i);
    // Ground truth (CAMERA/val): ShapeNet meshes already in the NOCS frame,
    // with the annotated box.
    for (const ObjectPose& pose : data.ground_truth) {
      const auto path = FindObjectModel(root, data.frame.name, pose);
      ASSERT_TRUE(path) << data.frame.name << " instance " << pose.instance_id << " model " << pose.model;
      const ObjectModel& model = cache.Load(*path);
      EXPECT_TRUE(model.warnings.empty()) << model.warnings[0];
      EXPECT_NEAR(model.normalization.box_diagonal, 1.0, 1e-4) << *path;
      EXPECT_LT(model.normalization.box_center.norm(), 1e-4) << *path;
      EXPECT_LT((model.normalization.nocs_size - pose.nocs_size).cwiseAbs().maxCoeff(), 1e-4) << *path;
      ++camera_objects;
    }
    // Every annotated instance with a model name (REAL: metric scans).
    for (const InstanceAnnotation& instance : data.frame.instances) {
      ObjectPose pose;
      pose.model = instance.model;
      const auto path = FindObjectModel(root, data.frame.name, pose);
      if (!path || data.frame.name.rfind("Real", 0) != 0) continue;
      const ObjectModel& model = cache.Load(*path);
      EXPECT_TRUE(model.warnings.empty()) << model.warnings[0];
      const std::vector<double> extents = [&] {
        std::ifstream in(fs::path(*path).replace_extension(".txt"));
        std::vector<double> v;
        double x;
        while (in >> x) v.push_back(x);
        return v;
      }();
      ASSERT_EQ(extents.size(), 3u);
      EXPECT_NEAR(model.normalization.box_diagonal, Eigen::Vector3d(extents[0], extents[1], extents[2]).norm(), 1e-5);
      EXPECT_NEAR(model.mesh_in_object.Bounds().diagonal().norm(), 1.0, 1e-6);
      ++real_models;
    }
  }
  EXPECT_EQ(camera_objects, 2);
  EXPECT_EQ(real_models, 5);
}

// --- glTF ---------------------------------------------------------------

TEST(GlbExportTest, NodesExtrasMaterialsAndCamera) {
  const Scene scene = Tabletop();
  const fs::path path = MakeTempDir("glb") / "scene.glb";
  WriteSceneGlb(path, scene);
  const nlohmann::json gltf = ReadGlbJson(path);
  EXPECT_EQ(gltf["asset"]["version"], "2.0");
  EXPECT_FALSE(gltf.contains("extensionsUsed")) << gltf["extensionsUsed"];
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const ObjectPose& p = scene.objects[k].pose;
    const nlohmann::json* node = FindNode(gltf, scene.ObjectName(k));
    ASSERT_NE(node, nullptr) << scene.ObjectName(k);
    const nlohmann::json& extras = (*node)["extras"];
    EXPECT_EQ(extras["instance_id"], p.instance_id);
    EXPECT_EQ(extras["category"], std::string(Name(p.category)));
    EXPECT_EQ(extras["score"], 1.0);
    EXPECT_NEAR(extras["scale"].get<double>(), p.camera_from_object.scale, 1e-12);
    EXPECT_NEAR(extras["translation_m"][2].get<double>(), p.camera_from_object.translation.z(), 1e-12);
    EXPECT_NEAR(extras["size_m"][1].get<double>(), p.MetricSize().y(), 1e-12);
    EXPECT_EQ(extras["camera_from_object"].size(), 4u);
    // The node's transform is the pose (column-major matrix).
    const auto& m = (*node)["matrix"];
    ASSERT_EQ(m.size(), 16u);
    const Eigen::Matrix4d pose = p.camera_from_object.ToMatrix();
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[4 * c + r].get<double>(), pose(r, c), 1e-6);
    }
    // Its material is its category's.
    const int mesh = (*node)["mesh"];
    const int material = gltf["meshes"][mesh]["primitives"][0]["material"];
    EXPECT_EQ(gltf["materials"][material]["name"], std::string(Name(p.category)));
  }
  EXPECT_EQ(gltf["materials"].size(), 4u);  // one per category present
  const nlohmann::json* camera = FindNode(gltf, "camera");
  ASSERT_NE(camera, nullptr);
  EXPECT_EQ((*camera)["camera"], 0);
  EXPECT_EQ((*camera)["extras"]["fx"], scene.intrinsics.fx);
  EXPECT_EQ((*camera)["extras"]["cy"], scene.intrinsics.cy);
  const auto& perspective = gltf["cameras"][0]["perspective"];
  EXPECT_NEAR(perspective["yfov"].get<double>(), 2 * std::atan(60.0 / 150.0), 1e-12);
  EXPECT_NEAR(perspective["aspectRatio"].get<double>(), 160.0 / 120.0, 1e-12);
  EXPECT_EQ(FindNode(gltf, "camera_frame")->at("extras")["frame"], "tabletop");
}

// A scene's other cameras (a fused capture's frames) are camera nodes placed
// by their poses, each with a glTF camera of its own intrinsics.
TEST(GlbExportTest, MoreCamerasAreCameraNodes) {
  Scene scene = Tabletop();
  Intrinsics other = scene.intrinsics;
  other.fx = other.fy = 120.0;
  const Sim3d scene_from_camera(1.0, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())),
                                Eigen::Vector3d(0.3, -0.1, 0.05));
  scene.more_cameras = {{"frame/0001", other, scene_from_camera}, {"frame/0002", scene.intrinsics, Sim3d()}};
  const fs::path path = MakeTempDir("glb_cameras") / "scene.glb";
  WriteSceneGlb(path, scene);
  const nlohmann::json gltf = ReadGlbJson(path);
  ASSERT_EQ(gltf["cameras"].size(), 3u);
  const nlohmann::json* node = FindNode(gltf, "camera_1");
  ASSERT_NE(node, nullptr);
  EXPECT_EQ((*node)["camera"], 1);
  EXPECT_EQ((*node)["extras"]["frame"], "frame/0001");
  EXPECT_NEAR(gltf["cameras"][1]["perspective"]["yfov"].get<double>(), 2 * std::atan(60.0 / 120.0), 1e-12);
  // The node's transform: the pose, then the flip to glTF's camera axes.
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = flip(2, 2) = -1.0;
  const Eigen::Matrix4d expected = scene_from_camera.ToMatrix() * flip;
  const auto& m = (*node)["matrix"];
  ASSERT_EQ(m.size(), 16u);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[4 * c + r].get<double>(), expected(r, c), 1e-6);
  }
  EXPECT_EQ(FindNode(gltf, "camera_2")->at("camera"), 2);
  scene.more_cameras[0].scene_from_camera.scale = 2.0;
  EXPECT_THROW(scene.Check(), std::invalid_argument);
}

// assimp reads back what was written: nodes, meshes, transforms, the camera.
TEST(GlbExportTest, AssimpReadsItBack) {
  const Scene scene = Tabletop();
  const fs::path path = MakeTempDir("glb_readback") / "scene.glb";
  WriteSceneGlb(path, scene);
  Assimp::Importer importer;
  const aiScene* ai = importer.ReadFile(path.string(), 0);
  ASSERT_NE(ai, nullptr) << importer.GetErrorString();
  EXPECT_EQ(ai->mNumMeshes, scene.objects.size());
  EXPECT_EQ(ai->mNumCameras, 1u);
  EXPECT_GE(ai->mNumMaterials, 4u);
  const aiNode* root = ai->mRootNode->FindNode("camera_frame");
  ASSERT_NE(root, nullptr);
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const aiNode* node = ai->mRootNode->FindNode(scene.ObjectName(k).c_str());
    ASSERT_NE(node, nullptr) << scene.ObjectName(k);
    ASSERT_EQ(node->mNumMeshes, 1u);
    const aiMesh* mesh = ai->mMeshes[node->mMeshes[0]];
    const TriangleMesh& want = scene.objects[k].mesh_in_object;
    // assimp's glTF exporter joins identical vertices: compare as sets.
    std::set<std::array<float, 3>> want_vertices, got_vertices;
    for (int v = 0; v < want.NumVertices(); ++v) {
      want_vertices.insert({static_cast<float>(want.vertices(0, v)), static_cast<float>(want.vertices(1, v)),
                            static_cast<float>(want.vertices(2, v))});
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      got_vertices.insert({mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z});
    }
    EXPECT_EQ(mesh->mNumVertices, want_vertices.size());
    EXPECT_TRUE(got_vertices == want_vertices) << scene.ObjectName(k);
    EXPECT_EQ(mesh->mNumFaces, static_cast<unsigned>(want.NumFaces()));
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) m(r, c) = node->mTransformation[r][c];
    }
    EXPECT_TRUE(m.isApprox(scene.objects[k].pose.camera_from_object.ToMatrix(), 1e-6));
  }
  // With node transforms applied (ReadMesh), the scene is the camera-frame
  // scene turned by the root's 180 degrees about x.
  const TriangleMesh flat = ReadMesh(path);
  const Eigen::AlignedBox3d want = scene.MergedInCamera().Bounds();
  const Eigen::AlignedBox3d got = flat.Bounds();
  EXPECT_NEAR(got.min().x(), want.min().x(), 1e-5);
  EXPECT_NEAR(got.max().y(), -want.min().y(), 1e-5);
  EXPECT_NEAR(got.min().z(), -want.max().z(), 1e-5);
}

TEST(GlbExportTest, EmptySceneIsStillAFile) {
  Scene scene;
  scene.frame_name = "empty";
  scene.intrinsics = testing::SmallIntrinsics();
  const fs::path path = MakeTempDir("glb_empty") / "scene.glb";
  WriteSceneGlb(path, scene);
  const nlohmann::json gltf = ReadGlbJson(path);
  EXPECT_FALSE(gltf.contains("buffers"));
  EXPECT_NE(FindNode(gltf, "camera"), nullptr);
  EXPECT_EQ(gltf["cameras"].size(), 1u);
}

// --- PLY ----------------------------------------------------------------

// The PLY files open in PCL with their colours.
TEST(PlyExportTest, PclReadsPointsAndColours) {
  const Scene scene = Tabletop();
  const fs::path dir = MakeTempDir("ply_export");
  const ScenePlyFiles files = WriteScenePly(dir / "scene.ply", dir / "objects", scene);
  ASSERT_EQ(files.objects.size(), scene.objects.size());
  EXPECT_EQ(files.objects[1], dir / "objects/2_bottle.ply");
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    pcl::PointCloud<pcl::PointXYZRGB> cloud;
    ASSERT_EQ(pcl::io::loadPLYFile(files.objects[k].string(), cloud), 0) << files.objects[k];
    const TriangleMesh want = scene.ObjectInCamera(k);
    ASSERT_EQ(static_cast<int>(cloud.size()), want.NumVertices());
    const auto c = CategoryColor(scene.objects[k].pose.category);
    for (size_t i : {size_t{0}, cloud.size() - 1}) {
      EXPECT_EQ(cloud[i].r, c[0]);
      EXPECT_EQ(cloud[i].g, c[1]);
      EXPECT_EQ(cloud[i].b, c[2]);
      EXPECT_NEAR(cloud[i].x, want.vertices(0, i), 1e-6);
      EXPECT_NEAR(cloud[i].z, want.vertices(2, i), 1e-6);
    }
  }
  pcl::PointCloud<pcl::PointXYZRGB> merged;
  ASSERT_EQ(pcl::io::loadPLYFile(files.merged.string(), merged), 0);
  EXPECT_EQ(static_cast<int>(merged.size()), scene.MergedInCamera().NumVertices());
  std::set<std::array<uint8_t, 3>> colours;
  for (const auto& p : merged) colours.insert({p.r, p.g, p.b});
  EXPECT_EQ(colours.size(), 4u);  // one per category
  // The faces survive too (assimp).
  EXPECT_EQ(ReadMesh(files.merged).NumFaces(), scene.MergedInCamera().NumFaces());
}

}  // namespace
}  // namespace gcasp
