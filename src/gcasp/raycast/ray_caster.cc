#include "gcasp/raycast/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "gcasp/core/logging.h"
#include "gcasp/raycast/embree_device.h"

namespace gcasp {
namespace {

// One mesh's data for ray queries: geometry and face normals.
struct ShapeData {
  TriangleMesh mesh;
  Eigen::Matrix3Xd face_normals;
};

std::shared_ptr<const ShapeData> MakeShapeData(const TriangleMesh& mesh) {
  mesh.Check();
  auto data = std::make_shared<ShapeData>();
  data->mesh = mesh;
  data->face_normals = data->mesh.FaceNormals();
  return data;
}

// A triangle geometry of `mesh` attached to `scene`; returns its id.
unsigned AttachTriangles(RTCScene scene, const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(EmbreeDevice(), RTC_GEOMETRY_TYPE_TRIANGLE);
  float* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                3 * sizeof(float), mesh.NumVertices()));
  for (int v = 0; v < mesh.NumVertices(); ++v) {
    for (int a = 0; a < 3; ++a) vertices[3 * v + a] = static_cast<float>(mesh.vertices(a, v));
  }
  unsigned* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.NumFaces()));
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    for (int a = 0; a < 3; ++a) indices[3 * f + a] = static_cast<unsigned>(mesh.faces(a, f));
  }
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  return id;
}

}  // namespace

struct RayCastShape::Impl {
  std::shared_ptr<const ShapeData> data;
  RTCScene scene = nullptr;
};

RayCastShape::RayCastShape(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->data = MakeShapeData(mesh);
  impl_->scene = rtcNewScene(EmbreeDevice());
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  AttachTriangles(impl_->scene, impl_->data->mesh);
  rtcCommitScene(impl_->scene);
}

RayCastShape::~RayCastShape() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
}

const TriangleMesh& RayCastShape::mesh() const { return impl_->data->mesh; }

struct RayCaster::Impl {
  struct Mesh {
    // The geometry data (shared with a RayCastShape for instances).
    std::shared_ptr<const ShapeData> data;
    std::shared_ptr<const RayCastShape> shape;  // keeps an instanced scene alive
    int id = -1;
    bool instance = false;
    Eigen::Matrix3d world_from_shape_rotation = Eigen::Matrix3d::Identity();
  };
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  bool committed = false;
  std::vector<Mesh> meshes;

  void RequireCommitted() const { CHECK(committed) << "RayCaster::Commit() must be called before queries"; }
};

RayCaster::RayCaster() : impl_(std::make_unique<Impl>()) {
  impl_->device = EmbreeDevice();
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
}

RayCaster::~RayCaster() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
}

void RayCaster::AddMesh(const TriangleMesh& mesh_in_world, int id) {
  Impl::Mesh m;
  m.data = MakeShapeData(mesh_in_world);
  m.id = id;
  const unsigned geometry_id = AttachTriangles(impl_->scene, m.data->mesh);
  CHECK_EQ(geometry_id, impl_->meshes.size());
  impl_->meshes.push_back(std::move(m));
  impl_->committed = false;
}

void RayCaster::AddInstance(std::shared_ptr<const RayCastShape> shape, const Sim3d& world_from_shape, int id) {
  CHECK(shape != nullptr);
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(geometry, shape->impl().scene);
  const Eigen::Matrix4d m = world_from_shape.ToMatrix();
  float transform[12];  // 3x4, column-major
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) transform[3 * c + r] = static_cast<float>(m(r, c));
  }
  rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, transform);
  rtcCommitGeometry(geometry);
  const unsigned geometry_id = rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  CHECK_EQ(geometry_id, impl_->meshes.size());
  Impl::Mesh entry;
  entry.data = shape->impl().data;
  entry.shape = std::move(shape);
  entry.id = id;
  entry.instance = true;
  entry.world_from_shape_rotation = world_from_shape.RotationMatrix();
  impl_->meshes.push_back(std::move(entry));
  impl_->committed = false;
}

void RayCaster::Commit() {
  rtcCommitScene(impl_->scene);
  const RTCError error = rtcGetDeviceError(impl_->device);
  if (error != RTC_ERROR_NONE) throw std::runtime_error("Embree: scene commit failed, error " + std::to_string(error));
  impl_->committed = true;
}

std::optional<RayHit> RayCaster::Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                           double t_near, double t_far) const {
  impl_->RequireCommitted();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(direction.x());
  rh.ray.dir_y = static_cast<float>(direction.y());
  rh.ray.dir_z = static_cast<float>(direction.z());
  rh.ray.tnear = static_cast<float>(t_near);
  rh.ray.tfar = std::isfinite(t_far) ? static_cast<float>(t_far) : std::numeric_limits<float>::infinity();
  rh.ray.mask = static_cast<unsigned>(-1);
  rh.ray.flags = 0;
  rh.ray.time = 0.0f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  const bool instanced = rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID;
  const Impl::Mesh& m = impl_->meshes[instanced ? rh.hit.instID[0] : rh.hit.geomID];
  RayHit hit;
  hit.t = rh.ray.tfar;
  hit.id = m.id;
  hit.primitive = static_cast<int>(rh.hit.primID);
  hit.normal = m.world_from_shape_rotation * m.data->face_normals.col(hit.primitive);
  return hit;
}

