#include "gcasp/shape/shape_eval.h"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "gcasp/eval/chamfer.h"

namespace gcasp {

void ShapeEvalOptions::Check() const {
  mesh.Check();
  fit.Check();
  if (chamfer_points < 100) throw std::invalid_argument("ShapeEvalOptions.chamfer_points must be >= 100");
}

double SurfaceChamfer(const TriangleMesh& a, const TriangleMesh& b, int num_points, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::Matrix3Xd pa = a.SampleSurface(num_points, rng);
  const Eigen::Matrix3Xd pb = b.SampleSurface(num_points, rng);
  return ChamferDistance(pa, pb);
}

ShapeReconstruction CompareWithReference(const ShapeModel& model, const LatentCode& z, const TriangleMesh& reference,
                                         const ShapeEvalOptions& options) {
  options.Check();
  ShapeReconstruction result;
  result.z = z;
  result.mesh = ExtractLatentMesh(model, z, options.mesh).mesh;
  if (result.mesh.Empty()) {
    result.error = "the decoded surface is empty";
    return result;
  }
  result.chamfer = SurfaceChamfer(result.mesh, reference, options.chamfer_points, options.seed);
  return result;
}

ShapeReconstruction FitAndCompare(const ShapeModel& model, const Eigen::Matrix3Xf& points,
                                  const Eigen::VectorXf& distances, const TriangleMesh& reference,
                                  const ShapeEvalOptions& options) {
  const LatentFitResult fit = FitLatentToSdf(model, points, distances, options.fit);
  ShapeReconstruction result = CompareWithReference(model, fit.z, reference, options);
  result.fit = fit.summary;
  return result;
}

SphereConsistency MeasureSphereConsistency(const ShapeModel& model, const std::vector<LatentCode>& latents) {
  SphereConsistency result;
  result.num_shapes = static_cast<int>(latents.size());
  if (latents.size() < 2) throw std::invalid_argument("MeasureSphereConsistency: needs at least two latents");
  const int n = model.architecture().num_spheres;
  std::vector<Eigen::Matrix3Xf> centers;
  for (const LatentCode& z : latents) {
    const std::vector<Sphere> spheres = model.Spheres(z);
    Eigen::Matrix3Xf c(3, n);
    for (int i = 0; i < n; ++i) c.col(i) = spheres[static_cast<size_t>(i)].center;
    centers.push_back(std::move(c));
  }
  const size_t s = centers.size();
  result.spread.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const auto& c : centers) mean += c.col(i);
    mean /= static_cast<float>(s);
    double sum = 0;
    for (const auto& c : centers) sum += (c.col(i) - mean).squaredNorm();
    result.spread[static_cast<size_t>(i)] = std::sqrt(sum / static_cast<double>(s));
  }
  std::vector<double> sorted = result.spread;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  result.median_spread = sorted[static_cast<size_t>(n / 2)];

  std::vector<double> neighbour;
  for (const auto& c : centers) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      float best = std::numeric_limits<float>::max();
      for (int j = 0; j < n; ++j) {
        if (j != i) best = std::min(best, (c.col(i) - c.col(j)).squaredNorm());
      }
      sum += std::sqrt(best);
    }
    neighbour.push_back(sum / n);
  }
  std::nth_element(neighbour.begin(), neighbour.begin() + neighbour.size() / 2, neighbour.end());
  result.median_neighbour_distance = neighbour[neighbour.size() / 2];

  long hits = 0, hits5 = 0, total = 0;
  for (size_t a = 0; a < s; ++a) {
    for (size_t b = 0; b < s; ++b) {
      if (a == b) continue;
      for (int i = 0; i < n; ++i) {
        const float own = (centers[b].col(i) - centers[a].col(i)).squaredNorm();
        int closer = 0;
        for (int j = 0; j < n; ++j) {
          if (j != i && (centers[b].col(j) - centers[a].col(i)).squaredNorm() < own) ++closer;
        }
        hits += closer == 0;
        hits5 += closer < 5;
        ++total;
      }
    }
  }
  result.identity_share = static_cast<double>(hits) / static_cast<double>(total);
  result.identity_share_top5 = static_cast<double>(hits5) / static_cast<double>(total);
  return result;
}

}  // namespace gcasp
