#include "gcasp/scene/scene.h"

#include <cmath>

#include <set>
#include <stdexcept>

namespace gcasp {

void Scene::Check() const {
  intrinsics.Check();
  for (size_t k = 0; k < objects.size(); ++k) {
    const SceneObject& o = objects[k];
    const std::string where = "scene " + frame_name + ": object " + std::to_string(k) + ": ";
    if (o.mesh_in_object.Empty()) throw std::invalid_argument(where + "mesh has no faces");
    try {
      o.mesh_in_object.Check();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + e.what());
    }
    if (!(o.pose.camera_from_object.scale > 0.0) || !o.pose.camera_from_object.translation.allFinite()) {
      throw std::invalid_argument(where + "pose must have a positive scale and a finite translation");
    }
  }
  for (const SceneCamera& c : more_cameras) {
    c.intrinsics.Check();
    if (std::abs(c.scene_from_camera.scale - 1.0) > 1e-9 || !c.scene_from_camera.translation.allFinite()) {
      throw std::invalid_argument("scene " + frame_name + ": camera " + c.name + ": pose must be rigid and finite");
    }
  }
}

std::string Scene::ObjectName(size_t k) const {
  const SceneObject& o = objects.at(k);
  const std::string category(Name(o.pose.category));
  bool unique = o.pose.instance_id >= 0;
  for (size_t j = 0; j < objects.size() && unique; ++j) {
    unique = j == k || objects[j].pose.instance_id != o.pose.instance_id;
  }
  if (unique) return std::to_string(o.pose.instance_id) + "_" + category;
  return "object" + std::to_string(k) + "_" + category;
}

TriangleMesh Scene::ObjectInCamera(size_t k) const {
  const SceneObject& o = objects.at(k);
  TriangleMesh mesh = o.mesh_in_object.Transformed(o.pose.camera_from_object);
  if (mesh.vertex_colors.cols() != mesh.NumVertices()) {
    const auto c = CategoryColor(o.pose.category);
    mesh.vertex_colors.resize(3, mesh.NumVertices());
    mesh.vertex_colors.row(0).setConstant(c[0]);
    mesh.vertex_colors.row(1).setConstant(c[1]);
    mesh.vertex_colors.row(2).setConstant(c[2]);
  }
  return mesh;
}

TriangleMesh Scene::MergedInCamera() const {
  TriangleMesh merged;
  merged.vertex_colors.resize(3, 0);
  for (size_t k = 0; k < objects.size(); ++k) {
    const TriangleMesh part = ObjectInCamera(k);
    if (merged.NumVertices() == 0) {
      merged = part;
    } else {
      merged.Append(part);
    }
  }
  return merged;
}

std::array<uint8_t, 3> CategoryColor(Category category) {
  // Tableau 10, one hue per category, readable over photos.
  switch (category) {
    case Category::kBottle:
      return {31, 119, 180};  // blue
    case Category::kBowl:
      return {255, 127, 14};  // orange
    case Category::kCamera:
      return {44, 160, 44};  // green
    case Category::kCan:
      return {214, 39, 40};  // red
    case Category::kLaptop:
      return {148, 103, 189};  // purple
    case Category::kMug:
      return {23, 190, 207};  // cyan
  }
  return {127, 127, 127};
}

}  // namespace gcasp
