#include "gcasp/raycast/ray_caster.h"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "gcasp/mesh/mesh_check.h"
#include "mesh/mesh_fixtures.h"

namespace gcasp {
namespace {

using testing::BoxMesh;
using testing::IcoSphere;
using testing::InTriangle;
using testing::UnitCube;

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Matrix3d Rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Entry distance of the ray o + t d into the box [lo, hi] (slab method)
// and the axis and side of the entry face; nothing for a miss.
struct SlabHit {
  double t;
  Eigen::Vector3d normal;
};
std::optional<SlabHit> IntersectBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                                    const Eigen::Vector3d& hi) {
  double t_enter = -kInf, t_exit = kInf;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) {
    const double t0 = (lo(a) - o(a)) / d(a), t1 = (hi(a) - o(a)) / d(a);
    const double near = std::min(t0, t1), far = std::max(t0, t1);
    if (near > t_enter) {
      t_enter = near;
      normal.setZero();
      normal(a) = d(a) > 0 ? -1.0 : 1.0;
    }
    t_exit = std::min(t_exit, far);
  }
  if (t_enter > t_exit || t_exit < 0.0 || t_enter < 0.0) return std::nullopt;
  return SlabHit{t_enter, normal};
}

// ---------------------------------------------------------------------------
// Intersect and CountCrossings.

TEST(RayCaster, EmptySceneHitsNothing) {
  RayCaster caster;
  caster.Commit();
  EXPECT_FALSE(caster.Intersect(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(caster.CountCrossings(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), 0);
  const Intrinsics intrinsics{.width = 8, .height = 6, .fx = 10, .fy = 10, .cx = 3.5, .cy = 2.5};
  const DepthImages images = caster.Render(intrinsics, Sim3d());
  EXPECT_EQ(cv::countNonZero(images.depth_m), 0);
  EXPECT_EQ(cv::countNonZero(images.ids != -1), 0);
}

TEST(RayCaster, IntersectCubeFromOutsideAlongAnAxis) {
  RayCaster caster;
  const TriangleMesh cube = UnitCube();
  caster.AddMesh(cube, 7);
  caster.Commit();
  const std::optional<RayHit> hit = caster.Intersect({-2.0, 0.3, 0.6}, Eigen::Vector3d::UnitX());
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 2.0, 1e-6);
  EXPECT_EQ(hit->id, 7);
  EXPECT_EQ(hit->normal, Eigen::Vector3d(-1, 0, 0));
  // The -x quad is faces 0 and 1; (y, z) = (0.3, 0.6) has z > y: face 0.
  EXPECT_EQ(hit->primitive, 0);
  EXPECT_TRUE(InTriangle(cube, hit->primitive, {0.0, 0.3, 0.6}, 1e-9));

  // t_near past the entry finds the exit face, normal as in the mesh (+x).
  const std::optional<RayHit> exit = caster.Intersect({-2.0, 0.3, 0.6}, Eigen::Vector3d::UnitX(), 2.5);
  ASSERT_TRUE(exit);
  EXPECT_NEAR(exit->t, 3.0, 1e-6);
  EXPECT_EQ(exit->normal, Eigen::Vector3d(1, 0, 0));
  // From inside: the first hit is at 0.5 on the +z face.
  const std::optional<RayHit> inside = caster.Intersect({0.5, 0.5, 0.5}, Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->t, 0.5, 1e-6);
  EXPECT_EQ(inside->normal, Eigen::Vector3d(0, 0, 1));
}

TEST(RayCaster, IntersectMisses) {
  RayCaster caster;
  caster.AddMesh(UnitCube(), 0);
  caster.Commit();
  EXPECT_FALSE(caster.Intersect({-2.0, 0.3, 0.6}, -Eigen::Vector3d::UnitX()));           // pointing away
  EXPECT_FALSE(caster.Intersect({-2.0, 1.5, 0.5}, Eigen::Vector3d::UnitX()));            // passing beside
  EXPECT_FALSE(caster.Intersect({-2.0, 0.3, 0.6}, Eigen::Vector3d::UnitX(), 0.0, 1.9));  // t_far short
  EXPECT_FALSE(caster.Intersect({-2.0, 0.3, 0.6}, Eigen::Vector3d::UnitX(), 3.1));       // t_near past
}

// Rays from a sphere around a box towards random points inside it: the hit
// distance is the slab method's to float precision (coordinates below 4,
// float relative rounding 6e-8), the normal is the entry face's, and the
// reported triangle contains the hit point.
TEST(RayCaster, IntersectRandomRaysMatchTheSlabMethod) {
  const Eigen::Vector3d lo(-0.4, 0.1, 0.3), hi(0.6, 0.35, 1.1);
  const TriangleMesh box = BoxMesh(lo, hi);
  RayCaster caster;
  caster.AddMesh(box, 3);
  caster.Commit();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const Eigen::Vector3d center = 0.5 * (lo + hi);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d origin =
        center + 3.0 * Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng)).normalized();
    const Eigen::Vector3d target =
        lo + (hi - lo).cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
    const Eigen::Vector3d direction = (target - origin).normalized();
    const std::optional<SlabHit> expected = IntersectBox(origin, direction, lo, hi);
    ASSERT_TRUE(expected);
    const std::optional<RayHit> hit = caster.Intersect(origin, direction);
    ASSERT_TRUE(hit) << i;
    EXPECT_NEAR(hit->t, expected->t, 2e-6) << i;
    EXPECT_EQ(hit->id, 3);
    EXPECT_LT((hit->normal - expected->normal).norm(), 1e-12) << i;
    EXPECT_TRUE(InTriangle(box, hit->primitive, origin + expected->t * direction, 1e-5)) << i;
  }
}

