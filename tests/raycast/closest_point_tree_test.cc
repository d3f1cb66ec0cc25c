#include "gcasp/raycast/closest_point_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <tuple>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "gcasp/mesh/mesh_check.h"
#include "mesh/mesh_fixtures.h"

namespace gcasp {
namespace {

using testing::BoxMesh;
using testing::BoxSdf;
using testing::IcoSphere;
using testing::InTriangle;
using testing::UnitCube;

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Matrix3d Rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Independent reference for closest points: brute-force distance (plane,
// then edges) and the generalized winding number (van Oosterom-Strackee
// solid angles), ~1 inside and ~0 outside a closed outward mesh.
double SegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}
double BruteForceDistance(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double best = kInf;
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)), b = mesh.vertices.col(mesh.faces(1, f)),
                          c = mesh.vertices.col(mesh.faces(2, f));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();  // zero for a zero-area triangle
    const Eigen::Vector3d projected = p - (p - a).dot(n) * n;
    if (n.squaredNorm() > 0.5 && (b - a).cross(projected - a).dot(n) >= 0 && (c - b).cross(projected - b).dot(n) >= 0 &&
        (a - c).cross(projected - c).dot(n) >= 0) {
      best = std::min(best, std::abs((p - a).dot(n)));
    } else {
      best = std::min({best, SegmentDistance(p, a, b), SegmentDistance(p, b, c), SegmentDistance(p, c, a)});
    }
  }
  return best;
}
double WindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double total = 0.0;
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)) - p, b = mesh.vertices.col(mesh.faces(1, f)) - p,
                          c = mesh.vertices.col(mesh.faces(2, f)) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return total / (4.0 * std::numbers::pi);
}

// The unit cube with its corner (1, 1, 1) pushed in to (0.6, 0.6, 0.6): a
// pit of six triangles meeting at a concave vertex along concave edges.
TriangleMesh DentedCube() {
  TriangleMesh mesh = UnitCube();
  mesh.vertices.col(7) = Eigen::Vector3d::Constant(0.6);
  return mesh;
}

struct ClosestCase {
  Eigen::Vector3d query;
  Eigen::Vector3d point;
  Eigen::Vector3d pseudo_normal;
  bool inside;
};

// Faces, edges and corners of the unit cube, from outside and inside.
TEST(ClosestPointTree, ClosestOnCubeFacesEdgesAndCorners) {
  ClosestPointTree tree;
  tree.AddMesh(UnitCube(), 9);
  tree.Build();
  const double s2 = std::sqrt(0.5), s3 = std::sqrt(1.0 / 3.0);
  const ClosestCase cases[] = {
      // Face interiors.
      {{0.3, 0.6, 1.25}, {0.3, 0.6, 1.0}, {0, 0, 1}, false},
      {{0.3, 0.6, 0.9}, {0.3, 0.6, 1.0}, {0, 0, 1}, true},
      {{-0.2, 0.7, 0.2}, {0.0, 0.7, 0.2}, {-1, 0, 0}, false},
      // On a quad's diagonal (an edge inside a flat face): the face normal.
      {{0.4, 0.4, 1.1}, {0.4, 0.4, 1.0}, {0, 0, 1}, false},
      {{0.4, 0.4, 0.9}, {0.4, 0.4, 1.0}, {0, 0, 1}, true},
      // Cube edges from outside: the mean of the two face normals.
      {{1.2, 0.5, 1.1}, {1.0, 0.5, 1.0}, {s2, 0, s2}, false},
      {{0.25, -0.3, -0.1}, {0.25, 0.0, 0.0}, {0, -s2, -s2}, false},
      // Corners from outside: angle-weighted, (1, 1, 1) / sqrt 3 up to signs.
      {{1.1, 1.2, 1.3}, {1.0, 1.0, 1.0}, {s3, s3, s3}, false},
      {{-0.1, 1.05, -0.2}, {0.0, 1.0, 0.0}, {-s3, s3, -s3}, false},
      // Inside near an edge and a corner: the nearest face.
      {{0.95, 0.5, 0.9}, {1.0, 0.5, 0.9}, {1, 0, 0}, true},
      {{0.9, 0.97, 0.85}, {0.9, 1.0, 0.85}, {0, 1, 0}, true},
  };
  for (const ClosestCase& c : cases) {
    SCOPED_TRACE(::testing::Message() << "query " << c.query.transpose());
    const std::optional<ClosestPoint> closest = tree.Closest(c.query);
    ASSERT_TRUE(closest);
    EXPECT_LT((closest->point - c.point).norm(), 1e-12);
    EXPECT_NEAR(closest->distance, (c.query - c.point).norm(), 1e-12);
    EXPECT_LT((closest->pseudo_normal - c.pseudo_normal).norm(), 1e-12) << closest->pseudo_normal.transpose();
    EXPECT_EQ(closest->id, 9);
    EXPECT_TRUE(InTriangle(UnitCube(), closest->primitive, closest->point, 1e-12));
    EXPECT_EQ((c.query - closest->point).dot(closest->pseudo_normal) < 0.0, c.inside);
  }
}

