#include "gcasp/raycast/ray_caster.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <embree3/rtcore.h>

#include "gcasp/core/logging.h"

namespace gcasp {
namespace {

enum class Feature { kFace, kEdge01, kEdge12, kEdge20, kVertex0, kVertex1, kVertex2 };

// Closest point on triangle abc to p (Ericson, Real-Time Collision
// Detection, 5.1.5), with the feature it lies on.
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, Feature* feature) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return *feature = Feature::kVertex0, a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return *feature = Feature::kVertex1, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    *feature = Feature::kEdge01;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return *feature = Feature::kVertex2, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    *feature = Feature::kEdge20;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    *feature = Feature::kEdge12;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denominator = 1.0 / (va + vb + vc);
  *feature = Feature::kFace;
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

uint64_t EdgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b);
}

}  // namespace

struct RayCaster::Impl {
  struct Mesh {
    TriangleMesh mesh;
    int id = -1;
    Eigen::Matrix3Xd face_normals;
    Eigen::VectorXd face_areas;
    Eigen::Matrix3Xd vertex_normals;  // angle-weighted pseudo-normals
    std::unordered_map<uint64_t, Eigen::Vector3d> edge_normals;
  };
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  bool committed = false;
  std::vector<Mesh> meshes;

  void RequireCommitted() const { CHECK(committed) << "RayCaster::Commit() must be called before queries"; }

  Eigen::Vector3d PseudoNormal(const Mesh& m, int f, Feature feature) const {
    const Eigen::Vector3i face = m.mesh.faces.col(f);
    switch (feature) {
      case Feature::kFace: return m.face_normals.col(f);
      case Feature::kEdge01: return m.edge_normals.at(EdgeKey(face(0), face(1)));
      case Feature::kEdge12: return m.edge_normals.at(EdgeKey(face(1), face(2)));
      case Feature::kEdge20: return m.edge_normals.at(EdgeKey(face(2), face(0)));
      case Feature::kVertex0: return m.vertex_normals.col(face(0));
      case Feature::kVertex1: return m.vertex_normals.col(face(1));
      case Feature::kVertex2: return m.vertex_normals.col(face(2));
    }
    return Eigen::Vector3d::Zero();
  }

  struct ClosestQuery {
    const Impl* impl;
    Eigen::Vector3d query;
    double best_squared = std::numeric_limits<double>::infinity();
    double best_area = 0.0;
    unsigned geometry = RTC_INVALID_GEOMETRY_ID;
    int primitive = -1;
    Feature feature = Feature::kFace;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };

  static bool ClosestPointCallback(RTCPointQueryFunctionArguments* args) {
    auto* q = static_cast<ClosestQuery*>(args->userPtr);
    const auto& m = q->impl->meshes[args->geomID];
    const Eigen::Vector3i face = m.mesh.faces.col(args->primID);
    Feature feature;
    const Eigen::Vector3d p = ClosestOnTriangle(q->query, m.mesh.vertices.col(face(0)), m.mesh.vertices.col(face(1)),
                                                m.mesh.vertices.col(face(2)), &feature);
    const double squared = (p - q->query).squaredNorm();
    // Points on a shared edge or vertex are found from several triangles at
    // the same distance; prefer the largest triangle, so that a sliver (whose
    // normal and region test are unreliable) never decides the sign.
    const double area = m.face_areas(args->primID);
    const bool closer = squared < q->best_squared * (1.0 - 1e-9);
    const bool tie = !closer && squared <= q->best_squared * (1.0 + 1e-9) + 1e-30;
    if (closer || (tie && area > q->best_area)) {
      q->best_area = area;
      q->best_squared = squared;
      q->geometry = args->geomID;
      q->primitive = static_cast<int>(args->primID);
      q->feature = feature;
      q->point = p;
      // Shrink the search radius, with a margin so that float rounding in
      // Embree's traversal cannot prune a triangle that is closer in double.
      args->query->radius = static_cast<float>(std::sqrt(squared) * (1.0 + 1e-5) + 1e-7);
      return true;
    }
    return false;
  }
};

RayCaster::RayCaster() : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(nullptr);
  CHECK(impl_->device != nullptr) << "Embree: rtcNewDevice failed (error " << rtcGetDeviceError(nullptr) << ")";
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
}

RayCaster::~RayCaster() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