TEST(RayCaster, CountCrossings) {
  RayCaster caster;
  caster.AddMesh(UnitCube(), 0);
  caster.AddMesh(BoxMesh(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(4, 1, 1)), 1);
  caster.Commit();
  EXPECT_EQ(caster.CountCrossings({-2.0, 0.3, 0.6}, Eigen::Vector3d::UnitX()), 4);   // both cubes
  EXPECT_EQ(caster.CountCrossings({-2.0, 0.3, 0.6}, -Eigen::Vector3d::UnitX()), 0);  // away
  EXPECT_EQ(caster.CountCrossings({0.5, 0.3, -1.0}, Eigen::Vector3d::UnitZ()), 2);   // through one
  EXPECT_EQ(caster.CountCrossings({0.5, 0.3, 0.6}, Eigen::Vector3d::UnitZ()), 1);    // from inside
  EXPECT_EQ(caster.CountCrossings({0.5, 0.3, 0.6}, Eigen::Vector3d::UnitX()), 3);    // inside, then the other cube
  // Through the quads' diagonals (the edge two triangles share) and through
  // two opposite corners: each surface crossing counts once.
  EXPECT_EQ(caster.CountCrossings({0.5, 0.5, -1.0}, Eigen::Vector3d::UnitZ()), 2);
  EXPECT_EQ(caster.CountCrossings(Eigen::Vector3d::Constant(-1.0), Eigen::Vector3d::Ones().normalized()), 2);
}

TEST(RayCaster, IdsNeedNotBeUnique) {
  RayCaster caster;
  caster.AddMesh(UnitCube(), 5);
  caster.AddMesh(BoxMesh(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(4, 1, 1)), 5);
  caster.Commit();
  const auto a = caster.Intersect({0.5, 0.5, -1.0}, Eigen::Vector3d::UnitZ());
  const auto b = caster.Intersect({3.5, 0.5, -1.0}, Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->id, 5);
  EXPECT_EQ(b->id, 5);
}

// ---------------------------------------------------------------------------
// Render.

// A square at depth z = d in the frame `world_from_plane`, covering
// x in [x_min, 5], y in [-5, 5], facing -z.
TriangleMesh PlaneMesh(double d, double x_min = -5.0) {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 4);
  mesh.vertices << x_min, 5, 5, x_min,  //
      -5, -5, 5, 5,                     //
      d, d, d, d;
  mesh.faces.resize(3, 2);
  mesh.faces << 0, 0,  //
      2, 3,            //
      1, 2;
  return mesh;
}

const Intrinsics kIntrinsics{.width = 40, .height = 30, .fx = 35.0, .fy = 36.0, .cx = 19.5, .cy = 14.5};

