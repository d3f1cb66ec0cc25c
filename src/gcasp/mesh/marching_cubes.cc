#include "gcasp/mesh/marching_cubes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "gcasp/core/logging.h"

namespace gcasp {

ScalarGrid::ScalarGrid(const Eigen::Vector3i& size, const Eigen::Vector3d& origin, double spacing, float fill)
    : size(size), origin(origin), spacing(spacing), values(static_cast<size_t>(size.x()) * size.y() * size.z(), fill) {}

namespace {

// The grid's trilinear interpolation at `p` (clamped to the grid).
double TrilinearSample(const ScalarGrid& grid, const Eigen::Vector3d& p) {
  const Eigen::Vector3d g = (p - grid.origin) / grid.spacing;
  Eigen::Vector3i i0;
  for (int a = 0; a < 3; ++a) i0(a) = std::clamp(static_cast<int>(std::floor(g(a))), 0, grid.size(a) - 2);
  const Eigen::Vector3d t = (g - i0.cast<double>()).cwiseMax(0.0).cwiseMin(1.0);
  double value = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const double w = (dx ? t.x() : 1 - t.x()) * (dy ? t.y() : 1 - t.y()) * (dz ? t.z() : 1 - t.z());
    value += w * grid.at(i0.x() + dx, i0.y() + dy, i0.z() + dz);
  }
  return value;
}

// Orients `mesh` so that its normals point towards increasing values: the
// largest face's normal against the field half a grid step on either side.
void OrientTowardsIncreasingValues(const ScalarGrid& grid, TriangleMesh* mesh) {
  const Eigen::Index f = mesh->faces.cols();
  if (f == 0) return;
  Eigen::Index best = 0;
  double best_area = -1.0;
  const Eigen::Matrix3Xd normals = mesh->FaceNormals();
  auto corner = [&](int v, Eigen::Index k) -> Eigen::Vector3d { return mesh->vertices.col(mesh->faces(v, k)); };
  for (Eigen::Index k = 0; k < f; ++k) {
    const double area = (corner(1, k) - corner(0, k)).cross(corner(2, k) - corner(0, k)).norm();
    if (area > best_area) best_area = area, best = k;
  }
  const Eigen::Vector3d centroid = (corner(0, best) + corner(1, best) + corner(2, best)) / 3.0;
  const double step = 0.5 * grid.spacing;
  const Eigen::Vector3d n = normals.col(best);
  if (TrilinearSample(grid, centroid + step * n) < TrilinearSample(grid, centroid - step * n)) {
    mesh->FlipOrientation();
  }
}

}  // namespace

TriangleMesh ExtractIsosurface(const ScalarGrid& grid, double iso) {
  if ((grid.size.array() < 2).any()) throw std::invalid_argument("ExtractIsosurface: grid smaller than 2^3");
  CHECK_EQ(grid.values.size(), static_cast<size_t>(grid.size.x()) * grid.size.y() * grid.size.z());
  vtkNew<vtkImageData> image;
  image->SetDimensions(grid.size.x(), grid.size.y(), grid.size.z());
  image->SetOrigin(grid.origin.x(), grid.origin.y(), grid.origin.z());
  image->SetSpacing(grid.spacing, grid.spacing, grid.spacing);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(grid.values.size()));
  // Nudge exact iso values so that no vertex lies on the surface.
  const float isof = static_cast<float>(iso);
  const float nudge = std::max(1e-7f, std::abs(isof) * 1e-6f);
  for (size_t i = 0; i < grid.values.size(); ++i) {
    const float v = grid.values[i];
    scalars->SetValue(static_cast<vtkIdType>(i), v == isof ? isof + nudge : v);
  }
  image->GetPointData()->SetScalars(scalars);
  vtkNew<vtkFlyingEdges3D> flying_edges;
  flying_edges->SetInputData(image);
  flying_edges->SetValue(0, iso);
  flying_edges->ComputeNormalsOff();
  flying_edges->ComputeGradientsOff();
  flying_edges->ComputeScalarsOff();
  flying_edges->Update();
  vtkPolyData* poly = flying_edges->GetOutput();

  TriangleMesh mesh;
  const vtkIdType num_points = poly->GetNumberOfPoints();
  mesh.vertices.resize(3, num_points);
  for (vtkIdType i = 0; i < num_points; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    mesh.vertices.col(i) << p[0], p[1], p[2];
  }
  vtkCellArray* polys = poly->GetPolys();
  mesh.faces.resize(3, polys->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  Eigen::Index f = 0;
  for (polys->InitTraversal(); polys->GetNextCell(ids);) {
    if (ids->GetNumberOfIds() != 3) continue;
    mesh.faces.col(f++) << static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
        static_cast<int>(ids->GetId(2));
  }
  mesh.faces.conservativeResize(3, f);
  OrientTowardsIncreasingValues(grid, &mesh);
  return mesh;
}

}  // namespace gcasp
