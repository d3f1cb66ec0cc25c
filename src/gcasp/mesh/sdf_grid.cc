#include "gcasp/mesh/sdf_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace gcasp {

void SdfGridOptions::Check() const {
  if (resolution < 8) throw std::invalid_argument("SdfGridOptions.resolution must be >= 8");
  if (coarse_factor < 1 || (coarse_factor & (coarse_factor - 1)) != 0) {
    throw std::invalid_argument("SdfGridOptions.coarse_factor must be a power of two >= 1");
  }
  if (!(band_scale >= 1.0)) throw std::invalid_argument("SdfGridOptions.band_scale must be >= 1");
  if (!(trusted_distance > 0)) throw std::invalid_argument("SdfGridOptions.trusted_distance must be > 0");
  if (margin < 1) throw std::invalid_argument("SdfGridOptions.margin must be >= 1");
  if (refinement != SdfGridRefinement::kLevels && finest_band_scale != -1.0) {
    throw std::invalid_argument("SdfGridOptions.finest_band_scale applies to refinement kLevels only");
  }
}

namespace {

// Evaluates `sdf` at the grid points `indices` (one batch) into the grid,
// marking them in `evaluated` (if given).
void EvaluateAt(const BatchSdf& sdf, const std::vector<size_t>& indices, std::vector<char>* evaluated,
                SdfGridResult* result) {
  if (indices.empty()) return;
  ScalarGrid& grid = result->grid;
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(indices.size()));
  for (size_t q = 0; q < indices.size(); ++q) {
    const Eigen::Vector3i c = grid.Coordinates(indices[q]);
    points.col(static_cast<Eigen::Index>(q)) = grid.Point(c.x(), c.y(), c.z());
  }
  Eigen::VectorXd values(points.cols());
  sdf(points, &values);
  result->num_evaluations += points.cols();
  for (size_t q = 0; q < indices.size(); ++q) {
    grid.values[indices[q]] = static_cast<float>(values(static_cast<Eigen::Index>(q)));
    if (evaluated) (*evaluated)[indices[q]] = 1;
  }
}

// An edge of the finest grid from `from` one step along `axis`.
struct HalfEdge {
  Eigen::Vector3i from;
  int axis;
};

bool Positive(const ScalarGrid& grid, const Eigen::Vector3i& p) { return grid.at(p.x(), p.y(), p.z()) > 0; }

// The edges of the 2-cells `cells` (lowest corners) whose ends change sign;
// their midpoints not evaluated yet go to `ask` (marked in `queued`).
std::vector<HalfEdge> SignChangingEdges(const ScalarGrid& grid, const std::vector<Eigen::Vector3i>& cells,
                                        const std::vector<char>& evaluated, std::vector<char>* queued,
                                        std::vector<size_t>* ask) {
  std::vector<HalfEdge> edges;
  for (const Eigen::Vector3i& c : cells) {
    for (int axis = 0; axis < 3; ++axis) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      for (int e = 0; e < 4; ++e) {
        Eigen::Vector3i from = c;
        from(a1) += 2 * (e & 1);
        from(a2) += 2 * (e >> 1);
        Eigen::Vector3i to = from, mid = from;
        to(axis) += 2;
        mid(axis) += 1;
        if (Positive(grid, from) == Positive(grid, to)) continue;
        const size_t m = grid.Index(mid.x(), mid.y(), mid.z());
        if (!evaluated[m] && !(*queued)[m]) (*queued)[m] = 1, ask->push_back(m);
        edges.push_back({from, axis});
      }
    }
  }
  return edges;
}

// Calls push(next) for each fine cell beside `cell` across a face whose four
// corners do not all have one sign.
template <typename Push>
void AcrossSignChanges(const ScalarGrid& grid, const Eigen::Vector3i& cell, Push push) {
  bool sign[8];
  for (int corner = 0; corner < 8; ++corner) {
    sign[corner] = grid.at(cell.x() + (corner & 1), cell.y() + ((corner >> 1) & 1), cell.z() + ((corner >> 2) & 1)) > 0;
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      // The face normal to `axis` at `side`: its four corners.
      bool any_positive = false, any_negative = false;
      for (int corner = 0; corner < 8; ++corner) {
        if (((corner >> axis) & 1) != side) continue;
        (sign[corner] ? any_positive : any_negative) = true;
      }
      if (!(any_positive && any_negative)) continue;
      Eigen::Vector3i next = cell;
      next(axis) += side ? 1 : -1;
      push(next);
    }
  }
}

