#include "gcasp/raycast/closest_point_tree.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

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

// (b - a) x (c - a) of face f: twice the area times the unit normal.
Eigen::Vector3d AreaNormal(const TriangleMesh& mesh, int f) {
  const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
  return (mesh.vertices.col(mesh.faces(1, f)) - a).cross(mesh.vertices.col(mesh.faces(2, f)) - a);
}

Eigen::Vector3d UnitOrZero(const Eigen::Vector3d& v) {
  const double length = v.norm();
  return length > 0.0 ? Eigen::Vector3d(v / length) : Eigen::Vector3d::Zero();
}

// One mesh's data for answers: the geometry and its incidences, from which
// the pseudo-normals of the closest feature are computed when asked: the
// angle-weighted normal at a vertex, the normalised sum of the normals of
// the faces on an edge.
struct MeshData {
  TriangleMesh mesh;
  int id = -1;
  // Half-edge 3 f + k runs from corner k to corner k + 1 of face f; by
  // vertex, the half-edges leaving it: corners[corner_start[v] ...
  // corner_start[v + 1]).
  std::vector<int> corner_start, corners;
  // The next half-edge on the same edge (whichever direction): a cycle, of
  // two on a manifold edge, of one on a boundary edge.
  std::vector<int> next_on_edge;

  Eigen::Vector3d EdgeNormal(int half_edge) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int h = half_edge;
    do {
      sum += UnitOrZero(AreaNormal(mesh, h / 3));
      h = next_on_edge[h];
    } while (h != half_edge);
    return UnitOrZero(sum);
  }

  Eigen::Vector3d VertexNormal(int v) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int x = corner_start[v]; x < corner_start[v + 1]; ++x) {
      const int h = corners[x], f = h / 3, k = h % 3;
      const Eigen::Vector3d e1 = (mesh.vertices.col(mesh.faces((k + 1) % 3, f)) - mesh.vertices.col(v)).normalized();
      const Eigen::Vector3d e2 = (mesh.vertices.col(mesh.faces((k + 2) % 3, f)) - mesh.vertices.col(v)).normalized();
      const double angle = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
      if (std::isfinite(angle)) sum += angle * UnitOrZero(AreaNormal(mesh, f));
    }
    return UnitOrZero(sum);
  }
};

// The incidences: corners by vertex (counting sort), and the edge cycles
// (parallel, OpenMP, by vertex).
void ComputeIncidences(MeshData* m) {
  const TriangleMesh& mesh = m->mesh;
  const int num_half_edges = 3 * mesh.NumFaces(), num_vertices = mesh.NumVertices();
  std::vector<int>& start = m->corner_start;
  std::vector<int>& corners = m->corners;
  start.assign(static_cast<size_t>(num_vertices) + 1, 0);
  corners.resize(static_cast<size_t>(num_half_edges));
  for (int h = 0; h < num_half_edges; ++h) ++start[static_cast<size_t>(mesh.faces(h % 3, h / 3)) + 1];
  for (int v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int h = 0; h < num_half_edges; ++h) corners[fill[mesh.faces(h % 3, h / 3)]++] = h;
  }
  m->next_on_edge.assign(static_cast<size_t>(num_half_edges), -1);
  auto target = [&](int h) { return mesh.faces((h % 3 + 1) % 3, h / 3); };
#pragma omp parallel for schedule(static)
  for (int v = 0; v < num_vertices; ++v) {
    // Vertex v owns its edges to larger vertices; the half-edges of edge
    // (v, w) leave v towards w or w towards v.
    for (int x = start[v]; x < start[v + 1]; ++x) {
      const int h = corners[x], w = target(h);
      if (w <= v || m->next_on_edge[h] >= 0) continue;
      // Link h, then each further half-edge of the edge, into a cycle.
      int last = h;
      auto link = [&](int next) {
        m->next_on_edge[last] = next;
        last = next;
      };
      for (int y = x + 1; y < start[v + 1]; ++y) {
        if (target(corners[y]) == w) link(corners[y]);
      }
      for (int y = start[w]; y < start[w + 1]; ++y) {
        if (target(corners[y]) == v) link(corners[y]);
      }
      m->next_on_edge[last] = h;
    }
  }
  // Half-edges from a vertex to itself (degenerate faces) are their own edge.
  for (int h = 0; h < num_half_edges; ++h) {
    if (m->next_on_edge[h] < 0) m->next_on_edge[h] = h;
  }
}

// Eight floats (GCC vector extensions: AVX where the code is compiled for
// it, else SSE halves). The helpers taking and returning them
// are always inlined, so the ABI note GCC gives for 32-byte vectors without
// AVX does not apply (-Wno-psabi for this file, CMakeLists.txt).
typedef float Float8 __attribute__((vector_size(32)));

template <typename V>
[[gnu::always_inline]] inline V Load(const float* x) {
  V v;
  std::memcpy(&v, x, sizeof(v));
  return v;
}
template <typename V>
[[gnu::always_inline]] inline V Min(V a, V b) {
  return a < b ? a : b;
}
template <typename V>
[[gnu::always_inline]] inline V Max(V a, V b) {
  return a > b ? a : b;
}

// Bit l set where a[l] <= b: SSE's sign masks of the two halves where x86
// has them (the search 4-5 % faster than with the lanes read one by one).
[[gnu::always_inline]] inline uint32_t LanesAtMost(Float8 a, float b) {
#if defined(__SSE__)
  __m128 lower, upper;
  std::memcpy(&lower, &a, sizeof(lower));
  std::memcpy(&upper, reinterpret_cast<const char*>(&a) + sizeof(lower), sizeof(upper));
  const __m128 bound = _mm_set1_ps(b);
  return static_cast<uint32_t>(_mm_movemask_ps(_mm_cmple_ps(lower, bound)) | _mm_movemask_ps(_mm_cmple_ps(upper, bound))
                                                                                 << 4);
#else
  uint32_t mask = 0;
  for (int l = 0; l < 8; ++l) mask |= static_cast<uint32_t>(a[l] <= b) << l;
  return mask;
#endif
}

