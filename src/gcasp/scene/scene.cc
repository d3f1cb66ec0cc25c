#include "gcasp/scene/scene.h"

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
    case Category::kBottle: return {31, 119, 180};   // blue
    case Category::kBowl: return {255, 127, 14};     // orange
    case Category::kCamera: return {44, 160, 44};    // green
    case Category::kCan: return {214, 39, 40};       // red
    case Category::kLaptop: return {148, 103, 189};  // purple
    case Category::kMug: return {23, 190, 207};      // cyan
  }
  return {127, 127, 127};
}

TriangleMesh BoxMesh(const Eigen::Vector3d& size) {
  if (!(size.allFinite() && (size.array() > 0.0).all())) {
    throw std::invalid_argument("BoxMesh: size must be finite and positive");
  }
  TriangleMesh box;
  box.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    box.vertices.col(i) = 0.5 * size.cwiseProduct(
                                    Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1));
  }
  // Vertex i has x, y, z = +size/2 where bit 0, 1, 2 of i is set.
  constexpr int kFaces[12][3] = {{0, 4, 6}, {0, 6, 2},   // -x
                                 {1, 3, 7}, {1, 7, 5},   // +x
                                 {0, 1, 5}, {0, 5, 4},   // -y
                                 {2, 6, 7}, {2, 7, 3},   // +y
                                 {0, 2, 3}, {0, 3, 1},   // -z
                                 {4, 5, 7}, {4, 7, 6}};  // +z
  box.faces.resize(3, 12);
  for (int f = 0; f < 12; ++f) box.faces.col(f) << kFaces[f][0], kFaces[f][1], kFaces[f][2];
  return box;
}

}  // namespace gcasp
