// Indexed triangle meshes.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gcasp/core/sim3.h"

namespace gcasp {

struct TriangleMesh {
  // 3xV vertex positions.
  Eigen::Matrix3Xd vertices;
  // 3xF vertex indices; counter-clockwise seen from outside, so that
  // (v1 - v0) x (v2 - v0) points outwards for closed meshes.
  Eigen::Matrix3Xi faces;
  // Optional 3xV RGB vertex colours (empty: none).
  Eigen::Matrix<uint8_t, 3, Eigen::Dynamic> vertex_colors;

  int NumVertices() const { return static_cast<int>(vertices.cols()); }
  int NumFaces() const { return static_cast<int>(faces.cols()); }
  bool Empty() const { return faces.cols() == 0; }

  // Throws std::invalid_argument for indices out of range, non-finite
  // vertices or a colour count different from the vertex count.
  void Check() const;

  Eigen::AlignedBox3d Bounds() const;
  // Signed volume (divergence theorem); > 0 for a closed, outward mesh.
  double SignedVolume() const;
  double SurfaceArea() const;
  // Unit face normals (3xF; zero for degenerate faces).
  Eigen::Matrix3Xd FaceNormals() const;

  // The mesh with every vertex mapped by `target_from_mesh`.
  TriangleMesh Transformed(const Sim3d& target_from_mesh) const;
  // Flips every face (inverts orientation).
  void FlipOrientation();
  // Appends another mesh (colours kept only if both have them).
  void Append(const TriangleMesh& other);

  // `n` points uniformly distributed over the surface (area-weighted);
  // `face_of_point` (optional) receives each point's face index.
  Eigen::Matrix3Xd SampleSurface(int n, std::mt19937_64& rng, std::vector<int>* face_of_point = nullptr) const;
};

// A closed box with extents `size` centred at the origin (12 triangles,
// outward). Throws std::invalid_argument unless size is finite and > 0.
TriangleMesh BoxMesh(const Eigen::Vector3d& size);

}  // namespace gcasp