// Random queries around a rotated box: the distance is the analytic one (the
// closest point is computed in double) and the pseudo-normal sign is the
// analytic inside test.
TEST(ClosestPointTree, ClosestAroundARotatedBoxMatchesTheAnalyticSdf) {
  const Eigen::Vector3d half(0.5, 0.2, 0.3);
  const Sim3d world_from_box(1.0, Rotation(0.8, {1, 2, 3}), Eigen::Vector3d(0.2, -0.1, 1.0));
  ClosestPointTree tree;
  tree.AddMesh(BoxMesh(-half, half).Transformed(world_from_box), 1);
  tree.Build();
  const Sim3d box_from_world = world_from_box.Inverse();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-0.8, 0.8);
  int inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d query = world_from_box * Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    const double sdf = BoxSdf(box_from_world * query, half);
    const std::optional<ClosestPoint> closest = tree.Closest(query);
    ASSERT_TRUE(closest);
    EXPECT_NEAR(closest->distance, std::abs(sdf), 1e-12) << i;
    EXPECT_NEAR((closest->point - query).norm(), closest->distance, 1e-12);
    if (std::abs(sdf) > 1e-9) {
      EXPECT_EQ((query - closest->point).dot(closest->pseudo_normal) < 0.0, sdf < 0.0) << i;
    }
    inside += sdf < 0.0;
  }
  EXPECT_GT(inside, 100);  // both signs exercised
}

// Queries near the surface (and near its vertices and edges) of meshes with
// convex and concave features: distances match brute force, signs the
// winding number.
void ExpectClosestMatchesBruteForce(const TriangleMesh& mesh, double offset, uint64_t seed) {
  ASSERT_TRUE(CheckMesh(mesh).Watertight());
  ClosestPointTree tree;
  tree.AddMesh(mesh, 2);
  tree.Build();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gaussian;
  std::uniform_int_distribution<int> pick_vertex(0, mesh.NumVertices() - 1), pick_face(0, mesh.NumFaces() - 1);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const Eigen::Matrix3Xd on_surface = mesh.SampleSurface(600, rng);
  std::vector<Eigen::Vector3d> anchors;
  for (Eigen::Index i = 0; i < on_surface.cols(); ++i) anchors.push_back(on_surface.col(i));
  for (int i = 0; i < 300; ++i) anchors.push_back(mesh.vertices.col(pick_vertex(rng)));
  for (int i = 0; i < 300; ++i) {
    const int f = pick_face(rng), k = i % 3;
    const double t = uniform(rng);
    anchors.push_back((1 - t) * mesh.vertices.col(mesh.faces(k, f)) +
                      t * mesh.vertices.col(mesh.faces((k + 1) % 3, f)));
  }
  int inside = 0, outside = 0;
  for (size_t i = 0; i < anchors.size(); ++i) {
    const Eigen::Vector3d query =
        anchors[i] + offset * uniform(rng) * Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng)).normalized();
    const std::optional<ClosestPoint> closest = tree.Closest(query);
    ASSERT_TRUE(closest);
    const double distance = BruteForceDistance(mesh, query);
    EXPECT_NEAR(closest->distance, distance, 1e-12) << i;
    if (distance < 1e-9) continue;
    const double winding = WindingNumber(mesh, query);
    ASSERT_TRUE(std::abs(winding) < 1e-6 || std::abs(winding - 1.0) < 1e-6) << winding;
    const bool is_inside = winding > 0.5;
    EXPECT_EQ((query - closest->point).dot(closest->pseudo_normal) < 0.0, is_inside)
        << "query " << query.transpose() << " point " << closest->point.transpose() << " pseudo-normal "
        << closest->pseudo_normal.transpose();
    (is_inside ? inside : outside) += 1;
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
}

TEST(ClosestPointTree, ClosestSignsOnACubeWithAConcavePit) { ExpectClosestMatchesBruteForce(DentedCube(), 0.15, 1); }