// The least of the eight lanes (none is NaN).
[[gnu::always_inline]] inline float MinLane(Float8 a) {
  typedef float Float4 __attribute__((vector_size(16)));
  Float4 m = Min(__builtin_shufflevector(a, a, 0, 1, 2, 3), __builtin_shufflevector(a, a, 4, 5, 6, 7));
  m = Min(m, __builtin_shufflevector(m, m, 2, 3, 0, 1));
  m = Min(m, __builtin_shufflevector(m, m, 1, 0, 3, 2));
  return m[0];
}

constexpr int kLeafSize = 8;
// Children per inner node, tested together as the lanes of a Float8
// (measured against four children and Float4s: 4-6 % less time for
// `gcasp bench sdf`, the tree half as deep).
constexpr int kArity = 8;

// Eight triangles, structure of arrays: their vertices relative to the
// block's origin in float (vertex a opposite the longest edge, which makes
// the normal's rounding smallest), and for slivers the rounding-safe slack.
struct alignas(32) Block {
  double origin[3];
  float ax[8], ay[8], az[8], bx[8], by[8], bz[8], cx[8], cy[8], cz[8];
  // 0, or for a sliver (twice its area below 1e-2 |ab| |ac|, where float
  // cannot place the projection) its height over the longest edge: the
  // lane's value is then a lower bound, the edge distance minus the height.
  float slack[8];
  int32_t has_sliver;
};

// An oriented box around a subtree's triangles, relative to the tree's centre:
// the rows of `axes` are its frame (the first the area-weighted normal),
// [lower, upper] its extent along each, rounded outwards. On a smooth
// surface it is nearly flat, so a query beside the subtree is bounded by
// its lateral distance, which the axis-aligned box of a tilted patch does
// not see. Kept in the parent node and tested with the axis-aligned box
// (the farther bound wins), so that such subtrees are never visited
// (measured on far queries: ~36 blocks popped per query, ~28 of them
// rejected by the blocks' oriented boxes).
struct OrientedBox {
  float axes[9], lower[3], upper[3];
};

// The floats next to f (not NaN) below and above: std::nextafter without
// its library call (the search takes one in most leaves).
float NextBelow(float f) {
  if (f == 0.0f) return -std::numeric_limits<float>::denorm_min();
  const uint32_t bits = std::bit_cast<uint32_t>(f);
  return std::bit_cast<float>(f > 0.0f ? bits - 1 : bits + 1);
}
float NextAbove(float f) {
  if (f == 0.0f) return std::numeric_limits<float>::denorm_min();
  const uint32_t bits = std::bit_cast<uint32_t>(f);
  return std::bit_cast<float>(f > 0.0f ? bits + 1 : bits - 1);
}

// The float nearest x (within float's range) on its lower and upper side.
float RoundDown(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? NextBelow(f) : f;
}
// The largest float at most x >= 0 (infinity for infinity): a float is at
// most x exactly when it is at most this.
float RoundDownLimit(double x) {
  if (!(x < std::numeric_limits<float>::max())) {
    return x == std::numeric_limits<double>::infinity() ? std::numeric_limits<float>::infinity()
                                                        : std::numeric_limits<float>::max();
  }
  return RoundDown(x);
}
// A float above x >= 0 by a relative 1e-6 (infinity beyond float's range).
float RoundUpLimit(double x) {
  const double above = x * (1.0 + 1e-6);
  return above < std::numeric_limits<float>::max() ? static_cast<float>(above) : std::numeric_limits<float>::infinity();
}
float RoundUp(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? NextAbove(f) : f;
}

// The oriented box around `points` whose first axis is the normalised
// area-weighted normal (z where it vanishes), with two axes across it (any
// orthonormal frame bounds the points; this one makes a smooth patch's box
// thin). The extents use the float axes the queries use, widened by `pad`
// and rounded outwards.
OrientedBox OrientedBoxAround(const Eigen::Vector3d& area_normal, const Eigen::Vector3d* points, int num_points,
                              double pad) {
  const Eigen::Vector3d normal =
      area_normal.norm() > 0.0 ? Eigen::Vector3d(area_normal.normalized()) : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d helper = std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d across = normal.cross(helper).normalized();
  const Eigen::Vector3d frame[3] = {normal, across, normal.cross(across)};
  OrientedBox box;
  for (int a = 0; a < 3; ++a) {
    for (int x = 0; x < 3; ++x) box.axes[3 * a + x] = static_cast<float>(frame[a](x));
    const Eigen::Vector3d axis(box.axes[3 * a], box.axes[3 * a + 1], box.axes[3 * a + 2]);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int k = 0; k < num_points; ++k) {
      const double t = axis.dot(points[k]);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    box.lower[a] = RoundDown(lo - pad);
    box.upper[a] = RoundUp(hi + pad);
  }
  return box;
}

// The eight corners of an oriented box (its float axes, inverted exactly).
void OrientedBoxCorners(const OrientedBox& box, Eigen::Vector3d corners[8]) {
  Eigen::Matrix3d axes;
  for (int a = 0; a < 3; ++a) axes.row(a) << box.axes[3 * a], box.axes[3 * a + 1], box.axes[3 * a + 2];
  const Eigen::Matrix3d inverse = axes.inverse();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d extent((c & 1) ? box.upper[0] : box.lower[0], (c & 2) ? box.upper[1] : box.lower[1],
                                 (c & 4) ? box.upper[2] : box.lower[2]);
    corners[c] = inverse * extent;
  }
}

