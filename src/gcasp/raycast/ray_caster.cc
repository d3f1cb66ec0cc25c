#include "gcasp/raycast/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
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

// One mesh's data for queries: geometry, face normals and areas, and the
// angle-weighted pseudo-normals of vertices and edges.
struct ShapeData {
  TriangleMesh mesh;
  Eigen::Matrix3Xd face_normals;
  Eigen::VectorXd face_areas;
  Eigen::Matrix3Xd vertex_normals;
  // Sorted by key (EdgeKey of the two vertex indices).
  std::vector<std::pair<uint64_t, Eigen::Vector3d>> edge_normals;

  const Eigen::Vector3d& EdgeNormal(int a, int b) const {
    const uint64_t key = EdgeKey(a, b);
    const auto it = std::lower_bound(edge_normals.begin(), edge_normals.end(), key,
                                     [](const auto& entry, uint64_t k) { return entry.first < k; });
    CHECK(it != edge_normals.end() && it->first == key) << "edge " << a << "-" << b << " not in the mesh";
    return it->second;
  }
};

std::shared_ptr<const ShapeData> MakeShapeData(const TriangleMesh& mesh_in) {
  mesh_in.Check();
  auto data = std::make_shared<ShapeData>();
  ShapeData& m = *data;
  m.mesh = mesh_in;
  const TriangleMesh& mesh = m.mesh;
  m.face_normals = mesh.FaceNormals();
  m.face_areas.resize(mesh.NumFaces());
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    const Eigen::Vector3i face = mesh.faces.col(f);
    m.face_areas(f) = 0.5 * (mesh.vertices.col(face(1)) - mesh.vertices.col(face(0)))
                                .cross(mesh.vertices.col(face(2)) - mesh.vertices.col(face(0)))
                                .norm();
  }
  // Pseudo-normals: vertices weighted by incident angles, edges by pi each.
  m.vertex_normals = Eigen::Matrix3Xd::Zero(3, mesh.NumVertices());
  std::vector<std::pair<uint64_t, Eigen::Vector3d>> half_edges;
  half_edges.reserve(3 * static_cast<size_t>(mesh.NumFaces()));
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    const Eigen::Vector3d n = m.face_normals.col(f);
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.faces(k, f), j = mesh.faces((k + 1) % 3, f), l = mesh.faces((k + 2) % 3, f);
      const Eigen::Vector3d e1 = (mesh.vertices.col(j) - mesh.vertices.col(i)).normalized();
      const Eigen::Vector3d e2 = (mesh.vertices.col(l) - mesh.vertices.col(i)).normalized();
      const double angle = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
      if (std::isfinite(angle)) m.vertex_normals.col(i) += angle * n;
      half_edges.emplace_back(EdgeKey(i, j), n);
    }
  }
  for (int v = 0; v < m.vertex_normals.cols(); ++v) {
    const double length = m.vertex_normals.col(v).norm();
    if (length > 0.0) m.vertex_normals.col(v) /= length;
  }
  // Sum the face normals on each edge (sorting brings its half-edges together).
  std::sort(half_edges.begin(), half_edges.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t i = 0; i < half_edges.size();) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t j = i;
    for (; j < half_edges.size() && half_edges[j].first == half_edges[i].first; ++j) sum += half_edges[j].second;
    const double length = sum.norm();
    m.edge_normals.emplace_back(half_edges[i].first, length > 0.0 ? Eigen::Vector3d(sum / length) : sum);
    i = j;
  }
  return data;
}

// One Embree device for the process (thread-safe; scenes may share it).
RTCDevice SharedDevice() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    CHECK(d != nullptr) << "Embree: rtcNewDevice failed (error " << rtcGetDeviceError(nullptr) << ")";
    return d;
  }();
  return device;
}