int RayCaster::CountCrossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  int crossings = 0;
  double t = 0.0;
  // Step past each hit by a relative epsilon; 1000 crossings is a safe cap.
  for (int i = 0; i < 1000; ++i) {
    const std::optional<RayHit> hit = Intersect(origin, direction, t);
    if (!hit) break;
    ++crossings;
    t = hit->t + 1e-6 * std::max(1.0, hit->t);
  }
  return crossings;
}

DepthImages RayCaster::Render(const Intrinsics& intrinsics, const Sim3d& camera_from_world) const {
  return Render(intrinsics, camera_from_world, intrinsics.UnitRays());
}

DepthImages RayCaster::Render(const Intrinsics& intrinsics, const Sim3d& camera_from_world,
                              const Eigen::Matrix3Xd& unit_rays) const {
  impl_->RequireCommitted();
  intrinsics.Check();
  CHECK_EQ(unit_rays.cols(), static_cast<Eigen::Index>(intrinsics.width) * intrinsics.height)
      << "Render: unit_rays must be the intrinsics' UnitRays()";
  CHECK(std::abs(camera_from_world.scale - 1.0) < 1e-9) << "Render needs a rigid camera_from_world";
  const Sim3d world_from_camera = camera_from_world.Inverse();
  const Eigen::Matrix3d world_from_camera_rotation = world_from_camera.RotationMatrix();
  const Eigen::Matrix3d camera_from_world_rotation = camera_from_world.RotationMatrix();
  const Eigen::Vector3d origin = world_from_camera.translation;
  DepthImages out;
  out.depth_m = cv::Mat(intrinsics.height, intrinsics.width, CV_32FC1, cv::Scalar(0));
  out.ids = cv::Mat(intrinsics.height, intrinsics.width, CV_32SC1, cv::Scalar(-1));
  out.points_in_world = cv::Mat(intrinsics.height, intrinsics.width, CV_32FC3, cv::Scalar::all(0));
  out.normals_in_camera = cv::Mat(intrinsics.height, intrinsics.width, CV_32FC3, cv::Scalar::all(0));
  // Coherent primary rays in packets of 4x4 pixels (rtcIntersect16).
  const int tiles_x = (intrinsics.width + 3) / 4, tiles_y = (intrinsics.height + 3) / 4;
#pragma omp parallel for schedule(dynamic, 4)
  for (int tile = 0; tile < tiles_x * tiles_y; ++tile) {
    const int u0 = 4 * (tile % tiles_x), v0 = 4 * (tile / tiles_x);
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rays;
    Eigen::Vector3d directions_in_camera[16], directions_in_world[16];
    for (int k = 0; k < 16; ++k) {
      const int u = u0 + k % 4, v = v0 + k / 4;
      valid[k] = u < intrinsics.width && v < intrinsics.height ? -1 : 0;
      // (Lanes beyond the image, not traced, take the optical axis.)
      const Eigen::Vector3d ray_in_camera =
          valid[k] ? Eigen::Vector3d(unit_rays.col(static_cast<Eigen::Index>(v) * intrinsics.width + u))
                   : Eigen::Vector3d::UnitZ();
      directions_in_camera[k] = ray_in_camera;
      directions_in_world[k] = world_from_camera_rotation * ray_in_camera;
      const Eigen::Vector3d& d = directions_in_world[k];
      rays.ray.org_x[k] = static_cast<float>(origin.x());
      rays.ray.org_y[k] = static_cast<float>(origin.y());
      rays.ray.org_z[k] = static_cast<float>(origin.z());
      rays.ray.dir_x[k] = static_cast<float>(d.x());
      rays.ray.dir_y[k] = static_cast<float>(d.y());
      rays.ray.dir_z[k] = static_cast<float>(d.z());
      rays.ray.tnear[k] = 0.0f;
      rays.ray.tfar[k] = std::numeric_limits<float>::infinity();
      rays.ray.time[k] = 0.0f;
      rays.ray.mask[k] = static_cast<unsigned>(-1);
      rays.ray.id[k] = static_cast<unsigned>(k);
      rays.ray.flags[k] = 0;
      rays.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rays.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, impl_->scene, &context, &rays);
    for (int k = 0; k < 16; ++k) {
      if (!valid[k] || rays.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
      const int u = u0 + k % 4, v = v0 + k / 4;
      const bool instanced = rays.hit.instID[0][k] != RTC_INVALID_GEOMETRY_ID;
      const Impl::Mesh& m = impl_->meshes[instanced ? rays.hit.instID[0][k] : rays.hit.geomID[k]];
      const double t = rays.ray.tfar[k];
      out.depth_m.ptr<float>(v)[u] = static_cast<float>(t * directions_in_camera[k].z());
      out.ids.ptr<int32_t>(v)[u] = m.id;
      const Eigen::Vector3d p = origin + t * directions_in_world[k];
      out.points_in_world.ptr<cv::Vec3f>(v)[u] = cv::Vec3f(p.x(), p.y(), p.z());
      // Embree's geometric normal (in the instanced shape's frame): no
      // lookup into the mesh's face normals, whose cache misses cost more
      // than the normalisation.
      const Eigen::Vector3d n = camera_from_world_rotation *
                                (m.world_from_shape_rotation *
                                 Eigen::Vector3d(rays.hit.Ng_x[k], rays.hit.Ng_y[k], rays.hit.Ng_z[k]).normalized());
      out.normals_in_camera.ptr<cv::Vec3f>(v)[u] = cv::Vec3f(n.x(), n.y(), n.z());
    }
  }
  return out;
}

}  // namespace gcasp