// Squared distances (float; see kExactRelativeMargin) from p, relative to
// the block's origin, to its eight triangles, branch-free: the projection
// onto the plane where it falls inside the triangle, else the nearest of
// the three edges.
[[gnu::always_inline]] inline Float8 BlockSquaredDistances(const Block& b, Float8 px, Float8 py, Float8 pz) {
  const Float8 zero = Float8{} + 0.0f, one = Float8{} + 1.0f, tiny = Float8{} + 1e-30f;
  const Float8 ax = Load<Float8>(b.ax), ay = Load<Float8>(b.ay), az = Load<Float8>(b.az);
  const Float8 bx = Load<Float8>(b.bx), by = Load<Float8>(b.by), bz = Load<Float8>(b.bz);
  const Float8 cx = Load<Float8>(b.cx), cy = Load<Float8>(b.cy), cz = Load<Float8>(b.cz);
  const Float8 pax = px - ax, pay = py - ay, paz = pz - az;
  const Float8 pbx = px - bx, pby = py - by, pbz = pz - bz;
  const Float8 pcx = px - cx, pcy = py - cy, pcz = pz - cz;
  const Float8 abx = bx - ax, aby = by - ay, abz = bz - az;
  const Float8 bcx = cx - bx, bcy = cy - by, bcz = cz - bz;
  const Float8 cax = ax - cx, cay = ay - cy, caz = az - cz;
  // Edge segments (a zero-length edge: its start point).
  const Float8 ab2 = abx * abx + aby * aby + abz * abz, bc2 = bcx * bcx + bcy * bcy + bcz * bcz,
               ca2 = cax * cax + cay * cay + caz * caz;
  const Float8 t0 = Min(Max((abx * pax + aby * pay + abz * paz) / Max(ab2, tiny), zero), one);
  const Float8 t1 = Min(Max((bcx * pbx + bcy * pby + bcz * pbz) / Max(bc2, tiny), zero), one);
  const Float8 t2 = Min(Max((cax * pcx + cay * pcy + caz * pcz) / Max(ca2, tiny), zero), one);
  const Float8 d0x = abx * t0 - pax, d0y = aby * t0 - pay, d0z = abz * t0 - paz;
  const Float8 d1x = bcx * t1 - pbx, d1y = bcy * t1 - pby, d1z = bcz * t1 - pbz;
  const Float8 d2x = cax * t2 - pcx, d2y = cay * t2 - pcy, d2z = caz * t2 - pcz;
  const Float8 edge =
      Min(Min(d0x * d0x + d0y * d0y + d0z * d0z, d1x * d1x + d1y * d1y + d1z * d1z), d2x * d2x + d2y * d2y + d2z * d2z);
  // The normal n = ab x ac; inside the prism over the triangle: on the
  // inner side of each edge, (n x edge) . (p - edge start) >= 0. Slivers
  // take the edges only.
  const Float8 nx = abz * cay - aby * caz, ny = abx * caz - abz * cax, nz = aby * cax - abx * cay;
  const Float8 n2 = nx * nx + ny * ny + nz * nz;
  const Float8 s0 = (ny * abz - nz * aby) * pax + (nz * abx - nx * abz) * pay + (nx * aby - ny * abx) * paz;
  const Float8 s1 = (ny * bcz - nz * bcy) * pbx + (nz * bcx - nx * bcz) * pby + (nx * bcy - ny * bcx) * pbz;
  const Float8 s2 = (ny * caz - nz * cay) * pcx + (nz * cax - nx * caz) * pcy + (nx * cay - ny * cax) * pcz;
  const Float8 height = nx * pax + ny * pay + nz * paz;
  const Float8 plane = height * height / Max(n2, tiny);
  const Float8 slack = Load<Float8>(b.slack);
  Float8 value = (Min(Min(s0, s1), s2) >= zero) & (slack == zero) ? plane : edge;
  if (b.has_sliver) {
    // (distance to the edges - slack)^2, clamped at 0.
    for (int l = 0; l < 8; ++l) {
      if (b.slack[l] <= 0.0f) continue;
      const float lowered = std::max(std::sqrt(edge[l]) - b.slack[l], 0.0f);
      value[l] = lowered * lowered;
    }
  }
  return value;
}

// A node of up to kArity children: their axis-aligned boxes in float,
// rounded outwards and relative to the tree's centre (empty slots: an empty
// box), and their oriented boxes (frame axis a's components and extent;
// unbounded for empty slots).
struct alignas(32) InnerNode {
  float lower_x[kArity], lower_y[kArity], lower_z[kArity], upper_x[kArity], upper_y[kArity], upper_z[kArity];
  float axis_x[3][kArity], axis_y[3][kArity], axis_z[3][kArity], axis_lower[3][kArity], axis_upper[3][kArity];
  // kLeafBit | block index for a leaf (one block), an inner node's index,
  // or kNoChild.
  uint32_t children[kArity];
  // Bit l set where children[l] is not kNoChild.
  uint32_t occupied;
};

constexpr uint32_t kLeafBit = 0x80000000u;
constexpr uint32_t kNoChild = 0xffffffffu;

// Lower bounds on the squared distances from p to the children (the
// farther of their axis-aligned and oriented boxes; infinite for empty
// slots), in float (see kExactRelativeMargin).
[[gnu::always_inline]] inline Float8 BoxSquaredDistances(const InnerNode& node, Float8 px, Float8 py, Float8 pz) {
  const Float8 zero = Float8{} + 0.0f;
  const Float8 dx = Max(Max(Load<Float8>(node.lower_x) - px, px - Load<Float8>(node.upper_x)), zero);
  const Float8 dy = Max(Max(Load<Float8>(node.lower_y) - py, py - Load<Float8>(node.upper_y)), zero);
  const Float8 dz = Max(Max(Load<Float8>(node.lower_z) - pz, pz - Load<Float8>(node.upper_z)), zero);
  const Float8 aligned = dx * dx + dy * dy + dz * dz;
  Float8 oriented = zero;
  for (int a = 0; a < 3; ++a) {
    const Float8 t =
        Load<Float8>(node.axis_x[a]) * px + Load<Float8>(node.axis_y[a]) * py + Load<Float8>(node.axis_z[a]) * pz;
    const Float8 excess = Max(Max(Load<Float8>(node.axis_lower[a]) - t, t - Load<Float8>(node.axis_upper[a])), zero);
    oriented += excess * excess;
  }
  return Max(aligned, oriented);
}

// Asks for the cache lines of *data ahead of its use: a
// waiting child's node or block, a candidate's exact triangle (measured:
// 2-4 % and 8-9 % off the searches).
template <typename T>
[[gnu::always_inline]] inline void Prefetch(const T* data) {
  const char* begin = reinterpret_cast<const char*>(data);
  for (size_t offset = 0; offset < sizeof(T); offset += 64) __builtin_prefetch(begin + offset);
  __builtin_prefetch(begin + sizeof(T) - 1);
}

