#include "gcasp/scene/scene_export.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/mesh/mesh_io.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr char kCameraFrameNode[] = "camera_frame";
constexpr char kCameraNode[] = "camera";

aiMatrix4x4 ToAi(const Eigen::Matrix4d& m) {
  aiMatrix4x4 a;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) a[r][c] = static_cast<ai_real>(m(r, c));
  }
  return a;
}

// 180 degrees about x: OpenCV camera axes <-> glTF camera axes.
// The node of Scene::more_cameras[k] ("camera_1", ...).
std::string MoreCameraNodeName(size_t k) { return std::string(kCameraNode) + "_" + std::to_string(k + 1); }

Eigen::Matrix4d FlipYZ() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(1, 1) = m(2, 2) = -1.0;
  return m;
}

nlohmann::json RowMajor(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Builds the assimp scene; the aiScene owns everything it points to.
std::unique_ptr<aiScene> BuildAssimpScene(const Scene& scene) {
  auto ai = std::make_unique<aiScene>();
  ai->mRootNode = new aiNode(kCameraFrameNode);
  ai->mRootNode->mTransformation = ToAi(FlipYZ());

  // One material per category present, in category order.
  std::map<Category, unsigned> material_of;
  for (const SceneObject& o : scene.objects) material_of.emplace(o.pose.category, 0);
  ai->mNumMaterials = static_cast<unsigned>(std::max<size_t>(material_of.size(), 1));
  ai->mMaterials = new aiMaterial*[ai->mNumMaterials];
  unsigned index = 0;
  for (auto& [category, material] : material_of) {
    material = index;
    auto* m = new aiMaterial;
    const aiString name{std::string(Name(category))};
    m->AddProperty(&name, AI_MATKEY_NAME);
    const Eigen::Vector3d c = CategoryColor01(category);
    const aiColor4D color(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()), 1.0f);
    m->AddProperty(&color, 1, AI_MATKEY_BASE_COLOR);
    m->AddProperty(&color, 1, AI_MATKEY_COLOR_DIFFUSE);
    const float roughness = 0.8f, metallic = 0.0f;
    m->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
    m->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
    ai->mMaterials[index++] = m;
  }
  if (material_of.empty()) {  // assimp wants a material even without meshes
    auto* m = new aiMaterial;
    const aiString name{std::string("default")};
    m->AddProperty(&name, AI_MATKEY_NAME);
    ai->mMaterials[0] = m;
  }

  const size_t n = scene.objects.size();
  ai->mNumMeshes = static_cast<unsigned>(n);
  ai->mMeshes = n > 0 ? new aiMesh*[n] : nullptr;
  std::vector<aiNode*> children;
  for (size_t k = 0; k < n; ++k) {
    const SceneObject& o = scene.objects[k];
    const TriangleMesh& mesh = o.mesh_in_object;
    auto* m = new aiMesh;
    m->mName = scene.ObjectName(k);
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mMaterialIndex = material_of.at(o.pose.category);
    m->mNumVertices = static_cast<unsigned>(mesh.NumVertices());
    m->mVertices = new aiVector3D[m->mNumVertices];
    for (int v = 0; v < mesh.NumVertices(); ++v) {
      m->mVertices[v] = aiVector3D(static_cast<ai_real>(mesh.vertices(0, v)), static_cast<ai_real>(mesh.vertices(1, v)),
                                   static_cast<ai_real>(mesh.vertices(2, v)));
    }
    m->mNumFaces = static_cast<unsigned>(mesh.NumFaces());
    m->mFaces = new aiFace[m->mNumFaces];
    for (int f = 0; f < mesh.NumFaces(); ++f) {
      m->mFaces[f].mNumIndices = 3;
      m->mFaces[f].mIndices =
          new unsigned[3]{static_cast<unsigned>(mesh.faces(0, f)), static_cast<unsigned>(mesh.faces(1, f)),
                          static_cast<unsigned>(mesh.faces(2, f))};
    }
    ai->mMeshes[k] = m;
    auto* node = new aiNode(scene.ObjectName(k));
    node->mTransformation = ToAi(o.pose.camera_from_object.ToMatrix());
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{static_cast<unsigned>(k)};
    children.push_back(node);
  }
  // The glTF camera looks along its -z with y up: in the camera frame that
  // is the flip again (so that its world transform is the identity).
  auto* camera = new aiNode(kCameraNode);
  camera->mTransformation = ToAi(FlipYZ());
  children.push_back(camera);
  for (size_t k = 0; k < scene.more_cameras.size(); ++k) {
    auto* more = new aiNode(MoreCameraNodeName(k));
    more->mTransformation = ToAi(scene.more_cameras[k].scene_from_camera.ToMatrix() * FlipYZ());
    children.push_back(more);
  }
  ai->mRootNode->addChildren(static_cast<unsigned>(children.size()), children.data());
  return ai;
}