// BUG (src/gcasp/raycast/ray_caster.cc, RayCaster::Closest, uncommitted
// working-tree version with the growing search ball, lines 338-361): the
// first round searches a ball of 0.01 x the scene's diagonal and stops as
// soon as ClosestPointCallback accepted any triangle ("if (q.primitive >= 0
// || last) break"). But Embree calls the callback for every triangle whose
// bounds overlap the ball, and the callback accepts (and even grows the
// radius to) a triangle farther than the ball's radius; triangles whose
// boxes were culled by the small ball are never visited. Closest then
// returns a point that is not the closest. Reproduction: IcoSphere(0.5, 2)
// (tests/mesh/mesh_fixtures.h), query (0.40304832907456878,
// -0.077138022249603616, 0.21756576452631024): Closest gives primitive 164
// at 0.031104483, the nearest is primitive 232 at 0.030770831 (a correct
// result comes back when max_distance >= 0.0308 is passed). Fix: break only
// when sqrt(q.best_squared) <= the round's radius (else search once more
// with that distance as the radius), or reject candidates beyond
// args->query->radius in the callback and never grow it.
TEST(ClosestPointTree, ClosestIsTheNearestTriangleOnAnIcoSphere) {
  const TriangleMesh sphere = IcoSphere(0.5, 2);
  ClosestPointTree tree;
  tree.AddMesh(sphere, 0);
  tree.Build();
  const Eigen::Vector3d query(0.40304832907456878, -0.077138022249603616, 0.21756576452631024);
  const std::optional<ClosestPoint> closest = tree.Closest(query);
  ASSERT_TRUE(closest);
  EXPECT_NEAR(closest->distance, BruteForceDistance(sphere, query), 1e-12);
  EXPECT_EQ(closest->primitive, 232);
  ExpectClosestMatchesBruteForce(sphere, 0.05, 2);
}

TEST(ClosestPointTree, ClosestWithinSearchesOnlyItsBall) {
  const TriangleMesh sphere = IcoSphere(0.5, 2);
  ClosestPointTree tree;
  tree.AddMesh(sphere, 0);
  tree.Build();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gaussian;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d query = 0.4 * Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng));
    const double distance = BruteForceDistance(sphere, query);
    const std::optional<ClosestPoint> within = tree.ClosestWithin(query, 1.01 * distance + 1e-9);
    ASSERT_TRUE(within) << i;
    EXPECT_NEAR(within->distance, distance, 1e-12) << i;
    EXPECT_EQ(within->primitive, tree.Closest(query)->primitive) << i;
    if (distance > 1e-6) EXPECT_FALSE(tree.ClosestWithin(query, 0.99 * distance)) << i;
    // A radius of the distance itself (up to rounding): the float distances
    // that prune lie up to ~1e-7 above the exact ones, so the radius is
    // widened by their margin before it prunes (it was not: 100 of these
    // 200 searches found nothing, and a bounded Closest, rarely, a point
    // ~1e-9 farther than the closest).
    const std::optional<ClosestPoint> tight = tree.ClosestWithin(query, distance * (1.0 + 1e-12) + 1e-15);
    ASSERT_TRUE(tight) << i << ": nothing within " << distance;
    EXPECT_EQ(tight->distance, within->distance) << i;
    const std::optional<ClosestPoint> bounded = tree.Closest(query, distance);
    ASSERT_TRUE(bounded) << i;
    EXPECT_EQ(bounded->distance, within->distance) << i;
    EXPECT_EQ(bounded->primitive, within->primitive) << i;
  }
}

TEST(ClosestPointTree, ClosestAlongTheDiagonalOfTheConcavePit) {
  const TriangleMesh mesh = DentedCube();
  ClosestPointTree tree;
  tree.AddMesh(mesh, 0);
  tree.Build();
  // Just outside (in the pit) and just inside the pushed-in vertex.
  for (const double offset : {0.02, -0.02}) {
    const Eigen::Vector3d query = Eigen::Vector3d::Constant(0.6 + offset);
    const std::optional<ClosestPoint> closest = tree.Closest(query);
    ASSERT_TRUE(closest);
    EXPECT_NEAR(closest->distance, BruteForceDistance(mesh, query), 1e-12) << offset;
    EXPECT_EQ((query - closest->point).dot(closest->pseudo_normal) < 0.0, offset < 0.0) << offset;
  }
}