// The last level by surface continuation (SdfGridRefinement::kLevelsTrackingSurface):
// `cells` are the lowest corners of the 2-cells with a sign change;
// `evaluated` marks the points holding a true value (updated).
void TrackSurfaceAtFinestLevel(const BatchSdf& sdf, const std::vector<Eigen::Vector3i>& cells,
                               std::vector<char>* evaluated, SdfGridResult* result) {
  ScalarGrid& grid = result->grid;
  const Eigen::Vector3i size = grid.size;
  auto evaluate = [&](const std::vector<size_t>& indices) { EvaluateAt(sdf, indices, evaluated, result); };
  const size_t total = evaluated->size();
  std::vector<char> queued(total, 0);  // points asked for this round
  // Seeds: the midpoints of the 2-cells' edges whose ends change sign, then
  // the fine cells around the half-edge that does.
  std::vector<size_t> ask;
  const std::vector<HalfEdge> edges = SignChangingEdges(grid, cells, *evaluated, &queued, &ask);
  evaluate(ask);
  std::vector<char> visited(total, 0);  // fine cells by their lowest corner
  std::vector<Eigen::Vector3i> wave;
  auto push_cell = [&](const Eigen::Vector3i& cell) {
    if ((cell.array() < 0).any() || (cell.array() + 1 >= size.array()).any()) return;
    const size_t id = grid.Index(cell.x(), cell.y(), cell.z());
    if (visited[id]) return;
    visited[id] = 1;
    wave.push_back(cell);
  };
  for (const HalfEdge& e : edges) {
    Eigen::Vector3i mid = e.from;
    mid(e.axis) += 1;
    const Eigen::Vector3i start = Positive(grid, mid) != Positive(grid, e.from) ? e.from : mid;
    const int a1 = (e.axis + 1) % 3, a2 = (e.axis + 2) % 3;
    for (int d = 0; d < 4; ++d) {
      Eigen::Vector3i cell = start;
      cell(a1) -= d & 1;
      cell(a2) -= d >> 1;
      push_cell(cell);
    }
  }
  // Waves: evaluate the cells' missing corners at once, then go on across
  // every face with a sign change.
  while (!wave.empty()) {
    ask.clear();
    for (const Eigen::Vector3i& cell : wave) {
      for (int corner = 0; corner < 8; ++corner) {
        const size_t idx =
            grid.Index(cell.x() + (corner & 1), cell.y() + ((corner >> 1) & 1), cell.z() + ((corner >> 2) & 1));
        if (!(*evaluated)[idx] && !queued[idx]) queued[idx] = 1, ask.push_back(idx);
      }
    }
    evaluate(ask);
    std::vector<Eigen::Vector3i> current;
    current.swap(wave);
    for (const Eigen::Vector3i& cell : current) AcrossSignChanges(grid, cell, push_cell);
  }
}

// What the levels done so far know about the surface around each point, in
// units of the SDF's values: a radius free of it (|SDF| for an evaluated
// point, what is left of a neighbour's for a point decided from it) and
// the part of that radius resting on trusted distances only. A ball of
// radius D / L holds no surface (L: the level's band scale); negative: none.
struct Clearance {
  std::vector<float> free, trusted;

  // An evaluated point's, from its value in `grid`.
  void Record(const ScalarGrid& grid, size_t p, double trusted_distance) {
    const double v = std::abs(static_cast<double>(grid.values[p]));
    free[p] = static_cast<float>(v);
    trusted[p] = static_cast<float>(std::min(v, trusted_distance));
  }
};

