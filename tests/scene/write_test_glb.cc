// Writes the .glb files the glTF validator test checks: the SDF tabletop,
// a scene with a fallback box and no colour, a scene with more cameras, an
// empty scene, and (with ../shared) NOCS frame CAMERA/val/00000/0000 with
// its ShapeNet meshes.
#include <filesystem>
#include <iostream>

#include "gcasp/io/dataset.h"
#include "gcasp/scene/model_lookup.h"
#include "gcasp/scene/scene_export.h"
#include "render/tabletop_meshes.h"
#include "support/test_data.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_test_glb OUT_DIR\n";
    return 2;
  }
  namespace fs = std::filesystem;
  using namespace gcasp;
  const fs::path out = argv[1];
  fs::remove_all(out);
  fs::create_directories(out);
  const Intrinsics in = gcasp::testing::SmallIntrinsics();
  WriteSceneGlb(out / "tabletop.glb", gcasp::testing::TabletopScene(in, gcasp::testing::TabletopView()));
  Scene boxes;
  boxes.frame_name = "boxes";
  boxes.intrinsics = NocsRealIntrinsics();
  SceneObject box;
  box.pose.instance_id = -1;
  box.pose.category = Category::kCamera;
  box.pose.nocs_size = Eigen::Vector3d(0.5, 0.6, 0.62);
  box.pose.camera_from_object =
      Sim3d(0.2, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY())), Eigen::Vector3d(0.05, 0.0, 0.7));
  box.mesh_in_object = BoxMesh(box.pose.nocs_size);
  box.mesh_source = "box";
  boxes.objects = {box, box};
  WriteSceneGlb(out / "boxes.glb", boxes);
  // A fused capture's scene: the tabletop seen by two more cameras.
  Scene cameras = gcasp::testing::TabletopScene(in, gcasp::testing::TabletopView());
  cameras.frame_name = "cameras";
  cameras.more_cameras = {
      {"0001", in, Sim3d(1.0, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())), {0.3, 0.0, 0.1})},
      {"0002", NocsRealIntrinsics(), Sim3d(1.0, Eigen::Quaterniond::Identity(), {-0.2, 0.05, 0.0})}};
  WriteSceneGlb(out / "cameras.glb", cameras);
  Scene empty;
  empty.frame_name = "empty";
  empty.intrinsics = in;
  WriteSceneGlb(out / "empty.glb", empty);
  if (const auto shared = gcasp::testing::SharedDir(); shared && fs::is_directory(*shared / "data/nocs")) {
    const fs::path root = *shared / "data/nocs";
    const auto dataset = OpenDataset(root);
    for (size_t i = 0; i < dataset->NumFrames(); ++i) {
      if (dataset->FrameName(i) != "CAMERA/val/00000/0000") continue;
      const FrameData data = dataset->ReadFrame(i);
      Scene scene;
      scene.frame_name = data.frame.name;
      scene.intrinsics = data.frame.intrinsics;
      for (const ObjectPose& pose : data.ground_truth) {
        const auto path = FindObjectModel(root, data.frame.name, pose);
        if (!path) continue;
        scene.objects.push_back({pose, LoadObjectModel(*path).mesh_in_object, path->string()});
      }
      WriteSceneGlb(out / "nocs_camera_val_00000_0000.glb", scene);
    }
  } else {
    std::cout << "../shared not found: NOCS frame not written\n";
  }
  std::cout << "wrote .glb files to " << out << "\n";
  return 0;
}