// Sorts (key, value) pairs by key, stably (three 11-bit radix passes; keys
// have 30 bits).
void RadixSort(std::vector<std::pair<uint32_t, uint32_t>>* items) {
  std::vector<std::pair<uint32_t, uint32_t>> scratch(items->size());
  for (int shift = 0; shift < 33; shift += 11) {
    size_t counts[2049] = {};
    for (const auto& item : *items) ++counts[((item.first >> shift) & 2047) + 1];
    for (int k = 0; k < 2048; ++k) counts[k + 1] += counts[k];
    for (const auto& item : *items) scratch[counts[(item.first >> shift) & 2047]++] = item;
    items->swap(scratch);
  }
}

// 10 bits per axis of a point in [0, 1]^3, interleaved (Morton order).
uint32_t MortonCode(const Eigen::Vector3d& unit) {
  auto spread = [](uint32_t x) {
    x &= 0x3ff;
    x = (x | x << 16) & 0x030000ff;
    x = (x | x << 8) & 0x0300f00f;
    x = (x | x << 4) & 0x030c30c3;
    x = (x | x << 2) & 0x09249249;
    return x;
  };
  uint32_t code = 0;
  for (int a = 0; a < 3; ++a) code |= spread(static_cast<uint32_t>(std::clamp(unit(a), 0.0, 1.0) * 1023.0)) << a;
  return code;
}

// Items sorted along the Morton curve of their points over `box`.
std::vector<std::pair<uint32_t, uint32_t>> MortonOrder(const Eigen::Matrix3Xd& points, const Eigen::AlignedBox3d& box) {
  CHECK_LT(points.cols(), Eigen::Index{1} << 31) << "ClosestPointTree: too many items";
  const Eigen::Vector3d extent = box.sizes().cwiseMax(1e-300);
  std::vector<std::pair<uint32_t, uint32_t>> order(static_cast<size_t>(points.cols()));
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    order[i] = {MortonCode((points.col(i) - box.min()).cwiseQuotient(extent)), static_cast<uint32_t>(i)};
  }
  RadixSort(&order);
  return order;
}

// A tie within this relative tolerance goes to the larger triangle, so that
// a sliver (whose normal and region tests are unreliable) never decides the
// sign at a shared edge or vertex.
constexpr double kTieTolerance = 1e-9;
// Boxes and triangles whose float distance is within this margin of the
// best are searched, and such triangles evaluated exactly (Ericson's test
// on the double mesh), so that the answer does not depend on the float
// rounding: of the vertices (~6e-8 of a block's extent) and the query's
// offsets (~6e-8 of the extent), both well inside the absolute margin, and
// of the normal of a triangle that is not a sliver (~6e-8 / 1e-2 = 6e-6
// relative, times the query's distance: a third of the relative margin).
constexpr double kExactRelativeMargin = 2e-5;
constexpr double kExactAbsoluteMargin = 2e-6;  // times the tree's extent

// A block lane's triangle, for the exact tests and the answer (unused
// lanes repeat the block's last triangle).
struct ExactTriangle {
  double xyz[9];  // corner 0, 1, 2
  int triangle;   // global index

  Eigen::Map<const Eigen::Vector3d> corner(int k) const { return Eigen::Map<const Eigen::Vector3d>(xyz + 3 * k); }
  // The face's (b - a) x (c - a), as AreaNormal computes it from the mesh.
  Eigen::Vector3d AreaNormal() const { return (corner(1) - corner(0)).cross(corner(2) - corner(0)); }
  double TwiceArea() const { return AreaNormal().norm(); }
};

}  // namespace

struct ClosestPointTree::Impl {
  std::vector<MeshData> meshes;
  // meshes[i]'s triangles are global indices [first_triangle[i], first_triangle[i + 1]).
  std::vector<int> first_triangle{0};
  bool built = false;
  // The hierarchy: nodes[0] is the root unless the root is a leaf.
  std::vector<InnerNode> nodes;
  std::vector<Block> blocks;
  // The lanes' triangles in double, corners in the face's order, with
  // their global indices, 8 per block: the exact tests read them next to
  // each other (and the float search never does) instead of
  // gathering vertices from the mesh (measured: those loads were the
  // search's largest cost).
  std::vector<ExactTriangle> exact;
  uint32_t root = kNoChild;  // kNoChild: no triangles
  double margin = 0.0;       // kExactAbsoluteMargin x the extent
  // The centre of the triangles' bounds: node boxes are stored relative to
  // it, so that their float rounding (and the query's) scales with the
  // extent, not with how far the mesh lies from the origin.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();

  // The squared limit for a distance known within `margins` times the
  // rounding margins (see kExactRelativeMargin): what prunes the search.
  double SquaredLimit(double distance, int margins) const {
    const double widened = distance * (1.0 + margins * kExactRelativeMargin) + margins * margin;
    return widened * widened;
  }

  std::pair<const MeshData*, int> Triangle(int global) const {
    const auto it = std::upper_bound(first_triangle.begin(), first_triangle.end(), global);
    const size_t mesh = static_cast<size_t>(it - first_triangle.begin()) - 1;
    return {&meshes[mesh], global - first_triangle[mesh]};
  }

  static constexpr size_t kNoSlot = std::numeric_limits<size_t>::max();
  struct Best {
    double squared = std::numeric_limits<double>::infinity();  // exact (Ericson)
    double area = -1.0;     // twice the triangle's area; negative: not computed yet (needed for ties only)
    size_t slot = kNoSlot;  // its block lane; kNoSlot: none yet
    Feature feature = Feature::kFace;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };

