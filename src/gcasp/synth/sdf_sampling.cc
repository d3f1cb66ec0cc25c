#include "gcasp/synth/sdf_sampling.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>

#include <omp.h>

#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/nocs.h"
#include "gcasp/raycast/closest_point_tree.h"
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

namespace {

// The sample positions (3xN: near coarse, near fine, uniform) and upper
// bounds on their distances, which prune each search from the start: a
// near sample's own surface point; none (infinity) for uniform ones. Into
// `points` and `bounds` as the caller sized them (N the options' total).
void DrawSamplePoints(const TriangleMesh& mesh_nocs, const SdfSamplingOptions& options, Eigen::Matrix3Xd* points,
                      Eigen::VectorXd* bounds) {
  const int num_near = options.num_near_coarse + options.num_near_fine;
  const int n = num_near + options.num_uniform;
  CHECK(points->cols() == n && bounds->size() == n) << "DrawSamplePoints: outputs not sized for " << n << " samples";
  std::mt19937_64 rng(options.seed);
  const Eigen::Matrix3Xd surface = mesh_nocs.SampleSurface(num_near, rng);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int i = 0; i < num_near; ++i) {
    const double sigma = i < options.num_near_coarse ? options.sigma_coarse : options.sigma_fine;
    // Components drawn z, y, x: the order GCC evaluated them in as the
    // arguments of one constructor (which C++ leaves unspecified), kept so
    // that sample files written before stay the same.
    Eigen::Vector3d offset;
    offset.z() = normal(rng);
    offset.y() = normal(rng);
    offset.x() = normal(rng);
    offset *= sigma;
    points->col(i) = surface.col(i) + offset;
    (*bounds)(i) = offset.norm();
  }
  const double radius = kNocsBoundingRadius * options.uniform_radius_scale;
  for (int i = num_near; i < n; ++i) {
    Eigen::Vector3d p;
    do {
      p.z() = uniform(rng);  // z, y, x as above
      p.y() = uniform(rng);
      p.x() = uniform(rng);
    } while (p.squaredNorm() > 1.0);
    points->col(i) = radius * p;
    (*bounds)(i) = std::numeric_limits<double>::infinity();
  }
}

}  // namespace

SdfSamples SampleSdf(const TriangleMesh& mesh_nocs, const SdfSamplingOptions& options) {
  options.Check();
  if (mesh_nocs.Empty()) throw std::invalid_argument("SampleSdf: empty mesh");
  ClosestPointTree tree;
  tree.AddMesh(mesh_nocs, 0);
  Eigen::Matrix3Xd points;
  Eigen::VectorXd bounds;
  // The hierarchy and the sample positions do not depend on each other:
  // built side by side (nested loops then run on their thread). The
  // hierarchy's ~60 MB (a 200k-face mesh) are allocated on the calling
  // thread: glibc gives another thread an arena of 64 MB heaps, which it
  // maps for such arrays and unmaps when they are freed, so that every call
  // faulted them in anew (measured: +80-100 ms on the mug). The positions'
  // arrays too; only the surface points are drawn into the other thread's.
  const int n = options.num_near_coarse + options.num_near_fine + options.num_uniform;
  points.resize(3, n);
  bounds.resize(n);
  std::exception_ptr error;
#pragma omp parallel num_threads(2)
  {
    const bool single = omp_get_num_threads() == 1;
    if (omp_get_thread_num() == 0) tree.Build();
    if (single || omp_get_thread_num() == 1) {
      try {
        DrawSamplePoints(mesh_nocs, options, &points, &bounds);
      } catch (...) {
        error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);

  SdfSamples samples;
  samples.num_near_coarse = options.num_near_coarse;
  samples.num_near_fine = options.num_near_fine;
  samples.num_uniform = options.num_uniform;
  const Eigen::VectorXd signed_distances = tree.SignedDistances(points, bounds);
  samples.points = points.cast<float>();
  if (options.sign_method == SignMethod::kPseudoNormal) {
    samples.distances = signed_distances.cast<float>();
  } else {
    samples.distances.resize(n);
    RayCaster caster;
    caster.AddMesh(mesh_nocs, 0);
    caster.Commit();
    // Fixed, generic directions for the parity votes.
    const Eigen::Vector3d directions[3] = {Eigen::Vector3d(0.5377, 0.8180, 0.2041).normalized(),
                                           Eigen::Vector3d(-0.7071, 0.1379, -0.6935).normalized(),
                                           Eigen::Vector3d(0.2263, -0.9010, 0.3702).normalized()};
#pragma omp parallel for schedule(dynamic, 1024)
    for (int i = 0; i < n; ++i) {
      int votes = 0;
      for (const Eigen::Vector3d& d : directions) votes += caster.CountCrossings(points.col(i), d) % 2;
      const double distance = std::abs(signed_distances(i));
      samples.distances(i) = static_cast<float>(votes >= 2 ? -distance : distance);
    }
  }
  return samples;
}

void WriteSdfSamples(const std::filesystem::path& path, const SdfSamples& samples) {
  static_assert(std::endian::native == std::endian::little);
  WriteAtomically(path, [&](const std::filesystem::path& temporary) {
    FileSink out(temporary, path);
    out.Write(kMagic, sizeof(kMagic));
    const int32_t counts[3] = {samples.num_near_coarse, samples.num_near_fine, samples.num_uniform};
    out.Write(counts, sizeof(counts));
    for (Eigen::Index i = 0; i < samples.points.cols(); ++i) {
      const float record[4] = {samples.points(0, i), samples.points(1, i), samples.points(2, i), samples.distances(i)};
      out.Write(record, sizeof(record));
    }
    out.Close();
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