TEST(ClosestPointTree, EmptyTreeFindsNothing) {
  ClosestPointTree tree;
  tree.Build();
  EXPECT_EQ(tree.NumTriangles(), 0);
  EXPECT_FALSE(tree.Closest(Eigen::Vector3d::Zero()));
  EXPECT_FALSE(tree.ClosestWithin(Eigen::Vector3d::Zero(), 10.0));
  const Eigen::VectorXd batch = tree.SignedDistances(Eigen::Matrix3Xd::Zero(3, 5));
  ASSERT_EQ(batch.size(), 5);
  EXPECT_TRUE(batch.array().isNaN().all());
}

// Two meshes under their ids: each query finds the nearer mesh and reports
// the triangle index within it.
TEST(ClosestPointTree, SeveralMeshesKeepTheirIdsAndTriangleIndices) {
  ClosestPointTree tree;
  tree.AddMesh(UnitCube(), 4);
  const TriangleMesh far_box = BoxMesh(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(4, 1, 1));
  tree.AddMesh(far_box, 8);
  tree.Build();
  EXPECT_EQ(tree.NumTriangles(), UnitCube().NumFaces() + far_box.NumFaces());
  const auto near_cube = tree.Closest({1.4, 0.5, 0.5});
  const auto near_box = tree.Closest({2.7, 0.3, 0.6});
  ASSERT_TRUE(near_cube && near_box);
  EXPECT_EQ(near_cube->id, 4);
  EXPECT_NEAR(near_cube->distance, 0.4, 1e-12);
  EXPECT_EQ(near_box->id, 8);
  EXPECT_NEAR(near_box->distance, 0.3, 1e-12);
  EXPECT_TRUE(InTriangle(far_box, near_box->primitive, near_box->point, 1e-12));
}

// A dense sphere (20480 triangles) and a box in one mesh, queried near and
// far, with and without (valid and too small) bounds, one by one and in a
// batch: all distances are brute force's, signs the winding number's, and
// the batch gives the single queries' answers in the queries' order.
TEST(ClosestPointTree, DenseMeshMatchesBruteForceAndTheBatchMatchesSingleQueries) {
  TriangleMesh mesh = IcoSphere(0.4, 5);
  mesh.Append(BoxMesh(Eigen::Vector3d(0.5, -0.2, -0.2), Eigen::Vector3d(0.9, 0.2, 0.2)));
  ASSERT_EQ(mesh.NumFaces(), 20480 + 12);
  ClosestPointTree tree;
  tree.AddMesh(mesh, 3);
  tree.Build();
  std::mt19937_64 rng(21);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> uniform(-1.5, 1.5);
  const int n = 400;
  Eigen::Matrix3Xd queries(3, n);
  Eigen::VectorXd bounds(n), truth(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d direction = Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng)).normalized();
    queries.col(i) = i % 4 == 3 ? Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng))
                                : Eigen::Vector3d((0.4 + 0.05 * gaussian(rng)) * direction);
    truth(i) = BruteForceDistance(mesh, queries.col(i));
    // Valid bounds, and every fifth one too small (a second search).
    bounds(i) = i % 5 == 0 ? 0.5 * truth(i) : truth(i) + 0.1 * std::abs(gaussian(rng));
  }
  for (const bool with_bounds : {false, true}) {
    const Eigen::VectorXd batch = tree.SignedDistances(queries, with_bounds ? bounds : Eigen::VectorXd());
    ASSERT_EQ(batch.size(), n);
    int inside = 0;
    for (int i = 0; i < n; ++i) {
      const auto single = tree.Closest(queries.col(i), with_bounds ? bounds(i) : kInf);
      ASSERT_TRUE(single) << i;
      EXPECT_NEAR(single->distance, truth(i), 1e-12) << i;
      EXPECT_EQ(single->id, 3);
      EXPECT_TRUE(InTriangle(mesh, single->primitive, single->point, 1e-12)) << i;
      const bool is_inside = (queries.col(i) - single->point).dot(single->pseudo_normal) < 0.0;
      EXPECT_EQ(batch(i), is_inside ? -single->distance : single->distance) << i;
      // Both parts are closed: the sign is the winding number's.
      if (truth(i) > 1e-9) EXPECT_EQ(is_inside, WindingNumber(mesh, queries.col(i)) > 0.5) << i;
      inside += is_inside;
    }
    EXPECT_GT(inside, 100);
  }
}