  // Exact evaluation of the triangle in block lane `slot` (8 x block +
  // lane) against the best so far; whether it became the best.
  bool Consider(const Eigen::Vector3d& query, size_t slot, Best* best) const {
    const ExactTriangle& t = exact[slot];
    Feature feature;
    const Eigen::Vector3d p = ClosestOnTriangle(query, t.corner(0), t.corner(1), t.corner(2), &feature);
    const double squared = (p - query).squaredNorm();
    if (squared > best->squared * (1.0 + kTieTolerance) + 1e-300) return false;
    double area = -1.0;
    if (!(squared < best->squared * (1.0 - kTieTolerance))) {
      // A tie: the larger triangle, then the lower index.
      area = t.TwiceArea();
      if (best->area < 0.0) best->area = exact[best->slot].TwiceArea();
      if (!(area > best->area || (area == best->area && t.triangle < exact[best->slot].triangle))) return false;
    }
    *best = Best{squared, area, slot, feature, p};
    return true;
  }

  // A subtree as its parent needs it: index (kLeafBit | block for a block),
  // boxes, and the sum of its triangles' area-weighted normals.
  struct Subtree {
    uint32_t index = kNoChild;
    Eigen::AlignedBox3d box;
    OrientedBox oriented;
    Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();
  };
  // Builds blocks and nodes over the Morton-sorted triangles [begin, end).
  Subtree BuildRange(const std::vector<std::pair<uint32_t, uint32_t>>& sorted, size_t begin, size_t end);
  Subtree MakeLeaf(const std::vector<std::pair<uint32_t, uint32_t>>& sorted, size_t begin, size_t end);
  // Blocks and nodes over the triangles (centroids by global index, within `bounds`).
  void BuildHierarchy(const Eigen::Matrix3Xd& centroids, const Eigen::AlignedBox3d& bounds);

  // The closest point within `radius` (inclusive), else nothing.
  std::optional<ClosestPoint> Search(const Eigen::Vector3d& query, double radius) const;

  // Block lanes within the search's limit, evaluated exactly later, in
  // order of their float distances (most fall out of the limit by then;
  // each exact test reads the lane's double triangle, which the float
  // search need not touch).
  struct Candidates {
    struct Lane {
      float squared;
      size_t slot;
    };
    static constexpr int kMax = 64;
    Lane lanes[kMax];
    int size = 0;
  };
  // Evaluates the candidates within `*limit` exactly, nearest first,
  // lowering the limit as the best improves; empties them.
  void Flush(const Eigen::Vector3d& query, Candidates* candidates, Best* best, double* limit) const {
    Candidates::Lane* lanes = candidates->lanes;
    std::sort(lanes, lanes + candidates->size,
              [](const Candidates::Lane& x, const Candidates::Lane& y) { return x.squared < y.squared; });
    for (int c = 0; c < candidates->size; ++c) {
      if (lanes[c].squared > *limit) break;
      if (!Consider(query, lanes[c].slot, best)) continue;
      *limit = std::min(*limit, SquaredLimit(std::sqrt(best->squared), 1));
    }
    candidates->size = 0;
  }
  // The float distances of a block's triangles: the nearest lowers the
  // limit (with twice the margins, it bounds the exact best), and the lanes
  // within it become candidates.
  [[gnu::always_inline]] void VisitBlock(const Eigen::Vector3d& query, size_t block_index, Candidates* candidates,
                                         Best* best, double* limit) const {
    const Block& block = blocks[block_index];
    const float px = static_cast<float>(query.x() - block.origin[0]),
                py = static_cast<float>(query.y() - block.origin[1]),
                pz = static_cast<float>(query.z() - block.origin[2]);
    const Float8 squared = BlockSquaredDistances(block, Float8{} + px, Float8{} + py, Float8{} + pz);
    const float nearest = MinLane(squared);
    if (!(nearest <= *limit)) return;
    *limit = std::min(*limit, SquaredLimit(std::sqrt(static_cast<double>(nearest)), 2));
    if (candidates->size + kLeafSize > Candidates::kMax) Flush(query, candidates, best, limit);
    // The lanes within the (double) limit: a float at most it is so.
    const float limit_below = RoundDownLimit(*limit);
    for (uint32_t within = LanesAtMost(squared, limit_below); within != 0; within &= within - 1) {
      const int l = std::countr_zero(within);
      const size_t slot = kLeafSize * block_index + l;
      candidates->lanes[candidates->size++] = {squared[l], slot};
      Prefetch(&exact[slot]);
    }
  }
  // The answer for the best triangle the search found: its point, mesh,
  // face and the pseudo-normal of the feature it lies on.
  ClosestPoint ResultOf(const Best& best) const;
};

namespace {

// The Morton-sorted triangles [begin, end) cut into up to kArity ranges, as
// BuildRange describes; returns how many.
int SplitRange(const std::vector<std::pair<uint32_t, uint32_t>>& sorted, size_t begin, size_t end,
               std::pair<size_t, size_t> (&ranges)[kArity]) {
  const size_t count = end - begin;
  int num_ranges = 0;
  if (count <= kArity * static_cast<size_t>(kLeafSize)) {
    const size_t parts = (count + kLeafSize - 1) / kLeafSize;
    for (size_t k = 0; k < parts; ++k) {
      ranges[num_ranges++] = {begin + k * count / parts, begin + (k + 1) * count / parts};
    }
    return num_ranges;
  }
  ranges[num_ranges++] = {begin, end};
  while (num_ranges < kArity) {
    // Split the largest range.
    int largest = 0;
    for (int k = 1; k < num_ranges; ++k) {
      if (ranges[k].second - ranges[k].first > ranges[largest].second - ranges[largest].first) largest = k;
    }
    const size_t first = ranges[largest].first, last = ranges[largest].second;
    if (last - first <= static_cast<size_t>(kLeafSize)) break;
    size_t split = first + (last - first) / 2;
    const uint32_t differing = sorted[first].first ^ sorted[last - 1].first;
    if (differing != 0) {
      const uint32_t bit = 1u << (31 - std::countl_zero(differing));
      split = static_cast<size_t>(std::partition_point(sorted.begin() + static_cast<std::ptrdiff_t>(first),
                                                       sorted.begin() + static_cast<std::ptrdiff_t>(last),
                                                       [bit](const auto& item) { return (item.first & bit) == 0; }) -
                                  sorted.begin());
    }
    for (int k = num_ranges; k > largest + 1; --k) ranges[k] = ranges[k - 1];
    ranges[largest] = {first, split};
    ranges[largest + 1] = {split, last};
    ++num_ranges;
  }
  return num_ranges;
}

}  // namespace