struct Glb {
  nlohmann::json json;
  std::string bin;
};

uint32_t ReadU32(const std::string& data, size_t offset) {
  uint32_t value = 0;
  std::memcpy(&value, data.data() + offset, 4);
  return value;
}

void AppendU32(std::string& out, uint32_t value) { out.append(reinterpret_cast<const char*>(&value), 4); }

Glb ParseGlb(const std::string& data, const fs::path& path) {
  auto fail = [&](const std::string& what) { return std::runtime_error(path.string() + ": " + what); };
  if (data.size() < 20 || ReadU32(data, 0) != kGlbMagic || ReadU32(data, 4) != 2) {
    throw fail("not a glTF 2.0 binary file");
  }
  Glb glb;
  size_t offset = 12;
  while (offset + 8 <= data.size()) {
    const uint32_t length = ReadU32(data, offset), type = ReadU32(data, offset + 4);
    if (offset + 8 + length > data.size()) throw fail("truncated chunk");
    const std::string chunk = data.substr(offset + 8, length);
    if (type == kChunkJson) {
      glb.json = nlohmann::json::parse(chunk);
    } else if (type == kChunkBin) {
      glb.bin = chunk;
    }
    offset += 8 + length;
  }
  if (glb.json.is_null()) throw fail("no JSON chunk");
  return glb;
}

std::string SerializeGlb(const Glb& glb) {
  std::string json = glb.json.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  std::string bin = glb.bin;
  while (bin.size() % 4 != 0) bin.push_back('\0');
  std::string out;
  const uint32_t total =
      12 + 8 + static_cast<uint32_t>(json.size()) + (bin.empty() ? 0 : 8 + static_cast<uint32_t>(bin.size()));
  AppendU32(out, kGlbMagic);
  AppendU32(out, 2);
  AppendU32(out, total);
  AppendU32(out, static_cast<uint32_t>(json.size()));
  AppendU32(out, kChunkJson);
  out += json;
  if (!bin.empty()) {
    AppendU32(out, static_cast<uint32_t>(bin.size()));
    AppendU32(out, kChunkBin);
    out += bin;
  }
  return out;
}

// Every extension name used under an "extensions" object anywhere.
void CollectExtensions(const nlohmann::json& j, std::set<std::string>& used) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "extensions" && it->is_object()) {
        for (auto e = it->begin(); e != it->end(); ++e) used.insert(e.key());
      }
      CollectExtensions(*it, used);
    }
  } else if (j.is_array()) {
    for (const auto& element : j) CollectExtensions(element, used);
  }
}

// A perspective glTF camera of `in` (the principal point, which glTF cannot
// express, in its extras).
nlohmann::json GltfCamera(const std::string& name, const Intrinsics& in, const GlbExportOptions& options) {
  const double yfov = 2.0 * std::atan(0.5 * in.height / in.fy);
  const double aspect = (in.width / in.fx) / (in.height / in.fy);  // tan(xfov/2) / tan(yfov/2)
  return {
      {"name", name},
      {"type", "perspective"},
      {"perspective", {{"yfov", yfov}, {"aspectRatio", aspect}, {"znear", options.znear_m}, {"zfar", options.zfar_m}}},
      {"extras",
       {{"fx", in.fx}, {"fy", in.fy}, {"cx", in.cx}, {"cy", in.cy}, {"width", in.width}, {"height", in.height}}}};
}