// One level (step s, cells of 2s) decided point by point: a new point (an
// odd multiple of s on m axes) whose distance d to a known neighbour fits
// in that neighbour's clearance (D >= L d) has the neighbour's sign, as no
// surface lies between them; every other new point is evaluated. The
// neighbours: the 2^m corners of its cell (d = s sqrt(m)) and, for m > 1,
// the points with one odd axis fewer (d = s), decided in the pass before.
// Beyond the trusted distance the guard must agree, asked once per cell of
// the level.
void RefineLevelPointwise(const BatchSdf& sdf, const SdfGridOptions& options, int step, double scale,
                          std::vector<char>* evaluated, Clearance* clearance, SdfGridResult* result) {
  // At the last level a value that is not evaluated must also keep the
  // surface off the point's edges (marching cubes interpolates on those
  // that it crosses): the ball must reach one grid step further, and the
  // guard's box too.
  const bool last = step == 1;
  const float reach = last ? static_cast<float>(scale * result->grid.spacing) : 0.0f;
  ScalarGrid& grid = result->grid;
  const Eigen::Vector3i size = grid.size;
  const int cell = 2 * step;
  const Eigen::Vector3i cells = (size.array() - 1) / cell;
  std::vector<signed char> guard(static_cast<size_t>(cells.prod()), -1);  // -1: not asked yet
  auto guard_refuses = [&](int i, int j, int k) {
    if (!options.must_refine) return false;
    const int ci = std::min(i / cell, cells.x() - 1), cj = std::min(j / cell, cells.y() - 1),
              ck = std::min(k / cell, cells.z() - 1);
    signed char& answer = guard[ci + cells.x() * (cj + cells.y() * static_cast<size_t>(ck))];
    if (answer < 0) {
      const Eigen::Vector3d grow = Eigen::Vector3d::Constant(last ? grid.spacing : 0.0);
      answer = options.must_refine(
          Eigen::AlignedBox3d(grid.Point(ci * cell, cj * cell, ck * cell) - grow,
                              grid.Point((ci + 1) * cell, (cj + 1) * cell, (ck + 1) * cell) + grow));
    }
    return answer != 0;
  };
  std::vector<float>& free = clearance->free;
  std::vector<float>& trusted = clearance->trusted;
  auto evaluate = [&](const std::vector<size_t>& points) {
    EvaluateAt(sdf, points, evaluated, result);
    for (size_t p : points) clearance->Record(grid, p, options.trusted_distance);
  };
  std::vector<size_t> ask;
  if (last) {
    // The points of the levels before that were decided, not evaluated,
    // with too little clearance left for their edges.
    for (size_t p = 0; p < evaluated->size(); ++p) {
      if ((*evaluated)[p] || free[p] < 0) continue;  // evaluated, or not a point of those levels
      const Eigen::Vector3i c = grid.Coordinates(p);
      if (free[p] < reach || (trusted[p] < reach && guard_refuses(c.x(), c.y(), c.z()))) ask.push_back(p);
    }
    evaluate(ask);
  }
  for (int odd = 1; odd <= 3; ++odd) {
    ask.clear();
    const float to_corner = static_cast<float>(scale * step * std::sqrt(static_cast<double>(odd)) * grid.spacing);
    const float to_side = static_cast<float>(scale * step * grid.spacing);
    // The points with `odd` odd coordinates (in steps): per pattern of odd
    // axes, every other point along each axis from 0 or one step.
    for (int pattern = 1; pattern < 8; ++pattern) {
      const int odd_axes[3] = {pattern & 1, (pattern >> 1) & 1, (pattern >> 2) & 1};
      if (odd_axes[0] + odd_axes[1] + odd_axes[2] != odd) continue;
      for (int k = odd_axes[2] * step; k < size.z(); k += cell)
        for (int j = odd_axes[1] * step; j < size.y(); j += cell)
          for (int i = odd_axes[0] * step; i < size.x(); i += cell) {
            const size_t p = grid.Index(i, j, k);
            float best_free = -1.0f, best_trusted = -1.0f;
            size_t source = p;
            bool asked_guard = false, refused = false;
            auto consider = [&](size_t q, float distance) {
              const float need = distance + reach;
              if (free[q] < need) return;
              if (trusted[q] < need) {
                if (!asked_guard) refused = guard_refuses(i, j, k), asked_guard = true;
                if (refused) return;
              }
              if (free[q] - distance > best_free) {
                best_free = free[q] - distance, best_trusted = trusted[q] - distance, source = q;
              }
            };
            for (int corner = 0; corner < (1 << odd); ++corner) {
              int offset[3] = {0, 0, 0}, bit = 0;
              for (int a = 0; a < 3; ++a) {
                if (odd_axes[a]) offset[a] = ((corner >> bit++) & 1) ? step : -step;
              }
              consider(grid.Index(i + offset[0], j + offset[1], k + offset[2]), to_corner);
            }
            if (odd > 1) {
              for (int a = 0; a < 3; ++a) {
                if (!odd_axes[a]) continue;
                for (int side : {-step, step}) {
                  consider(grid.Index(i + (a == 0) * side, j + (a == 1) * side, k + (a == 2) * side), to_side);
                }
              }
            }
            if (source == p) {
              ask.push_back(p);
            } else {
              grid.values[p] = grid.values[source];
              free[p] = best_free;
              trusted[p] = best_trusted;
            }
          }
    }
    evaluate(ask);
  }
}