// The hierarchy over triangles sorted along the Morton curve of their
// centroids: a range is split where the highest differing code bit flips
// (the halves of the octree cell it spans), the largest range first until
// there are kArity; a range of up to kArity x kLeafSize is cut into equal
// runs of up to kLeafSize triangles, one block each (rounding the splits to
// whole blocks instead, which fills the leaves, made the search ~9 % slower).
ClosestPointTree::Impl::Subtree ClosestPointTree::Impl::BuildRange(
    const std::vector<std::pair<uint32_t, uint32_t>>& sorted, size_t begin, size_t end) {
  const size_t count = end - begin;
  if (count <= static_cast<size_t>(kLeafSize)) return MakeLeaf(sorted, begin, end);
  std::pair<size_t, size_t> ranges[kArity];
  const int num_ranges = SplitRange(sorted, begin, end, ranges);
  const uint32_t index = static_cast<uint32_t>(nodes.size());
  nodes.emplace_back().occupied = 0;
  for (int l = 0; l < kArity; ++l) {
    InnerNode& node = nodes[index];
    node.lower_x[l] = node.lower_y[l] = node.lower_z[l] = std::numeric_limits<float>::infinity();
    node.upper_x[l] = node.upper_y[l] = node.upper_z[l] = -std::numeric_limits<float>::infinity();
    node.children[l] = kNoChild;
    for (int a = 0; a < 3; ++a) {
      node.axis_x[a][l] = node.axis_y[a][l] = node.axis_z[a][l] = 0.0f;
      node.axis_lower[a][l] = -std::numeric_limits<float>::infinity();
      node.axis_upper[a][l] = std::numeric_limits<float>::infinity();
    }
  }
  Subtree result;
  result.index = index;
  Eigen::Vector3d child_corners[kArity * 8];
  double magnitude = 0.0;
  for (int k = 0; k < num_ranges; ++k) {
    const Subtree built = BuildRange(sorted, ranges[k].first, ranges[k].second);
    const uint32_t child = built.index;
    const Eigen::AlignedBox3d& child_box = built.box;
    InnerNode& node = nodes[index];  // BuildRange grows `nodes`
    node.children[k] = child;
    node.occupied |= 1u << k;
    node.lower_x[k] = RoundDown(child_box.min().x() - center.x());
    node.lower_y[k] = RoundDown(child_box.min().y() - center.y());
    node.lower_z[k] = RoundDown(child_box.min().z() - center.z());
    node.upper_x[k] = RoundUp(child_box.max().x() - center.x());
    node.upper_y[k] = RoundUp(child_box.max().y() - center.y());
    node.upper_z[k] = RoundUp(child_box.max().z() - center.z());
    for (int a = 0; a < 3; ++a) {
      node.axis_x[a][k] = built.oriented.axes[3 * a];
      node.axis_y[a][k] = built.oriented.axes[3 * a + 1];
      node.axis_z[a][k] = built.oriented.axes[3 * a + 2];
      node.axis_lower[a][k] = built.oriented.lower[a];
      node.axis_upper[a][k] = built.oriented.upper[a];
    }
    result.box.extend(child_box);
    result.area_normal += built.area_normal;
    OrientedBoxCorners(built.oriented, child_corners + 8 * k);
    for (int c = 0; c < 8; ++c) magnitude = std::max(magnitude, child_corners[8 * k + c].cwiseAbs().maxCoeff());
  }
  // Around the children's oriented boxes, widened for the rounding of
  // their corners (~1e-7 of the coordinates).
  result.oriented = OrientedBoxAround(result.area_normal, child_corners, 8 * num_ranges, 1e-6 * magnitude);
  return result;
}

ClosestPointTree::Impl::Subtree ClosestPointTree::Impl::MakeLeaf(
    const std::vector<std::pair<uint32_t, uint32_t>>& sorted, size_t begin, size_t end) {
  Eigen::Vector3d corners[kLeafSize][3];
  Eigen::AlignedBox3d box;
  int triangles[kLeafSize];
  for (int l = 0; l < kLeafSize; ++l) {
    triangles[l] = static_cast<int>(sorted[std::min(begin + l, end - 1)].second);
    const auto [m, f] = Triangle(triangles[l]);
    for (int v = 0; v < 3; ++v) {
      corners[l][v] = m->mesh.vertices.col(m->mesh.faces(v, f));
      box.extend(corners[l][v]);
    }
  }
  const uint32_t index = static_cast<uint32_t>(blocks.size());
  Block& block = blocks.emplace_back();
  Subtree result;
  result.index = kLeafBit | index;
  result.box = box;
  Eigen::Vector3d relative[3 * kLeafSize];  // the corners, relative to the tree's centre
  const Eigen::Vector3d origin = box.center();
  for (int a = 0; a < 3; ++a) block.origin[a] = origin(a);
  block.has_sliver = 0;
  float* fields[3][3] = {
      {block.ax, block.ay, block.az}, {block.bx, block.by, block.bz}, {block.cx, block.cy, block.cz}};
  for (int l = 0; l < kLeafSize; ++l) {
    // Rotate (keeping the orientation) so that a is opposite the longest edge.
    const Eigen::Vector3d* c = corners[l];
    const double lengths[3] = {(c[2] - c[1]).norm(), (c[0] - c[2]).norm(), (c[1] - c[0]).norm()};
    const int a = static_cast<int>(std::max_element(lengths, lengths + 3) - lengths);
    const Eigen::Vector3d& va = c[a];
    const Eigen::Vector3d& vb = c[(a + 1) % 3];
    const Eigen::Vector3d& vc = c[(a + 2) % 3];
    for (int x = 0; x < 3; ++x) {
      fields[0][x][l] = static_cast<float>(va(x) - origin(x));
      fields[1][x][l] = static_cast<float>(vb(x) - origin(x));
      fields[2][x][l] = static_cast<float>(vc(x) - origin(x));
    }
    const Eigen::Vector3d area_normal = (vb - va).cross(vc - va);  // the face's: the rotation keeps it
    const double twice_area = area_normal.norm();
    // |vb - va| and |vc - va| (the same roundings as these edges' lengths).
    const bool sliver = !(twice_area >= 1e-2 * lengths[(a + 2) % 3] * lengths[(a + 1) % 3]);
    block.slack[l] = sliver ? std::max(static_cast<float>(twice_area / std::max(lengths[a], 1e-300)),
                                       std::numeric_limits<float>::min())
                            : 0.0f;
    block.has_sliver |= sliver;
    ExactTriangle& t = exact.emplace_back();
    t.triangle = triangles[l];
    for (int v = 0; v < 3; ++v) {
      Eigen::Map<Eigen::Vector3d>(t.xyz + 3 * v) = corners[l][v];
      relative[3 * l + v] = corners[l][v] - center;
    }
    result.area_normal += area_normal;
  }
  result.oriented = OrientedBoxAround(result.area_normal, relative, 3 * kLeafSize, 0.0);
  return result;
}