// Adds what assimp 5.2's glTF 2 exporter leaves out: node extras, the
// camera; and declares only the extensions actually used.
void Augment(nlohmann::json& gltf, const Scene& scene, const GlbExportOptions& options) {
  const Intrinsics& in = scene.intrinsics;
  std::map<std::string, size_t> object_by_name;
  for (size_t k = 0; k < scene.objects.size(); ++k) object_by_name[scene.ObjectName(k)] = k;
  std::map<std::string, size_t> more_camera_by_name;
  for (size_t k = 0; k < scene.more_cameras.size(); ++k) more_camera_by_name[MoreCameraNodeName(k)] = k;
  nlohmann::json& nodes = gltf.at("nodes");
  bool camera_found = false;
  for (nlohmann::json& node : nodes) {
    const std::string name = node.value("name", "");
    if (name == kCameraFrameNode) {
      node["extras"] = {{"frame", scene.frame_name},
                        {"convention",
                         "children are in the OpenCV camera frame (x right, y down, z forward, metres); "
                         "this node's rotation turns them into glTF's y-up view"}};
    } else if (name == kCameraNode) {
      camera_found = true;
      node["camera"] = 0;
      node["extras"] = {{"width", in.width}, {"height", in.height}, {"fx", in.fx},
                        {"fy", in.fy},       {"cx", in.cx},         {"cy", in.cy}};
    } else if (auto c = more_camera_by_name.find(name); c != more_camera_by_name.end()) {
      const SceneCamera& camera = scene.more_cameras[c->second];
      node["camera"] = c->second + 1;
      node["extras"] = {{"frame", camera.name}, {"scene_from_camera", RowMajor(camera.scene_from_camera.ToMatrix())}};
    } else if (auto it = object_by_name.find(name); it != object_by_name.end()) {
      const SceneObject& o = scene.objects[it->second];
      const ObjectPose& p = o.pose;
      node["extras"] = {{"instance_id", p.instance_id},
                        {"category", std::string(Name(p.category))},
                        {"category_id", Id(p.category)},
                        {"score", p.score},
                        {"model", p.model},
                        {"mesh_source", o.mesh_source},
                        {"nocs_size", Vec(p.nocs_size)},
                        {"size_m", Vec(p.MetricSize())},
                        {"scale", p.camera_from_object.scale},
                        {"rotation", RowMajor(p.camera_from_object.RotationMatrix())},
                        {"translation_m", Vec(p.camera_from_object.translation)},
                        {"camera_from_object", RowMajor(p.camera_from_object.ToMatrix())}};
    }
  }
  CHECK(camera_found) << "assimp dropped the camera node";
  gltf["cameras"] = nlohmann::json::array({GltfCamera(kCameraNode, in, options)});
  for (size_t k = 0; k < scene.more_cameras.size(); ++k) {
    const SceneCamera& c = scene.more_cameras[k];
    gltf["cameras"].push_back(GltfCamera(MoreCameraNodeName(k), c.intrinsics, options));
    gltf["cameras"].back()["extras"]["frame"] = c.name;
  }
  gltf["asset"]["extras"] = {{"written_by", "gcasp"}};
  if (scene.objects.empty()) {  // no geometry: no (empty) buffer, no material
    for (const char* key : {"buffers", "bufferViews", "accessors", "meshes", "materials"}) gltf.erase(key);
  }
  gltf.erase("extensionsUsed");
  std::set<std::string> used;
  CollectExtensions(gltf, used);
  if (!used.empty()) gltf["extensionsUsed"] = used;
}

}  // namespace

void GlbExportOptions::Check() const {
  if (!(std::isfinite(znear_m) && znear_m > 0.0)) {
    throw std::invalid_argument("GlbExportOptions::znear_m must be finite and > 0");
  }
  if (!(std::isfinite(zfar_m) && zfar_m > znear_m)) {
    throw std::invalid_argument("GlbExportOptions::zfar_m must be finite and > znear_m");
  }
}

void WriteSceneGlb(const fs::path& path, const Scene& scene, const GlbExportOptions& options) {
  options.Check();
  scene.Check();
  const std::unique_ptr<aiScene> ai = BuildAssimpScene(scene);
  // Exported to memory: assimp does not check its file writes (a full disk
  // would give a short file); ours do.
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(ai.get(), "glb2");
  if (blob == nullptr || blob->data == nullptr) {
    throw std::runtime_error(path.string() + ": assimp cannot write glTF: " + exporter.GetErrorString());
  }
  Glb glb = ParseGlb(std::string(static_cast<const char*>(blob->data), blob->size), path);
  Augment(glb.json, scene, options);
  if (!glb.json.contains("buffers")) glb.bin.clear();
  WriteTextAtomically(path, SerializeGlb(glb));
}

ScenePlyFiles WriteScenePly(const fs::path& merged_path, const fs::path& objects_dir, const Scene& scene) {
  scene.Check();
  ScenePlyFiles files;
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    files.objects.push_back(objects_dir / (scene.ObjectName(k) + ".ply"));
    WriteMeshPly(files.objects.back(), scene.ObjectInCamera(k));
  }
  files.merged = merged_path;
  WriteMeshPly(merged_path, scene.MergedInCamera());
  return files;
}

}  // namespace gcasp