void RefineHierarchically(const BatchSdf& sdf, const SdfGridOptions& options, SdfGridResult* result) {
  ScalarGrid& grid = result->grid;
  const Eigen::Vector3i size = grid.size;
  const size_t total = static_cast<size_t>(size.x()) * size.y() * size.z();
  // Points holding a true value: the coarse grid's, then each level's.
  std::vector<char> evaluated(total, 0);
  Clearance clearance{std::vector<float>(total, -1.0f), std::vector<float>(total, -1.0f)};
  for (int k = 0; k < size.z(); k += options.coarse_factor)
    for (int j = 0; j < size.y(); j += options.coarse_factor)
      for (int i = 0; i < size.x(); i += options.coarse_factor) {
        const size_t p = grid.Index(i, j, k);
        evaluated[p] = 1;
        clearance.Record(grid, p, options.trusted_distance);
      }
  for (int step = options.coarse_factor / 2; step >= 1; step /= 2) {
    const int cell = 2 * step;
    const bool track = options.refinement == SdfGridRefinement::kLevelsTrackingSurface;
    const double finest = track ? 0.0 : options.finest_band_scale;
    const double scale = (step == 1 && finest >= 0) ? finest : options.band_scale;
    if (scale > 0) {
      RefineLevelPointwise(sdf, options, step, scale, &evaluated, &clearance, result);
      continue;
    }
    // The last level with band scale 0: the cells whose corners change
    // sign, every new point of them or (tracking) the surface followed
    // from them.
    std::vector<Eigen::Vector3i> sign_cells;
    std::vector<char> evaluate(track ? 0 : total, 0);  // the points to evaluate, without tracking
    for (int k = 0; k + cell < size.z(); k += cell)
      for (int j = 0; j + cell < size.y(); j += cell)
        for (int i = 0; i + cell < size.x(); i += cell) {
          bool positive = false, negative = false;
          for (int corner = 0; corner < 8; ++corner) {
            const float v =
                grid.at(i + cell * (corner & 1), j + cell * ((corner >> 1) & 1), k + cell * ((corner >> 2) & 1));
            positive |= v > 0;
            negative |= v <= 0;
          }
          if (!(positive && negative)) continue;
          if (track) {
            sign_cells.emplace_back(i, j, k);
            continue;
          }
          for (int dk = 0; dk <= cell; dk += step)
            for (int dj = 0; dj <= cell; dj += step)
              for (int di = 0; di <= cell; di += step) {
                // Only points new at this level (an odd multiple of step on some axis).
                if (((i + di) | (j + dj) | (k + dk)) % cell == 0) continue;
                evaluate[grid.Index(i + di, j + dj, k + dk)] = 1;
              }
        }
    if (track) {
      TrackSurfaceAtFinestLevel(sdf, sign_cells, &evaluated, result);
    } else {
      std::vector<size_t> indices;
      for (size_t idx = 0; idx < total; ++idx) {
        if (evaluate[idx]) indices.push_back(idx);
      }
      EvaluateAt(sdf, indices, &evaluated, result);
    }
    // Fine points not evaluated lie in 2-cells of one sign: they take the
    // value of their 2-cell's lowest corner.
    size_t idx = 0;
    for (int k = 0; k < size.z(); ++k)
      for (int j = 0; j < size.y(); ++j)
        for (int i = 0; i < size.x(); ++i, ++idx) {
          if (evaluated[idx] || ((i | j | k) & 1) == 0) continue;
          grid.values[idx] = grid.at(i & ~1, j & ~1, k & ~1);
        }
  }
}

}  // namespace

double SdfGridSpacing(const Eigen::AlignedBox3d& bounds, const SdfGridOptions& options) {
  return bounds.sizes().maxCoeff() / (options.resolution - 1);
}