// The search, compiled three times on x86-64 (x86-64-v4, whose AVX-512
// gives it twice the vector registers: measured 3-5 % faster than AVX2;
// AVX2; the baseline), chosen by the CPU at load time.
#if defined(__x86_64__) && defined(__GNUC__)
#define GCASP_SEARCH_TARGETS __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define GCASP_SEARCH_TARGETS
#endif
GCASP_SEARCH_TARGETS
std::optional<ClosestPoint> ClosestPointTree::Impl::Search(const Eigen::Vector3d& query, double radius) const {
  CHECK(built) << "ClosestPointTree::Build() must be called before queries";
  if (root == kNoChild) return std::nullopt;
  const double radius_squared = radius * radius;
  Best best;
  // Nodes and triangles farther than this are pruned: the radius with the
  // margins above (the float distance of a triangle within the radius may
  // exceed it), then the nearest float distance so far with twice the
  // margins (it bounds the exact best), then the exact best's with the
  // margins. Exact distances beyond the radius are dropped at the end.
  double limit = SquaredLimit(radius, 1);
  Candidates candidates;
  const Float8 qx = Float8{} + static_cast<float>(query.x() - center.x()),
               qy = Float8{} + static_cast<float>(query.y() - center.y()),
               qz = Float8{} + static_cast<float>(query.z() - center.z());
  struct Entry {
    uint32_t node;
    double squared;
  };
  // A path holds at most ~30 + log8(n) nodes (each at least one Morton bit
  // deeper than its parent, or a range of equal codes cut in eighths),
  // each leaving at most kArity - 1 children waiting.
  constexpr int kStackSize = (kArity - 1) * 45;
  Entry stack[kStackSize];
  int size = 0;
  // The node being visited; the others within the limit wait on the stack.
  Entry current = {root, 0.0};
  auto pop = [&] {
    while (size > 0) {
      current = stack[--size];
      if (current.squared <= limit) return true;
    }
    return false;
  };
  for (;;) {
    if (current.node & kLeafBit) {
      VisitBlock(query, current.node & ~kLeafBit, &candidates, &best, &limit);
    } else {
      const InnerNode& node = nodes[current.node];
      const Float8 squared = BoxSquaredDistances(node, qx, qy, qz);
      // The children within the limit (a float bound above it, with
      // slack for the boxes' own rounding: none pruned that the double
      // limit keeps).
      uint32_t within = LanesAtMost(squared, RoundUpLimit(limit)) & node.occupied;
      if (within != 0) {
        int nearest = std::countr_zero(within);
        within &= within - 1;
        if (within != 0) {
          // Visit the nearest now; push the others as they come (sorting
          // them farthest first took 3 % longer than it saved).
          CHECK_LE(size + (kArity - 1), kStackSize) << "ClosestPointTree: traversal stack overflow";
          for (; within != 0; within &= within - 1) {
            int l = std::countr_zero(within);
            if (squared[l] < squared[nearest]) std::swap(l, nearest);
            const uint32_t child = node.children[l];
            stack[size++] = {child, squared[l]};
            if (child & kLeafBit) {
              Prefetch(&blocks[child & ~kLeafBit]);
            } else {
              Prefetch(&nodes[child]);
            }
          }
        }
        current = {node.children[nearest], squared[nearest]};
        continue;
      }
    }
    // The nearest waiting node still within the limit.
    if (!pop()) break;
  }
  Flush(query, &candidates, &best, &limit);
  if (best.slot == kNoSlot || best.squared > radius_squared) return std::nullopt;
  return ResultOf(best);
}

ClosestPoint ClosestPointTree::Impl::ResultOf(const Best& best) const {
  const auto [m, f] = Triangle(exact[best.slot].triangle);
  ClosestPoint result;
  result.point = best.point;
  result.distance = std::sqrt(best.squared);
  result.id = m->id;
  result.primitive = f;
  switch (best.feature) {
    case Feature::kFace:
      result.pseudo_normal = UnitOrZero(exact[best.slot].AreaNormal());
      break;
    case Feature::kEdge01:
      result.pseudo_normal = m->EdgeNormal(3 * f + 0);
      break;
    case Feature::kEdge12:
      result.pseudo_normal = m->EdgeNormal(3 * f + 1);
      break;
    case Feature::kEdge20:
      result.pseudo_normal = m->EdgeNormal(3 * f + 2);
      break;
    case Feature::kVertex0:
      result.pseudo_normal = m->VertexNormal(m->mesh.faces(0, f));
      break;
    case Feature::kVertex1:
      result.pseudo_normal = m->VertexNormal(m->mesh.faces(1, f));
      break;
    case Feature::kVertex2:
      result.pseudo_normal = m->VertexNormal(m->mesh.faces(2, f));
      break;
  }
  return result;
}

ClosestPointTree::ClosestPointTree() : impl_(std::make_unique<Impl>()) {}
ClosestPointTree::~ClosestPointTree() = default;

