#include "render/tabletop_meshes.h"

#include <map>
#include <mutex>

#include "gcasp/core/nocs.h"
#include "gcasp/mesh/marching_cubes.h"

namespace gcasp::testing {

const TabletopMeshes& ExampleTabletopMeshes(double spacing_m) {
  static std::mutex mutex;
  static std::map<double, TabletopMeshes> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(spacing_m); it != cache.end()) return it->second;
  TabletopMeshes t;
  t.sdf = ExampleTabletop();
  // Every example object fits in |x|, |z| < 0.1, -0.01 < y < 0.25.
  const Eigen::Vector3d lo(-0.1, -0.01, -0.1), hi(0.1, 0.25, 0.1);
  const Eigen::Vector3i size = ((hi - lo) / spacing_m).array().ceil().cast<int>() + 1;
  for (const testing::SceneObject& o : t.sdf.objects()) {
    ScalarGrid grid(size, lo, spacing_m);
    for (int k = 0; k < size.z(); ++k) {
      for (int j = 0; j < size.y(); ++j) {
        for (int i = 0; i < size.x(); ++i) grid.at(i, j, k) = static_cast<float>(o.sdf(grid.Point(i, j, k)));
      }
    }
    const TriangleMesh mesh_in_sdf = ExtractIsosurface(grid);
    const NocsNormalization n = ComputeNocsNormalization(mesh_in_sdf.vertices);
    t.meshes_in_nocs.push_back(mesh_in_sdf.Transformed(n.nocs_from_model()));
    t.world_from_nocs.push_back(o.world_from_object * n.nocs_from_model().Inverse());
    t.nocs_sizes.push_back(n.nocs_size);
  }
  return cache.emplace(spacing_m, std::move(t)).first->second;
}

Scene TabletopScene(const Intrinsics& intrinsics, const Sim3d& camera_from_world, double spacing_m) {
  const TabletopMeshes& t = ExampleTabletopMeshes(spacing_m);
  Scene scene;
  scene.frame_name = "tabletop";
  scene.intrinsics = intrinsics;
  for (size_t k = 0; k < t.meshes_in_nocs.size(); ++k) {
    gcasp::SceneObject o;
    o.pose.instance_id = t.sdf.objects()[k].instance_id;
    o.pose.category = t.sdf.objects()[k].category;
    o.pose.camera_from_object = camera_from_world * t.world_from_nocs[k];
    o.pose.nocs_size = t.nocs_sizes[k];
    o.pose.model = "sdf_tabletop/" + std::string(Name(o.pose.category));
    o.mesh_in_object = t.meshes_in_nocs[k];
    o.mesh_source = "sdf";
    scene.objects.push_back(std::move(o));
  }
  return scene;
}

Intrinsics SmallIntrinsics() {
  Intrinsics in;
  in.width = 160;
  in.height = 120;
  in.fx = in.fy = 150.0;
  in.cx = 79.5;
  in.cy = 59.5;
  return in;
}

Sim3d TabletopView() { return LookAtTable(0.5, 40.0, -25.0); }

}  // namespace gcasp::testing