SdfGridResult SampleSdfGrid(const BatchSdf& sdf, const Eigen::AlignedBox3d& bounds, const SdfGridOptions& options) {
  options.Check();
  if (bounds.isEmpty()) throw std::invalid_argument("SampleSdfGrid: empty bounds");
  const int c = options.coarse_factor;
  const double spacing = SdfGridSpacing(bounds, options);
  // Fine grid size: a multiple of the coarse factor plus one, covering the
  // bounds and the margin on each side.
  Eigen::Vector3i size;
  Eigen::Vector3d origin;
  for (int a = 0; a < 3; ++a) {
    const int needed = static_cast<int>(std::ceil(bounds.sizes()(a) / spacing)) + 2 * options.margin;
    const int cells = ((needed + c - 1) / c) * c;
    size(a) = cells + 1;
    origin(a) = bounds.center()(a) - 0.5 * cells * spacing;
  }
  SdfGridResult result;
  result.grid = ScalarGrid(size, origin, spacing);
  ScalarGrid& grid = result.grid;

  // Coarse grid.
  const Eigen::Vector3i coarse_size = (size.array() - 1) / c + 1;
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(coarse_size.prod()));
  Eigen::Index n = 0;
  for (int k = 0; k < coarse_size.z(); ++k)
    for (int j = 0; j < coarse_size.y(); ++j)
      for (int i = 0; i < coarse_size.x(); ++i) points.col(n++) = grid.Point(i * c, j * c, k * c);
  Eigen::VectorXd coarse_values(points.cols());
  sdf(points, &coarse_values);
  result.num_evaluations += points.cols();
  auto coarse = [&](int i, int j, int k) {
    return coarse_values(i + coarse_size.x() * (j + coarse_size.y() * static_cast<Eigen::Index>(k)));
  };
  if (options.refinement != SdfGridRefinement::kBand && c > 1) {
    // The levels fill in every other point.
    for (int k = 0; k < coarse_size.z(); ++k)
      for (int j = 0; j < coarse_size.y(); ++j)
        for (int i = 0; i < coarse_size.x(); ++i) grid.at(i * c, j * c, k * c) = static_cast<float>(coarse(i, j, k));
    RefineHierarchically(sdf, options, &result);
    return result;
  }
  // Fill every fine point from the coarse grid (nearest coarse point's value).
  for (int k = 0; k < size.z(); ++k)
    for (int j = 0; j < size.y(); ++j)
      for (int i = 0; i < size.x(); ++i) {
        grid.at(i, j, k) =
            static_cast<float>(coarse((i + c / 2) / c < coarse_size.x() ? (i + c / 2) / c : coarse_size.x() - 1,
                                      (j + c / 2) / c < coarse_size.y() ? (j + c / 2) / c : coarse_size.y() - 1,
                                      (k + c / 2) / c < coarse_size.z() ? (k + c / 2) / c : coarse_size.z() - 1));
      }
  if (c == 1) return result;

  // Refine coarse cells near the surface: a surface point inside a cell is
  // within half the cell's diagonal of some corner, so a cell none of whose
  // corners is within band_scale * half-diagonal holds no surface.
  const double band = options.band_scale * 0.5 * std::sqrt(3.0) * c * spacing;
  std::vector<char> refine(static_cast<size_t>(size.x()) * size.y() * size.z(), 0);
  for (int k = 0; k + 1 < coarse_size.z(); ++k)
    for (int j = 0; j + 1 < coarse_size.y(); ++j)
      for (int i = 0; i + 1 < coarse_size.x(); ++i) {
        bool near = false;
        for (int corner = 0; corner < 8 && !near; ++corner) {
          near = std::abs(coarse(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1))) < band;
        }
        if (!near) continue;
        for (int dk = 0; dk <= c; ++dk)
          for (int dj = 0; dj <= c; ++dj)
            for (int di = 0; di <= c; ++di) {
              refine[grid.Index(i * c + di, j * c + dj, k * c + dk)] = 1;
            }
      }
  std::vector<size_t> indices;
  for (size_t idx = 0; idx < refine.size(); ++idx) {
    if (refine[idx]) indices.push_back(idx);
  }
  EvaluateAt(sdf, indices, nullptr, &result);
  return result;
}

}  // namespace gcasp