void RayCaster::AddMesh(const TriangleMesh& mesh_in_world, int id) {
  mesh_in_world.Check();
  Impl::Mesh m;
  m.mesh = mesh_in_world;
  m.id = id;
  m.face_normals = mesh_in_world.FaceNormals();
  m.face_areas.resize(mesh_in_world.NumFaces());
  for (int f = 0; f < mesh_in_world.NumFaces(); ++f) {
    const Eigen::Vector3i face = mesh_in_world.faces.col(f);
    m.face_areas(f) = 0.5 * (mesh_in_world.vertices.col(face(1)) - mesh_in_world.vertices.col(face(0)))
                                .cross(mesh_in_world.vertices.col(face(2)) - mesh_in_world.vertices.col(face(0)))
                                .norm();
  }
  // Pseudo-normals: vertices weighted by incident angles, edges by pi each.
  m.vertex_normals = Eigen::Matrix3Xd::Zero(3, mesh_in_world.NumVertices());
  for (int f = 0; f < mesh_in_world.NumFaces(); ++f) {
    const Eigen::Vector3d n = m.face_normals.col(f);
    for (int k = 0; k < 3; ++k) {
      const int i = mesh_in_world.faces(k, f), j = mesh_in_world.faces((k + 1) % 3, f),
                l = mesh_in_world.faces((k + 2) % 3, f);
      const Eigen::Vector3d e1 = (mesh_in_world.vertices.col(j) - mesh_in_world.vertices.col(i)).normalized();
      const Eigen::Vector3d e2 = (mesh_in_world.vertices.col(l) - mesh_in_world.vertices.col(i)).normalized();
      const double angle = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
      if (std::isfinite(angle)) m.vertex_normals.col(i) += angle * n;
      // (Eigen vectors are not zero-initialised: insert zero explicitly.)
      m.edge_normals.try_emplace(EdgeKey(i, j), Eigen::Vector3d::Zero()).first->second += n;
    }
  }
  for (int v = 0; v < m.vertex_normals.cols(); ++v) {
    const double length = m.vertex_normals.col(v).norm();
    if (length > 0.0) m.vertex_normals.col(v) /= length;
  }
  for (auto& [key, n] : m.edge_normals) {
    const double length = n.norm();
    if (length > 0.0) n /= length;
  }

  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  float* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh_in_world.NumVertices()));
  for (int v = 0; v < mesh_in_world.NumVertices(); ++v) {
    for (int a = 0; a < 3; ++a) vertices[3 * v + a] = static_cast<float>(mesh_in_world.vertices(a, v));
  }
  unsigned* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh_in_world.NumFaces()));
  for (int f = 0; f < mesh_in_world.NumFaces(); ++f) {
    for (int a = 0; a < 3; ++a) indices[3 * f + a] = static_cast<unsigned>(mesh_in_world.faces(a, f));
  }
  rtcCommitGeometry(geometry);
  const unsigned geometry_id = rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  CHECK_EQ(geometry_id, impl_->meshes.size());
  impl_->meshes.push_back(std::move(m));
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
  const Impl::Mesh& m = impl_->meshes[rh.hit.geomID];
  RayHit hit;
  hit.t = rh.ray.tfar;
  hit.id = m.id;
  hit.primitive = static_cast<int>(rh.hit.primID);
  hit.normal = m.face_normals.col(hit.primitive);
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

std::optional<ClosestPoint> RayCaster::Closest(const Eigen::Vector3d& query) const {
  impl_->RequireCommitted();
  if (impl_->meshes.empty()) return std::nullopt;
  RTCPointQuery point_query;
  point_query.x = static_cast<float>(query.x());
  point_query.y = static_cast<float>(query.y());
  point_query.z = static_cast<float>(query.z());
  point_query.time = 0.0f;
  point_query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  Impl::ClosestQuery q{impl_.get(), query};
  rtcPointQuery(impl_->scene, &point_query, &context, Impl::ClosestPointCallback, &q);
  if (q.primitive < 0) return std::nullopt;
  const Impl::Mesh& m = impl_->meshes[q.geometry];
  ClosestPoint result;
  result.point = q.point;
  result.distance = std::sqrt(q.best_squared);
  result.id = m.id;
  result.primitive = q.primitive;
  result.pseudo_normal = impl_->PseudoNormal(m, q.primitive, q.feature);
  return result;
}

DepthImages RayCaster::Render(const Intrinsics& intrinsics, const Sim3d& camera_from_world) const {
  impl_->RequireCommitted();
  intrinsics.Check();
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
#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < intrinsics.height; ++v) {
    for (int u = 0; u < intrinsics.width; ++u) {
      const Eigen::Vector3d ray_in_camera = intrinsics.Unproject(u, v, 1.0).normalized();
      const std::optional<RayHit> hit = Intersect(origin, world_from_camera_rotation * ray_in_camera);
      if (!hit) continue;
      out.depth_m.at<float>(v, u) = static_cast<float>(hit->t * ray_in_camera.z());
      out.ids.at<int32_t>(v, u) = hit->id;
      const Eigen::Vector3d p = origin + hit->t * (world_from_camera_rotation * ray_in_camera);
      out.points_in_world.at<cv::Vec3f>(v, u) = cv::Vec3f(p.x(), p.y(), p.z());
      const Eigen::Vector3d n = camera_from_world_rotation * hit->normal;
      out.normals_in_camera.at<cv::Vec3f>(v, u) = cv::Vec3f(n.x(), n.y(), n.z());
    }
  }
  return out;
}

}  // namespace gcasp
