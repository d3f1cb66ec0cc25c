#include "gcasp/synth/sdf_sampling.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/nocs.h"
#include "gcasp/eval/chamfer.h"
#include "gcasp/raycast/ray_caster.h"

namespace gcasp {
namespace {

constexpr char kMagic[8] = {'G', 'C', 'S', 'D', 'F', '0', '0', '1'};
constexpr double kNocsBoundingRadius = 0.5;

}  // namespace

void SdfSamplingOptions::Check() const {
  if (num_near_coarse < 0) throw std::invalid_argument("SdfSamplingOptions.num_near_coarse must be >= 0");
  if (num_near_fine < 0) throw std::invalid_argument("SdfSamplingOptions.num_near_fine must be >= 0");
  if (num_uniform < 0) throw std::invalid_argument("SdfSamplingOptions.num_uniform must be >= 0");
  if (!(sigma_coarse > 0.0)) throw std::invalid_argument("SdfSamplingOptions.sigma_coarse must be > 0");
  if (!(sigma_fine > 0.0)) throw std::invalid_argument("SdfSamplingOptions.sigma_fine must be > 0");
  if (!(uniform_radius_scale > 0.0)) throw std::invalid_argument("SdfSamplingOptions.uniform_radius_scale must be > 0");
}

SdfSamples SampleSdf(const TriangleMesh& mesh_nocs, const SdfSamplingOptions& options) {
  options.Check();
  if (mesh_nocs.Empty()) throw std::invalid_argument("SampleSdf: empty mesh");
  RayCaster caster;
  caster.AddMesh(mesh_nocs, 0);
  caster.Commit();

  SdfSamples samples;
  samples.num_near_coarse = options.num_near_coarse;
  samples.num_near_fine = options.num_near_fine;
  samples.num_uniform = options.num_uniform;
  const int num_near = options.num_near_coarse + options.num_near_fine;
  const int n = num_near + options.num_uniform;
  samples.points.resize(3, n);
  samples.distances.resize(n);

  std::mt19937_64 rng(options.seed);
  std::vector<int> surface_faces;
  const Eigen::Matrix3Xd surface = mesh_nocs.SampleSurface(num_near, rng, &surface_faces);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < num_near; ++i) {
    const double sigma = i < options.num_near_coarse ? options.sigma_coarse : options.sigma_fine;
    points.col(i) = surface.col(i) + sigma * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  }
  const double radius = kNocsBoundingRadius * options.uniform_radius_scale;
  for (int i = num_near; i < n; ++i) {
    Eigen::Vector3d p;
    do p = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)); while (p.squaredNorm() > 1.0);
    points.col(i) = radius * p;
  }
  // Upper bounds on each sample's distance, so that each closest-point
  // query is one search of a small ball: a near sample's own surface point;
  // for a uniform one, the nearest of (a subset of) the surface points.
  Eigen::VectorXd bounds(n);
  // A near sample's distance is mostly its offset along the normal of its
  // surface point's face: a first search within a little more than that
  // usually finds the closest point (and is then exact); else the bound.
  Eigen::VectorXd guesses(n);
  for (int i = 0; i < num_near; ++i) {
    const Eigen::Vector3d offset = points.col(i) - surface.col(i);
    bounds(i) = offset.norm();
    const Eigen::Vector3i face = mesh_nocs.faces.col(surface_faces[static_cast<size_t>(i)]);
    const Eigen::Vector3d a = mesh_nocs.vertices.col(face(0));
    const Eigen::Vector3d normal =
        (mesh_nocs.vertices.col(face(1)) - a).cross(mesh_nocs.vertices.col(face(2)) - a).normalized();
    guesses(i) = std::min(bounds(i), 1.25 * std::abs(offset.dot(normal)) + 0.1 * bounds(i));
  }
  if (options.num_uniform > 0) {
    const Eigen::Matrix3Xd anchors =
        num_near >= 1024 ? Eigen::Matrix3Xd(surface.leftCols(std::min(num_near, 8192)))
                         : mesh_nocs.SampleSurface(8192, rng);
    // In chunks, one kd-tree each, in parallel.
    constexpr int kChunk = 8192;
    const int num_chunks = (options.num_uniform + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(dynamic, 1)
    for (int c = 0; c < num_chunks; ++c) {
      const int begin = num_near + c * kChunk, count = std::min(kChunk, n - begin);
      bounds.segment(begin, count) = NearestDistances(points.middleCols(begin, count), anchors);
    }
    guesses.tail(options.num_uniform) = bounds.tail(options.num_uniform);
  }
  // Fixed, generic directions for the parity votes.
  const Eigen::Vector3d directions[3] = {Eigen::Vector3d(0.5377, 0.8180, 0.2041).normalized(),
                                         Eigen::Vector3d(-0.7071, 0.1379, -0.6935).normalized(),
                                         Eigen::Vector3d(0.2263, -0.9010, 0.3702).normalized()};
#pragma omp parallel for schedule(dynamic, 1024)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = points.col(i);
    std::optional<ClosestPoint> found = caster.ClosestWithin(p, guesses(i));
    if (!found) found = caster.Closest(p, bounds(i));
    CHECK(found) << "SampleSdf: no closest point on a non-empty mesh";
    const ClosestPoint& closest = *found;
    const double distance = closest.distance;
    bool inside;
    if (options.sign_method == SignMethod::kPseudoNormal) {
      inside = (p - closest.point).dot(closest.pseudo_normal) < 0.0;
    } else {
      int votes = 0;
      for (const Eigen::Vector3d& d : directions) votes += caster.CountCrossings(p, d) % 2;
      inside = votes >= 2;
    }
    samples.points.col(i) = p.cast<float>();
    samples.distances(i) = static_cast<float>(inside ? -distance : distance);
  }
  return samples;
}