void ClosestPointTree::AddMesh(const TriangleMesh& mesh, int id) {
  mesh.Check();
  MeshData data;
  data.mesh = mesh;
  data.id = id;
  impl_->meshes.push_back(std::move(data));
  impl_->first_triangle.push_back(impl_->first_triangle.back() + mesh.NumFaces());
  impl_->built = false;
}

int ClosestPointTree::NumTriangles() const { return impl_->first_triangle.back(); }

void ClosestPointTree::Build() {
  Impl& impl = *impl_;
  impl.nodes.clear();
  impl.blocks.clear();
  impl.exact.clear();
  impl.root = kNoChild;
  const int num_triangles = NumTriangles();
  Eigen::Matrix3Xd centroids(3, num_triangles);
  Eigen::AlignedBox3d bounds;
  // The incidences (for the pseudo-normals of answers) do not depend on the
  // hierarchy: tasks, which another thread of an enclosing parallel region
  // may take while this one builds (SampleSdf builds beside its draws);
  // outside a parallel region they run at once.
  for (MeshData& m : impl.meshes) {
    MeshData* data = &m;
#pragma omp task firstprivate(data)
    ComputeIncidences(data);
  }
  for (size_t mesh_index = 0; mesh_index < impl.meshes.size(); ++mesh_index) {
    const MeshData& m = impl.meshes[mesh_index];
    if (!m.mesh.Empty()) bounds.extend(m.mesh.Bounds());
    const int first = impl.first_triangle[mesh_index];
#pragma omp parallel for schedule(static)
    for (int f = 0; f < m.mesh.NumFaces(); ++f) {
      centroids.col(first + f) = (m.mesh.vertices.col(m.mesh.faces(0, f)) + m.mesh.vertices.col(m.mesh.faces(1, f)) +
                                  m.mesh.vertices.col(m.mesh.faces(2, f))) /
                                 3.0;
    }
  }
  if (num_triangles > 0) impl.BuildHierarchy(centroids, bounds);
#pragma omp taskwait
  impl.built = true;
}

void ClosestPointTree::Impl::BuildHierarchy(const Eigen::Matrix3Xd& centroids, const Eigen::AlignedBox3d& bounds) {
  const size_t num_triangles = static_cast<size_t>(centroids.cols());
  margin = kExactAbsoluteMargin * bounds.sizes().maxCoeff();
  center = bounds.center();
  const std::vector<std::pair<uint32_t, uint32_t>> sorted = MortonOrder(centroids, bounds);
  nodes.reserve(num_triangles / 12 + 16);  // ~1 / 18 measured
  blocks.reserve(num_triangles / 5 + 16);  // ~1 / 6.3 measured
  exact.reserve(kLeafSize * blocks.capacity());
  root = BuildRange(sorted, 0, sorted.size()).index;
}

std::optional<ClosestPoint> ClosestPointTree::Closest(const Eigen::Vector3d& query, double max_distance) const {
  if (std::isfinite(max_distance)) {
    // A bound that is too small only costs a second, unbounded search.
    if (auto found = impl_->Search(query, max_distance * (1.0 + 1e-9) + 1e-300)) return found;
  }
  return impl_->Search(query, std::numeric_limits<double>::infinity());
}

std::optional<ClosestPoint> ClosestPointTree::ClosestWithin(const Eigen::Vector3d& query, double radius) const {
  return impl_->Search(query, radius);
}

Eigen::VectorXd ClosestPointTree::SignedDistances(const Eigen::Matrix3Xd& queries,
                                                  const Eigen::VectorXd& max_distances) const {
  CHECK(max_distances.size() == 0 || max_distances.size() == queries.cols())
      << "SignedDistances: " << max_distances.size() << " bounds for " << queries.cols() << " queries";
  CHECK(impl_->built) << "ClosestPointTree::Build() must be called before queries";
  const Eigen::Index n = queries.cols();
  Eigen::VectorXd distances(n);
  if (n == 0) return distances;
  if (impl_->root == kNoChild) return distances.setConstant(std::numeric_limits<double>::quiet_NaN());
  // Space-filling-curve order: neighbouring queries visit the same nodes.
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < n; ++i) box.extend(queries.col(i));
  const std::vector<std::pair<uint32_t, uint32_t>> order = MortonOrder(queries, box);
  // The queries and bounds gathered into that order, and the answers
  // scattered back, in loops of their own: read in place, each query's
  // first loads missed the cache on the search's critical path (measured:
  // the searches 9-10 % slower).
  Eigen::Matrix3Xd sorted(3, n);
  Eigen::VectorXd sorted_bounds(n), sorted_distances(n);
#pragma omp parallel for schedule(static)
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index i = order[k].second;
    sorted.col(k) = queries.col(i);
    sorted_bounds(k) = max_distances.size() ? max_distances(i) : std::numeric_limits<double>::infinity();
  }
  // Runs of consecutive queries, each run on one thread: the previous
  // query's closest point, a point of the surface, bounds the next one's
  // distance (a tight bound, the queries being neighbours).
  constexpr Eigen::Index kRun = 256;
#pragma omp parallel for schedule(dynamic, 1)
  for (Eigen::Index run = 0; run < (n + kRun - 1) / kRun; ++run) {
    Eigen::Vector3d previous = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    for (Eigen::Index k = run * kRun; k < std::min(n, (run + 1) * kRun); ++k) {
      const Eigen::Vector3d query = sorted.col(k);
      double bound = sorted_bounds(k);
      if (k > run * kRun) bound = std::min(bound, (query - previous).norm());
      const std::optional<ClosestPoint> closest = Closest(query, bound);
      CHECK(closest) << "SignedDistances: no closest point in a non-empty tree";
      const bool inside = (query - closest->point).dot(closest->pseudo_normal) < 0.0;
      sorted_distances(k) = inside ? -closest->distance : closest->distance;
      previous = closest->point;
    }
  }
#pragma omp parallel for schedule(static)
  for (Eigen::Index k = 0; k < n; ++k) distances(order[k].second) = sorted_distances(k);
  return distances;
}

}  // namespace gcasp
