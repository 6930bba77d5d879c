#pragma once
// Cell binning (count, scan, fill) and CRS neighbour lists, rebuilt every step: O(N). The pair
// search runs once per build: candidates go to fixed-capacity scratch rows, a pass of at most
// `rowsPerPass()` particles at a time, each compacted to CRS; the capacity comes from the previous
// build (two passes over every row when it overflows).
#include "mpsk/core/types.hpp"

namespace mpsk {

// Neighbours of particle i are indices(offsets(i)) .. indices(offsets(i+1)-1), self excluded,
// ordered deterministically (by cell, then by particle index).
struct NeighbourList {
  Indices offsets;
  Indices indices;
  int particles = 0;
  int pairs = 0;
};

namespace detail {
// `pairs` as an int, or a RunError when it and a diagonal entry a particle exceed the
// 32-bit offsets of the lists and the pressure matrix.
int checkedPairs(long pairs, int particles);
} // namespace detail

template <int Dim> class NeighbourSearch {
public:
  // Periodic axes bin into whole cells of at least the cutoff (at least 3 of them) and wrap.
  NeighbourSearch(const Box<Dim>& domain, double cutoff, const Periodic<Dim>& periodic = {});

  // Bins only lo <= x < hi along `axis` (clipped to the domain): a rank of a decomposed run bins
  // its slab and halo, not the whole domain. Every particle built must lie there (those beyond
  // fall into the outermost cells). On a periodic axis the stretch must stay clear of the faces
  // (an inner slab of a ring): it is binned, and its pairs found, without wrapping.
  void binOnly(int axis, double lo, double hi);

  // Bins the first n positions and lists all pairs closer than the cutoff. Returns the index
  // of a particle outside the domain (nothing is built then), or -1.
  int build(const Vectors<Dim>& x, int n);

  const NeighbourList& list() const { return _list; }
  // Particle indices sorted by cell: a permutation that improves memory locality.
  const Indices& cellOrder() const { return _cell_particles; }
  double cutoff() const { return _cutoff; }
  int cells() const { return _total_cells; }
  int cellsPerCutoff() const { return _reach; } // 2 on a GPU without periodic axes, else 1
  // Particles a pass of the one-pass search gathers: its scratch holds that many rows.
  static constexpr int default_rows_per_pass = 1 << 20;
  int rowsPerPass() const { return _rows_per_pass; }
  void setRowsPerPass(int rows) { _rows_per_pass = rows > 0 ? rows : default_rows_per_pass; }
  long scratchSlots() const { return long(_scratch.extent(0)); } // neighbour slots held
  const Box<Dim>& domain() const { return _domain; }
  const Periodic<Dim>& periodic() const { return _periodic; }

private:
  Box<Dim> _domain;
  double _cutoff;
  Periodic<Dim> _periodic;
  Periodic<Dim> _binning; // the axes the grid wraps: the periodic ones but a narrowed one
  Kokkos::Array<double, Dim> _inv_cell; // cells per metre along each axis
  Kokkos::Array<int, Dim> _first_cell;  // the domain's cell that is the grid's first (binOnly)
  Kokkos::Array<int, Dim> _cells_per_axis;
  int _total_cells = 0;
  int _reach = 1;          // cells per cutoff: the stencil spans 2 reach + 1 cells an axis
  Indices _cell_of;        // cell of each particle
  Indices _cell_start;     // CRS offsets into _cell_particles
  Indices _cell_fill;      // scratch cursor per cell
  Indices _cell_particles; // particles grouped by cell
  Indices _scratch;        // `_capacity` neighbour slots per particle
  int _capacity = 0;       // 0 until the first build has counted
  int _rows_per_pass = default_rows_per_pass;
  void reserveIndices(int pairs, int kept, double projection);
  NeighbourList _list;
};

} // namespace mpsk