void WriteSdfSamples(const std::filesystem::path& path, const SdfSamples& samples) {
  static_assert(std::endian::native == std::endian::little);
  WriteAtomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw std::runtime_error("cannot open " + temporary.string());
    out.write(kMagic, sizeof(kMagic));
    const int32_t counts[3] = {samples.num_near_coarse, samples.num_near_fine, samples.num_uniform};
    out.write(reinterpret_cast<const char*>(counts), sizeof(counts));
    for (Eigen::Index i = 0; i < samples.points.cols(); ++i) {
      const float record[4] = {samples.points(0, i), samples.points(1, i), samples.points(2, i), samples.distances(i)};
      out.write(reinterpret_cast<const char*>(record), sizeof(record));
    }
    out.close();
    if (!out) throw std::runtime_error("error writing " + path.string());
  });
}

SdfSamples ReadSdfSamples(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open SDF samples");
  char magic[8];
  int32_t counts[3];
  in.read(magic, sizeof(magic));
  in.read(reinterpret_cast<char*>(counts), sizeof(counts));
  if (!in || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) {
    throw std::runtime_error(path.string() + ": not a gcasp SDF sample file");
  }
  if (counts[0] < 0 || counts[1] < 0 || counts[2] < 0) throw std::runtime_error(path.string() + ": bad sample counts");
  SdfSamples samples;
  samples.num_near_coarse = counts[0];
  samples.num_near_fine = counts[1];
  samples.num_uniform = counts[2];
  const Eigen::Index n = static_cast<Eigen::Index>(counts[0]) + counts[1] + counts[2];
  std::vector<float> data(4 * n);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(float)));
  if (!in) throw std::runtime_error(path.string() + ": truncated (expected " + std::to_string(n) + " samples)");
  samples.points.resize(3, n);
  samples.distances.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    samples.points.col(i) << data[4 * i], data[4 * i + 1], data[4 * i + 2];
    samples.distances(i) = data[4 * i + 3];
  }
  return samples;
}

TriangleMesh NormalizeToNocs(const TriangleMesh& mesh) {
  return mesh.Transformed(ComputeNocsNormalization(mesh.vertices).nocs_from_model());
}

}  // namespace gcasp