TEST(RayCaster, RenderPlaneFacingTheCamera) {
  constexpr double kDepth = 1.7;
  const TriangleMesh plane = PlaneMesh(kDepth);
  ASSERT_NEAR(plane.FaceNormals()(2, 0), -1.0, 1e-15);
  ASSERT_NEAR(plane.FaceNormals()(2, 1), -1.0, 1e-15);
  RayCaster caster;
  caster.AddMesh(plane, 7);
  caster.Commit();
  const DepthImages images = caster.Render(kIntrinsics, Sim3d());
  ASSERT_EQ(images.depth_m.type(), CV_32FC1);
  ASSERT_EQ(images.ids.type(), CV_32SC1);
  ASSERT_EQ(images.depth_m.rows, 30);
  ASSERT_EQ(images.depth_m.cols, 40);
  for (int v = 0; v < kIntrinsics.height; ++v) {
    for (int u = 0; u < kIntrinsics.width; ++u) {
      // depth = t * z of the unit ray: float rounding of t only.
      EXPECT_FLOAT_EQ(images.depth_m.at<float>(v, u), static_cast<float>(kDepth)) << u << "," << v;
      EXPECT_EQ(images.ids.at<int32_t>(v, u), 7);
      const cv::Vec3f p = images.points_in_world.at<cv::Vec3f>(v, u);
      const Eigen::Vector3d expected = kIntrinsics.Unproject(u, v, kDepth);
      EXPECT_LT((Eigen::Vector3d(p[0], p[1], p[2]) - expected).norm(), 1e-5);
      const cv::Vec3f n = images.normals_in_camera.at<cv::Vec3f>(v, u);
      EXPECT_EQ(n, cv::Vec3f(0, 0, -1));
    }
  }
}

TEST(RayCaster, RenderHalfPlaneAndTwoIds) {
  // Near half plane x >= 0 at 1.0 (id 1) over a far plane at 2.0 (id 2):
  // columns right of cx see the near one.
  RayCaster caster;
  caster.AddMesh(PlaneMesh(1.0, 0.0), 1);
  caster.AddMesh(PlaneMesh(2.0), 2);
  caster.Commit();
  const DepthImages images = caster.Render(kIntrinsics, Sim3d());
  for (int v = 0; v < kIntrinsics.height; ++v) {
    for (int u = 0; u < kIntrinsics.width; ++u) {
      const bool near = u > kIntrinsics.cx;
      EXPECT_EQ(images.ids.at<int32_t>(v, u), near ? 1 : 2) << u << "," << v;
      EXPECT_FLOAT_EQ(images.depth_m.at<float>(v, u), near ? 1.0f : 2.0f) << u << "," << v;
    }
  }
}