// A triangle geometry of `mesh` attached to `scene`; returns its id.
unsigned AttachTriangles(RTCScene scene, const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(SharedDevice(), RTC_GEOMETRY_TYPE_TRIANGLE);
  float* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.NumVertices()));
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
  impl_->scene = rtcNewScene(SharedDevice());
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
  // Closest-point queries need a committed scene of meshes (no instances).
  void RequireClosestQueries() const {
    RequireCommitted();
    for (const Mesh& m : meshes) CHECK(!m.instance) << "RayCaster::Closest does not support instances";
  }

  // The closest surface point if it lies within `radius` of the query: one
  // point query of that ball (callers check the scene).
  std::optional<ClosestPoint> SearchBall(const Eigen::Vector3d& query, double radius) const;

  Eigen::Vector3d PseudoNormal(const ShapeData& m, int f, Feature feature) const {
    const Eigen::Vector3i face = m.mesh.faces.col(f);
    switch (feature) {
      case Feature::kFace: return m.face_normals.col(f);
      case Feature::kEdge01: return m.EdgeNormal(face(0), face(1));
      case Feature::kEdge12: return m.EdgeNormal(face(1), face(2));
      case Feature::kEdge20: return m.EdgeNormal(face(2), face(0));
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
    const ShapeData& m = *q->impl->meshes[args->geomID].data;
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

std::optional<ClosestPoint> RayCaster::Impl::SearchBall(const Eigen::Vector3d& query, double radius) const {
  ClosestQuery q{this, query};
  RTCPointQuery point_query;
  point_query.x = static_cast<float>(query.x());
  point_query.y = static_cast<float>(query.y());
  point_query.z = static_cast<float>(query.z());
  point_query.time = 0.0f;
  point_query.radius = std::isfinite(radius) ? static_cast<float>(radius * (1.0 + 1e-6) + 1e-9)
                                             : std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene, &point_query, &context, ClosestPointCallback, &q);
  // Triangles outside the ball were not searched: a point found beyond it
  // (possible with the float margin) may not be the closest.
  if (q.primitive < 0 || std::sqrt(q.best_squared) > radius) return std::nullopt;
  const ShapeData& m = *meshes[q.geometry].data;
  ClosestPoint result;
  result.point = q.point;
  result.distance = std::sqrt(q.best_squared);
  result.id = meshes[q.geometry].id;
  result.primitive = q.primitive;
  result.pseudo_normal = PseudoNormal(m, q.primitive, q.feature);
  return result;
}

RayCaster::RayCaster() : impl_(std::make_unique<Impl>()) {
  impl_->device = SharedDevice();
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

std::optional<ClosestPoint> RayCaster::Closest(const Eigen::Vector3d& query, double max_distance) const {
  impl_->RequireClosestQueries();
  if (impl_->meshes.empty()) return std::nullopt;
  // Point queries are cheap when the radius is small: search a growing ball
  // (x1.15 per round: the last ball then holds few triangles beyond the
  // closest) instead of starting from an infinite one.
  RTCBounds bounds;
  rtcGetSceneBounds(impl_->scene, &bounds);
  const double extent = std::sqrt(std::pow(bounds.upper_x - bounds.lower_x, 2) + std::pow(bounds.upper_y - bounds.lower_y, 2) +
                                  std::pow(bounds.upper_z - bounds.lower_z, 2));
  const double first_radius = std::isfinite(max_distance) ? max_distance * (1.0 + 1e-6) + 1e-9 : 0.01 * extent;
  for (double radius = first_radius;; radius *= 1.15) {
    const bool last = radius > 4.0 * extent;
    auto found = impl_->SearchBall(query, last ? std::numeric_limits<double>::infinity() : radius);
    if (found || last) return found;
  }
}

std::optional<ClosestPoint> RayCaster::ClosestWithin(const Eigen::Vector3d& query, double radius) const {
  impl_->RequireClosestQueries();
  if (impl_->meshes.empty()) return std::nullopt;
  return impl_->SearchBall(query, radius);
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
  // Coherent primary rays in packets of 4x4 pixels (rtcIntersect16).
  const int tiles_x = (intrinsics.width + 3) / 4, tiles_y = (intrinsics.height + 3) / 4;
#pragma omp parallel for schedule(dynamic, 4)
  for (int tile = 0; tile < tiles_x * tiles_y; ++tile) {
    const int u0 = 4 * (tile % tiles_x), v0 = 4 * (tile / tiles_x);
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rays;
    Eigen::Vector3d directions_in_camera[16];
    for (int k = 0; k < 16; ++k) {
      const int u = u0 + k % 4, v = v0 + k / 4;
      valid[k] = u < intrinsics.width && v < intrinsics.height ? -1 : 0;
      const Eigen::Vector3d ray_in_camera = intrinsics.Unproject(u, v, 1.0).normalized();
      directions_in_camera[k] = ray_in_camera;
      const Eigen::Vector3d d = world_from_camera_rotation * ray_in_camera;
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
      out.depth_m.at<float>(v, u) = static_cast<float>(t * directions_in_camera[k].z());
      out.ids.at<int32_t>(v, u) = m.id;
      const Eigen::Vector3d p = origin + t * (world_from_camera_rotation * directions_in_camera[k]);
      out.points_in_world.at<cv::Vec3f>(v, u) = cv::Vec3f(p.x(), p.y(), p.z());
      const Eigen::Vector3d n =
          camera_from_world_rotation * (m.world_from_shape_rotation * m.data->face_normals.col(rays.hit.primID[k]));
      out.normals_in_camera.at<cv::Vec3f>(v, u) = cv::Vec3f(n.x(), n.y(), n.z());
    }
  }
  return out;
}

}  // namespace gcasp