// Far from the origin (node boxes are stored relative to the tree's centre)
// and on a finely tessellated tilted plate, where the oriented boxes prune
// the blocks beside a query: still the brute-force distances.
TEST(ClosestPointTree, TranslatedAndFlatMeshesMatchBruteForce) {
  TriangleMesh sphere = IcoSphere(0.4, 4);
  const Eigen::Vector3d far_away(1000.0, -2000.0, 500.0);
  sphere.vertices.colwise() += far_away;
  // A 60 x 60 plate of 7200 triangles, tilted about two axes.
  TriangleMesh plate;
  const int cells = 60;
  const Eigen::Matrix3d tilt =
      (Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  plate.vertices.resize(3, (cells + 1) * (cells + 1));
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      plate.vertices.col(j * (cells + 1) + i) =
          tilt * Eigen::Vector3d(i / double(cells) - 0.5, j / double(cells) - 0.5, 0.0);
    }
  plate.faces.resize(3, 2 * cells * cells);
  for (int j = 0, f = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const int v = j * (cells + 1) + i;
      plate.faces.col(f++) << v, v + 1, v + cells + 2;
      plate.faces.col(f++) << v, v + cells + 2, v + cells + 1;
    }
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gaussian;
  for (const auto& [mesh, center, spread] :
       {std::tuple{sphere, far_away, 0.5}, std::tuple{plate, Eigen::Vector3d::Zero().eval(), 0.4}}) {
    ClosestPointTree tree;
    tree.AddMesh(mesh, 0);
    tree.Build();
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector3d query = center + spread * Eigen::Vector3d(gaussian(rng), gaussian(rng), gaussian(rng));
      const auto closest = tree.Closest(query);
      ASSERT_TRUE(closest);
      EXPECT_NEAR(closest->distance, BruteForceDistance(mesh, query), 1e-9 * (1.0 + center.norm()))
          << query.transpose();
      EXPECT_TRUE(InTriangle(mesh, closest->primitive, closest->point, 1e-9 * (1.0 + center.norm())));
    }
  }
}

// Degenerate triangles (a zero-area one and a needle) do not disturb the
// distances: they are the brute-force distances to the non-degenerate
// geometry, and the closest point lies on a triangle of the mesh.
TEST(ClosestPointTree, DegenerateTrianglesAreHandled) {
  TriangleMesh mesh = UnitCube();
  const int base = mesh.NumVertices();
  mesh.vertices.conservativeResize(3, base + 6);
  mesh.vertices.col(base + 0) << 0.2, 0.5, 1.5;  // collinear: zero area
  mesh.vertices.col(base + 1) << 0.5, 0.5, 1.5;
  mesh.vertices.col(base + 2) << 0.8, 0.5, 1.5;
  mesh.vertices.col(base + 3) << 0.2, 0.2, 2.0;  // a needle, sin of its angles ~1e-13
  mesh.vertices.col(base + 4) << 0.8, 0.2, 2.0;
  mesh.vertices.col(base + 5) << 0.5, 0.2 + 1e-13, 2.0;
  mesh.faces.conservativeResize(3, mesh.NumFaces() + 2);
  mesh.faces.col(mesh.NumFaces() - 2) << base + 0, base + 1, base + 2;
  mesh.faces.col(mesh.NumFaces() - 1) << base + 3, base + 4, base + 5;
  ClosestPointTree tree;
  tree.AddMesh(mesh, 0);
  tree.Build();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> uniform(-0.5, 2.5);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d query(uniform(rng), uniform(rng), uniform(rng));
    const auto closest = tree.Closest(query);
    ASSERT_TRUE(closest);
    EXPECT_NEAR(closest->distance, BruteForceDistance(mesh, query), 1e-12) << query.transpose();
    EXPECT_NEAR((closest->point - query).norm(), closest->distance, 1e-12);
  }
  // Right above the segment and the needle.
  EXPECT_NEAR(tree.Closest({0.5, 0.5, 1.7})->distance, 0.2, 1e-12);
  EXPECT_NEAR(tree.Closest({0.5, 0.2, 2.3})->distance, 0.3, 1e-12);
}

TEST(ClosestPointTreeDeathTest, QueriesBeforeBuildAbort) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ClosestPointTree tree;
  tree.AddMesh(UnitCube(), 0);
  EXPECT_DEATH(tree.Closest(Eigen::Vector3d::Zero()), "Build\\(\\) must be called");
  tree.Build();
  tree.AddMesh(UnitCube(), 1);  // invalidates the built state
  EXPECT_DEATH(tree.Closest(Eigen::Vector3d::Zero()), "Build\\(\\) must be called");
}

TEST(ClosestPointTree, BadMeshesAreRejected) {
  TriangleMesh mesh = UnitCube();
  mesh.faces(0, 0) = 99;
  ClosestPointTree tree;
  EXPECT_THROW(tree.AddMesh(mesh, 0), std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
