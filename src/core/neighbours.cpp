#include "mpsk/core/neighbours.hpp"

#include "mpsk/core/errors.hpp"
#include "mpsk/core/row_lanes.hpp"

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mpsk {

template <int Dim>
NeighbourSearch<Dim>::NeighbourSearch(const Box<Dim>& domain, double cutoff,
                                      const Periodic<Dim>& periodic)
    : _domain(domain), _cutoff(cutoff), _periodic(periodic), _binning(periodic) {
  // On a GPU, cells of half the cutoff and a 5-cell stencil: fewer candidates than cutoff cells
  // and 3 (one H100: the 4.8e6-particle tank's step 0.87x, 2026-12-24); on two CPU cores the
  // longer stencil loop cost more than the tests saved (coarse drop 1.04x). Periodic axes keep
  // whole cutoff cells (their wrap assumes the 3-cell stencil).
  constexpr bool gpu =
      !Kokkos::SpaceAccessibility<ExecSpace::memory_space, Kokkos::HostSpace>::accessible;
  _reach = gpu && !periodic.any() ? 2 : 1;
  const double cell = cutoff / _reach;
  long total = 1;
  for (int d = 0; d < Dim; ++d) {
    const double extent = domain.hi[d] - domain.lo[d];
    if (!(extent > 0.0))
      throw std::invalid_argument("neighbour search: empty domain");
    if (periodic.length[d] > 0.0) {
      // Whole cells no smaller than the cutoff: the 3-cell stencil then sees every image.
      _cells_per_axis[d] = static_cast<int>(std::floor(extent / cutoff));
      if (_cells_per_axis[d] < 3)
        throw std::invalid_argument("neighbour search: a periodic axis must be at least 3 "
                                    "neighbour radii long");
      _inv_cell[d] = _cells_per_axis[d] / extent;
    } else {
      _cells_per_axis[d] = std::max(1, static_cast<int>(std::ceil(extent / cell)));
      _inv_cell[d] = 1.0 / cell;
    }
    total *= _cells_per_axis[d];
    _first_cell[d] = 0;
  }
  if (total > (1L << 30))
    throw std::invalid_argument("neighbour search: domain has too many cells");
  _total_cells = static_cast<int>(total);
  _cell_start = Indices("mpsk::Neighbours::cell_start", _total_cells + 1);
  _cell_fill = Indices("mpsk::Neighbours::cell_fill", _total_cells);
  _list.offsets = Indices("mpsk::Neighbours::offsets", 1);
}

template <int Dim> void NeighbourSearch<Dim>::binOnly(int axis, double lo, double hi) {
  const bool periodic = _periodic.length[axis] > 0.0;
  const bool all = lo <= _domain.lo[axis] && hi >= _domain.hi[axis];
  if (periodic && !all && !(lo > _domain.lo[axis] && hi < _domain.hi[axis]))
    throw std::invalid_argument("neighbour search: a periodic axis is binned whole or narrowed "
                                "clear of its faces");
  // Whole cells of the domain's grid, so that a particle falls in the cell it would there.
  const double extent = _domain.hi[axis] - _domain.lo[axis];
  const int whole = periodic ? static_cast<int>(std::lround(extent * _inv_cell[axis]))
                             : std::max(1, static_cast<int>(std::ceil(extent * _inv_cell[axis])));
  // Narrowed, nothing in the stretch is a periodic image of anything else: no wrapping.
  _binning.length[axis] = all ? _periodic.length[axis] : 0.0;
  const double from = (std::max(lo, _domain.lo[axis]) - _domain.lo[axis]) * _inv_cell[axis];
  const double to = (std::min(hi, _domain.hi[axis]) - _domain.lo[axis]) * _inv_cell[axis];
  _first_cell[axis] = std::clamp(static_cast<int>(std::floor(from)), 0, whole - 1);
  const int last = std::clamp(static_cast<int>(std::ceil(to)), _first_cell[axis] + 1, whole);
  _cells_per_axis[axis] = last - _first_cell[axis];
  long total = 1;
  for (int d = 0; d < Dim; ++d)
    total *= _cells_per_axis[d];
  _total_cells = static_cast<int>(total);
  if (static_cast<int>(_cell_fill.extent(0)) < _total_cells) {
    _cell_start = Indices("mpsk::Neighbours::cell_start", _total_cells + 1);
    _cell_fill = Indices("mpsk::Neighbours::cell_fill", _total_cells);
  }
}

namespace detail {

template <int Dim> struct CellGrid {
  Vec<Dim> lo;
  Kokkos::Array<double, Dim> inv_cell;
  Kokkos::Array<int, Dim> n;
  Kokkos::Array<int, Dim> first; // the domain's cell that is this grid's first
  Periodic<Dim> periodic;
  int reach; // cells a stencil reaches each way: the cutoff over the cell size

  // The domain grid's cell less `first`, clamped: beyond a narrowed grid's faces only its
  // outermost cells (binOnly).
  KOKKOS_INLINE_FUNCTION int coord(double x, int d) const {
    const int c = static_cast<int>(math::floor((x - lo[d]) * inv_cell[d])) - first[d];
    return c < 0 ? 0 : (c >= n[d] ? n[d] - 1 : c);
  }
  KOKKOS_INLINE_FUNCTION int linear(const int* c) const {
    int idx = 0;
    for (int d = Dim - 1; d >= 0; --d)
      idx = idx * n[d] + c[d];
    return idx;
  }
  // Calls f(j) for every particle j in the (2 reach + 1)^Dim cells around cell coordinates c
  // that can hold one within the cutoff of xi: a cell whose nearest face is a cutoff or more from
  // xi is skipped (its particles would all fail the distance test, so the lists are the same).
  // Outermost cells also hold clamped particles, all beyond their face.
  template <class F>
  KOKKOS_INLINE_FUNCTION void forEachNearby(const int* c, const double* xi, double cut2,
                                            const Indices& start, const Indices& members,
                                            F&& f) const {
    const int width = 2 * reach + 1;
    int stencil = 1;
    for (int d = 0; d < Dim; ++d)
      stencil *= width;
    double below[Dim], above[Dim]; // xi's distance to its own cell's lower and upper faces
    for (int d = 0; d < Dim; ++d) {
      const double face = lo[d] + (c[d] + first[d]) / inv_cell[d];
      below[d] = math::max(0.0, xi[d] - face);
      above[d] = math::max(0.0, face + 1.0 / inv_cell[d] - xi[d]);
    }
    for (int s = 0; s < stencil; ++s) {
      int nb[Dim];
      int rest = s;
      bool inside = true;
      double gap2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const int o = rest % width - reach;
        rest /= width;
        nb[d] = c[d] + o;
        const double h = 1.0 / inv_cell[d];
        const double g = o < 0 ? below[d] + (-o - 1) * h : o > 0 ? above[d] + (o - 1) * h : 0.0;
        gap2 += g * g;
        if (periodic.length[d] > 0.0)
          nb[d] = (nb[d] + n[d]) % n[d];
        inside = inside && nb[d] >= 0 && nb[d] < n[d];
      }
      if (!inside || gap2 > cut2 * (1.0 + 1e-12))
        continue;
      const int cell = linear(nb);
      for (int k = start(cell); k < start(cell + 1); ++k)
        f(members(k));
    }
  }
};

// The pair count as the lists hold it: 32-bit offsets, which the pressure matrix's (at most the
// pairs and a diagonal a row) share.
int checkedPairs(long pairs, int particles) {
  const long most = std::numeric_limits<int>::max() - long(particles);
  if (pairs > most)
    throw RunError(ExitInternal, "neighbour search: " + std::to_string(particles) +
                                     " particles have at least " + std::to_string(pairs) +
                                     " neighbour pairs, more than the " + std::to_string(most) +
                                     " that the 32-bit offsets of the lists and the pressure "
                                     "matrix hold: use fewer particles "
                                     "(about 1.8e7 in 3D at a 3.1 l0 radius)");
  return static_cast<int>(pairs);
}

// The counts in offsets(first .. last - 1) become the rows' starts after the `before` pairs
// already listed; returns the pairs listed through row last - 1.
int scanRowStarts(const Indices& offsets, int first, int last, int before, int particles) {
  long added = 0;
  Kokkos::parallel_scan(
      "mpsk::Neighbours::pairOffsets", Kokkos::RangePolicy<ExecSpace>(first, last + 1),
      KOKKOS_LAMBDA(int i, long& sum, bool final) {
        const int count = i < last ? offsets(i) : 0;
        if (final)
          offsets(i) = static_cast<int>(before + sum);
        sum += count;
      },
      added);
  return checkedPairs(before + added, particles);
}

} // namespace detail

