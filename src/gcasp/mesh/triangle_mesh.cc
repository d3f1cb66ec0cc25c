#include "gcasp/mesh/triangle_mesh.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace gcasp {

void TriangleMesh::Check() const {
  if (!vertices.allFinite()) throw std::invalid_argument("TriangleMesh.vertices are not all finite");
  if (faces.size() > 0 && (faces.minCoeff() < 0 || faces.maxCoeff() >= vertices.cols())) {
    throw std::invalid_argument("TriangleMesh.faces index outside 0.." + std::to_string(vertices.cols() - 1));
  }
  if (vertex_colors.cols() != 0 && vertex_colors.cols() != vertices.cols()) {
    throw std::invalid_argument("TriangleMesh.vertex_colors has " + std::to_string(vertex_colors.cols()) +
                                " entries for " + std::to_string(vertices.cols()) + " vertices");
  }
}

Eigen::AlignedBox3d TriangleMesh::Bounds() const {
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) box.extend(Eigen::Vector3d(vertices.col(i)));
  return box;
}

double TriangleMesh::SignedVolume() const {
  double volume = 0.0;
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    const Eigen::Vector3d a = vertices.col(faces(0, f)), b = vertices.col(faces(1, f)), c = vertices.col(faces(2, f));
    volume += a.dot(b.cross(c));
  }
  return volume / 6.0;
}

double TriangleMesh::SurfaceArea() const {
  double area = 0.0;
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    const Eigen::Vector3d a = vertices.col(faces(0, f)), b = vertices.col(faces(1, f)), c = vertices.col(faces(2, f));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

Eigen::Matrix3Xd TriangleMesh::FaceNormals() const {
  Eigen::Matrix3Xd normals(3, faces.cols());
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    const Eigen::Vector3d a = vertices.col(faces(0, f)), b = vertices.col(faces(1, f)), c = vertices.col(faces(2, f));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    normals.col(f) = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  }
  return normals;
}

TriangleMesh TriangleMesh::Transformed(const Sim3d& target_from_mesh) const {
  TriangleMesh out = *this;
  out.vertices = target_from_mesh * vertices;
  return out;
}

void TriangleMesh::FlipOrientation() { faces.row(1).swap(faces.row(2)); }

void TriangleMesh::Append(const TriangleMesh& other) {
  const Eigen::Index v0 = vertices.cols(), f0 = faces.cols();
  const bool colors = vertex_colors.cols() == v0 && other.vertex_colors.cols() == other.vertices.cols() &&
                      (v0 > 0 || other.vertices.cols() > 0);
  vertices.conservativeResize(3, v0 + other.vertices.cols());
  vertices.rightCols(other.vertices.cols()) = other.vertices;
  faces.conservativeResize(3, f0 + other.faces.cols());
  faces.rightCols(other.faces.cols()) = other.faces.array() + static_cast<int>(v0);
  if (colors) {
    vertex_colors.conservativeResize(3, vertices.cols());
    vertex_colors.rightCols(other.vertices.cols()) = other.vertex_colors;
  } else {
    vertex_colors.resize(3, 0);
  }
}

Eigen::Matrix3Xd TriangleMesh::SampleSurface(int n, std::mt19937_64& rng, std::vector<int>* face_of_point) const {
  if (faces.cols() == 0) throw std::invalid_argument("SampleSurface of an empty mesh");
  std::vector<double> cumulative(faces.cols());
  double total = 0.0;
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    const Eigen::Vector3d a = vertices.col(faces(0, f)), b = vertices.col(faces(1, f)), c = vertices.col(faces(2, f));
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[f] = total;
  }
  if (!(total > 0.0)) throw std::invalid_argument("SampleSurface of a mesh with zero area");
  // The draws in sequence (deterministic), then the searches in parallel.
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::Matrix3Xd draws(3, n);
  for (int i = 0; i < n; ++i) {
    draws(0, i) = uniform(rng) * total;
    draws(1, i) = uniform(rng);
    draws(2, i) = uniform(rng);
  }
  // An index into `cumulative` by bucket (floor(value * scale), one per
  // face): a draw's face is searched among the entries of its own bucket
  // only, the same face as a search over all (rounding is monotone, so
  // entries of lower buckets are below the draw and of higher ones above).
  const Eigen::Index num_faces = faces.cols();
  const double scale = static_cast<double>(num_faces) / total;
  auto bucket = [&](double value) {
    return std::min<Eigen::Index>(static_cast<Eigen::Index>(value * scale), num_faces);
  };
  std::vector<Eigen::Index> bucket_start(static_cast<size_t>(num_faces) + 2, num_faces);
  for (Eigen::Index f = num_faces - 1; f >= 0; --f) bucket_start[bucket(cumulative[f])] = f;
  for (Eigen::Index k = num_faces; k >= 0; --k) bucket_start[k] = std::min(bucket_start[k], bucket_start[k + 1]);
  Eigen::Matrix3Xd points(3, n);
  if (face_of_point) face_of_point->resize(static_cast<size_t>(n));
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const Eigen::Index k = bucket(draws(0, i));
    const auto first = cumulative.begin() + bucket_start[k];
    const auto last = cumulative.begin() + std::min(bucket_start[k + 1] + 1, num_faces);
    const Eigen::Index f =
        std::min<Eigen::Index>(std::lower_bound(first, last, draws(0, i)) - cumulative.begin(), num_faces - 1);
    double u = draws(1, i), v = draws(2, i);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const Eigen::Vector3d a = vertices.col(faces(0, f)), b = vertices.col(faces(1, f)), c = vertices.col(faces(2, f));
    points.col(i) = a + u * (b - a) + v * (c - a);
    if (face_of_point) (*face_of_point)[static_cast<size_t>(i)] = static_cast<int>(f);
  }
  return points;
}

TriangleMesh BoxMesh(const Eigen::Vector3d& size) {
  if (!(size.allFinite() && (size.array() > 0.0).all())) {
    throw std::invalid_argument("BoxMesh: size must be finite and positive");
  }
  TriangleMesh box;
  box.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    box.vertices.col(i) =
        0.5 * size.cwiseProduct(Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1));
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