TEST(RayCaster, RenderPosedCamera) {
  // A plane perpendicular to the view axis at distance d from a posed
  // camera has depth d at every pixel; pixels left of the plane's edge miss.
  const Sim3d camera_from_world = CameraLookAt({1.0, 2.0, 3.0}, {0.2, -0.3, 0.4}, {0.0, 0.0, 1.0});
  constexpr double kDepth = 2.2;
  RayCaster caster;
  caster.AddMesh(PlaneMesh(kDepth, 0.0).Transformed(camera_from_world.Inverse()), 4);
  caster.Commit();
  const DepthImages images = caster.Render(kIntrinsics, camera_from_world);
  for (int v = 0; v < kIntrinsics.height; ++v) {
    for (int u = 0; u < kIntrinsics.width; ++u) {
      if (u > kIntrinsics.cx) {
        // World coordinates up to ~5 in float: 1e-5 covers their rounding.
        EXPECT_NEAR(images.depth_m.at<float>(v, u), kDepth, 1e-5) << u << "," << v;
        EXPECT_EQ(images.ids.at<int32_t>(v, u), 4);
        const cv::Vec3f n = images.normals_in_camera.at<cv::Vec3f>(v, u);
        EXPECT_LT((Eigen::Vector3d(n[0], n[1], n[2]) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-6);
      } else {
        EXPECT_EQ(images.depth_m.at<float>(v, u), 0.0f) << u << "," << v;
        EXPECT_EQ(images.ids.at<int32_t>(v, u), -1);
        EXPECT_EQ(images.normals_in_camera.at<cv::Vec3f>(v, u), cv::Vec3f(0, 0, 0));
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Instances.

// An asymmetric shape: a box with a sphere beside it.
TriangleMesh AsymmetricShape() {
  TriangleMesh mesh = BoxMesh(Eigen::Vector3d(-0.3, -0.2, -0.1), Eigen::Vector3d(0.2, 0.25, 0.15));
  mesh.Append(IcoSphere(0.15, 2, Eigen::Vector3d(0.35, 0.1, 0.2)));
  return mesh;
}

const Sim3d kWorldFromShape(1.7, Rotation(2.1, {0.3, -1.0, 0.4}), Eigen::Vector3d(0.4, -0.2, 2.5));

TEST(RayCaster, InstanceIntersectsLikeTheTransformedMesh) {
  const TriangleMesh shape_mesh = AsymmetricShape();
  auto shape = std::make_shared<const RayCastShape>(shape_mesh);
  EXPECT_EQ(shape->mesh().vertices, shape_mesh.vertices);
  EXPECT_EQ(shape->mesh().faces, shape_mesh.faces);
  RayCaster instanced, explicit_mesh;
  instanced.AddInstance(shape, kWorldFromShape, 6);
  instanced.Commit();
  const TriangleMesh in_world = shape_mesh.Transformed(kWorldFromShape);
  explicit_mesh.AddMesh(in_world, 6);
  explicit_mesh.Commit();

  const Eigen::AlignedBox3d bounds = in_world.Bounds();
  std::mt19937_64 rng(4);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int hits = 0, primitive_differs = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d origin =
        bounds.center() + 3.0 * Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng)).normalized();
    const Eigen::Vector3d target =
        bounds.min() + bounds.sizes().cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
    const Eigen::Vector3d direction = (target - origin).normalized();
    const std::optional<RayHit> a = instanced.Intersect(origin, direction);
    const std::optional<RayHit> b = explicit_mesh.Intersect(origin, direction);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    EXPECT_EQ(instanced.CountCrossings(origin, direction), explicit_mesh.CountCrossings(origin, direction)) << i;
    if (!a) continue;
    ++hits;
    EXPECT_NEAR(a->t, b->t, 1e-5) << i;
    EXPECT_EQ(a->id, 6);
    if (a->primitive != b->primitive) {
      ++primitive_differs;  // a ray through a shared edge may report either triangle
      continue;
    }
    EXPECT_LT((a->normal - b->normal).norm(), 1e-12) << i;  // both from the double face normals
  }
  EXPECT_GT(hits, 1000);
  EXPECT_EQ(primitive_differs, 0);
}

TEST(RayCaster, InstancesRenderLikeTransformedMeshes) {
  const TriangleMesh shape_mesh = AsymmetricShape();
  auto shape = std::make_shared<const RayCastShape>(shape_mesh);
  const Sim3d second(0.6, Rotation(-0.7, {1.0, 0.2, 0.0}), Eigen::Vector3d(-0.6, 0.3, 2.0));
  RayCaster instanced, explicit_mesh;
  instanced.AddInstance(shape, kWorldFromShape, 1);
  instanced.AddInstance(shape, second, 2);
  instanced.Commit();
  explicit_mesh.AddMesh(shape_mesh.Transformed(kWorldFromShape), 1);
  explicit_mesh.AddMesh(shape_mesh.Transformed(second), 2);
  explicit_mesh.Commit();
  const Intrinsics intrinsics{.width = 96, .height = 72, .fx = 80.0, .fy = 80.0, .cx = 47.5, .cy = 35.5};
  const DepthImages a = instanced.Render(intrinsics, Sim3d());
  const DepthImages b = explicit_mesh.Render(intrinsics, Sim3d());
  int id_counts[3] = {0, 0, 0};
  for (int v = 0; v < intrinsics.height; ++v) {
    for (int u = 0; u < intrinsics.width; ++u) {
      ASSERT_EQ(a.ids.at<int32_t>(v, u), b.ids.at<int32_t>(v, u)) << u << "," << v;
      EXPECT_NEAR(a.depth_m.at<float>(v, u), b.depth_m.at<float>(v, u), 1e-5) << u << "," << v;
      const cv::Vec3f na = a.normals_in_camera.at<cv::Vec3f>(v, u), nb = b.normals_in_camera.at<cv::Vec3f>(v, u);
      EXPECT_LT(cv::norm(na - nb), 1e-5) << u << "," << v;
      const int id = a.ids.at<int32_t>(v, u);
      if (id >= 0) ++id_counts[id];
    }
  }
  EXPECT_GT(id_counts[1], 200);
  EXPECT_GT(id_counts[2], 50);
}

// ---------------------------------------------------------------------------
// Broken invariants abort.

TEST(RayCasterDeathTest, QueriesBeforeCommitAbort) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  RayCaster caster;
  caster.AddMesh(UnitCube(), 0);
  EXPECT_DEATH(caster.Intersect(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), "Commit\\(\\) must be called");
  caster.Commit();
  caster.AddMesh(UnitCube(), 1);  // invalidates the committed state
  EXPECT_DEATH(caster.Intersect(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), "Commit\\(\\) must be called");
}

TEST(RayCasterDeathTest, RenderNeedsARigidCamera) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  RayCaster caster;
  caster.Commit();
  EXPECT_DEATH(caster.Render(kIntrinsics, Sim3d(2.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero())), "rigid");
}

}  // namespace
}  // namespace gcasp