// Room for `pairs` neighbour indices, keeping the first `kept`; a list that must grow takes the
// pairs so far times `projection` (the particles over those listed) and an eighth more.
template <int Dim>
void NeighbourSearch<Dim>::reserveIndices(int pairs, int kept, double projection) {
  if (static_cast<int>(_list.indices.extent(0)) >= pairs)
    return;
  const double wanted = std::max(double(pairs), pairs * projection) * 1.125;
  Indices grown(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Neighbours::indices"),
                static_cast<int>(std::min(wanted, double(std::numeric_limits<int>::max()))));
  if (kept > 0)
    Kokkos::deep_copy(Kokkos::subview(grown, Kokkos::make_pair(0, kept)),
                      Kokkos::subview(_list.indices, Kokkos::make_pair(0, kept)));
  _list.indices = grown;
}

template <int Dim> int NeighbourSearch<Dim>::build(const Vectors<Dim>& x, int n) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  detail::CellGrid<Dim> grid{_domain.lo, _inv_cell, _cells_per_axis, _first_cell, _binning, _reach};
  const Box<Dim> dom = _domain;

  if (static_cast<int>(_cell_of.extent(0)) < n) {
    _cell_of =
        Indices(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Neighbours::cell_of"), n);
    _cell_particles = Indices(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Neighbours::cell_particles"), n);
    _list.offsets = Indices("mpsk::Neighbours::offsets", n + 1);
  }
  auto cell_of = _cell_of;
  auto cell_start = _cell_start;
  auto cell_fill = _cell_fill;
  auto members = _cell_particles;
  const int ncells = _total_cells;

  // Cell of every particle; the first particle outside the domain wins (never clamped).
  int outside = n;
  Kokkos::parallel_reduce(
      "mpsk::Neighbours::cellIndex", Policy(0, n),
      KOKKOS_LAMBDA(int i, int& first) {
        int c[Dim];
        bool ok = true;
        for (int d = 0; d < Dim; ++d) {
          const double xi = x(i, d);
          ok = ok && xi >= dom.lo[d] && xi < dom.hi[d]; // also false for NaN
          c[d] = ok ? grid.coord(xi, d) : 0;
          if (c[d] >= grid.n[d])
            c[d] = grid.n[d] - 1; // x just below hi after rounding
        }
        cell_of(i) = grid.linear(c);
        if (!ok && i < first)
          first = i;
      },
      Kokkos::Min<int>(outside));
  if (outside < n)
    return outside;

  // Counting sort: count per cell, exclusive scan to offsets, fill.
  Kokkos::deep_copy(cell_fill, 0);
  Kokkos::parallel_for(
      "mpsk::Neighbours::countPerCell", Policy(0, n),
      KOKKOS_LAMBDA(int i) { Kokkos::atomic_add(&cell_fill(cell_of(i)), 1); });
  Kokkos::parallel_scan(
      "mpsk::Neighbours::cellOffsets", Policy(0, ncells + 1),
      KOKKOS_LAMBDA(int c, int& sum, bool final) {
        const int count = c < ncells ? cell_fill(c) : 0;
        if (final)
          cell_start(c) = sum;
        sum += count;
      });
  Kokkos::deep_copy(cell_fill, 0);
  Kokkos::parallel_for(
      "mpsk::Neighbours::fillCells", Policy(0, n), KOKKOS_LAMBDA(int i) {
        const int c = cell_of(i);
        members(cell_start(c) + Kokkos::atomic_fetch_add(&cell_fill(c), 1)) = i;
      });
  // Atomics leave each cell in arbitrary order: sort it so results do not depend on threads.
  Kokkos::parallel_for(
      "mpsk::Neighbours::sortCells", Policy(0, ncells), KOKKOS_LAMBDA(int c) {
        for (int a = cell_start(c) + 1; a < cell_start(c + 1); ++a) {
          const int v = members(a);
          int b = a - 1;
          while (b >= cell_start(c) && members(b) > v) {
            members(b + 1) = members(b);
            --b;
          }
          members(b + 1) = v;
        }
      });

  // Neighbour lists: count, scan, fill.
  const double cut2 = _cutoff * _cutoff;
  auto offsets = _list.offsets;
  auto cellCoords = KOKKOS_LAMBDA(int i, int* c, double* xi) {
    for (int d = 0; d < Dim; ++d) {
      xi[d] = x(i, d);
      c[d] = math::min(grid.coord(xi[d], d), grid.n[d] - 1);
    }
  };
  // One pass into fixed-capacity rows, at most `_rows_per_pass` particles at a time, each pass
  // compacted to CRS before the next: the scratch stays a pass's rows whatever the particle
  // count. A particle with more neighbours than the capacity sends the build back to counting
  // every row first and filling second.
  int pairs = 0;
  bool gathered = _capacity > 0;
  if (gathered) {
    const int rows = std::min(n, _rows_per_pass);
    const long slots = long(rows) * _capacity;
    if (long(_scratch.extent(0)) < slots)
      _scratch = Indices(); // freed before the larger one is allocated
    if (long(_scratch.extent(0)) < slots)
      _scratch =
          Indices(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Neighbours::scratch"),
                  slots + slots / 8);
    auto scratch = _scratch;
    const int cap = _capacity;
    for (int first = 0; first < n; first += rows) {
      const int last = std::min(n, first + rows);
      int most = 0;
      Kokkos::parallel_reduce(
          "mpsk::Neighbours::gatherPairs", Policy(first, last),
          KOKKOS_LAMBDA(int i, int& m) {
            int c[Dim];
            double xi[Dim];
            cellCoords(i, c, xi);
            const long base = long(i - first) * cap;
            int count = 0;
            grid.forEachNearby(c, xi, cut2, cell_start, members, [&](int j) {
              if (j != i && separation<Dim>(x, i, j, grid.periodic).norm2() < cut2) {
                if (count < cap)
                  scratch(base + count) = j;
                ++count;
              }
            });
            offsets(i) = count;
            m = math::max(m, count);
          },
          Kokkos::Max<int>(most));
      if (most > cap) {
        gathered = false;
        break;
      }
      const int before = pairs;
      pairs = detail::scanRowStarts(offsets, first, last, before, n);
      reserveIndices(pairs, before, double(n) / last);
      auto indices = _list.indices;
      forEachRow(
          "mpsk::Neighbours::compactPairs", last - first,
          KOKKOS_LAMBDA(int r, const RowLanes& lanes) {
            const int i = first + r;
            const long base = long(r) * cap;
            const int start = offsets(i);
            lanes.forEach(offsets(i + 1) - start,
                          [&](int k) { indices(start + k) = scratch(base + k); });
          });
    }
  }
  if (!gathered) {
    int max_count = 0;
    Kokkos::parallel_reduce(
        "mpsk::Neighbours::countPairs", Policy(0, n),
        KOKKOS_LAMBDA(int i, int& most) {
          int c[Dim];
          double xi[Dim];
          cellCoords(i, c, xi);
          int count = 0;
          grid.forEachNearby(c, xi, cut2, cell_start, members, [&](int j) {
            if (j != i && separation<Dim>(x, i, j, grid.periodic).norm2() < cut2)
              ++count;
          });
          offsets(i) = count;
          most = math::max(most, count);
        },
        Kokkos::Max<int>(max_count));
    // Room for a quarter more neighbours than the most seen: compression between builds.
    _capacity = max_count + max_count / 4 + 4;
    pairs = detail::scanRowStarts(offsets, 0, n, 0, n);
    reserveIndices(pairs, 0, 1.0);
    auto indices = _list.indices;
    Kokkos::parallel_for(
        "mpsk::Neighbours::fillPairs", Policy(0, n), KOKKOS_LAMBDA(int i) {
          int c[Dim];
          double xi[Dim];
          cellCoords(i, c, xi);
          int k = offsets(i);
          grid.forEachNearby(c, xi, cut2, cell_start, members, [&](int j) {
            if (j != i && separation<Dim>(x, i, j, grid.periodic).norm2() < cut2)
              indices(k++) = j;
          });
        });
  }
  _list.particles = n;
  _list.pairs = pairs;
  return -1;
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

} // namespace mpsk
