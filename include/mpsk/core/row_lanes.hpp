#pragma once
// Kernels that write one CRS row a particle (the neighbour lists' compaction, the PPE's rows): on
// a GPU the 32 lanes of a warp take a row together, so its entries are written in whole cache
// lines, where one thread a row strides over them. On a CPU a row is one thread's plain loop.
// Kernels that only sum over a row's neighbours stay one thread a row: on an H200 the lanes'
// reductions made most of those slower, up to 4.7x (perf/README.md, "A row's writes shared by a
// warp's lanes"). A matrix's product with a vector, which streams its row's values and nothing
// else, is summed by the lanes, as Kokkos Kernels' own product is (the multigrid's finest level).
#include "mpsk/core/types.hpp"

namespace mpsk {

struct RowLanes {
  using Policy = Kokkos::TeamPolicy<ExecSpace>;
  using Member = Policy::member_type;
  static constexpr bool on_host =
      Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;
  static constexpr int count = on_host ? 1 : 32;        // lanes a row
  static constexpr int rows_per_team = on_host ? 1 : 4; // 128 threads a GPU block

  const Member* member; // the GPU thread's team member; none on a CPU

  // f(k) for k in [0, n), spread over the row's lanes.
  template <class F> KOKKOS_INLINE_FUNCTION void forEach(int n, const F& f) const {
    if constexpr (on_host) {
      for (int k = 0; k < n; ++k)
        f(k);
    } else {
      Kokkos::parallel_for(Kokkos::ThreadVectorRange(*member, n), f);
    }
  }

  // f(k, slot, final) for k in [0, n): slot is the exclusive prefix of what earlier k added; each
  // k is called once with final true (on a GPU also once with final false, for the scan).
  template <class F> KOKKOS_INLINE_FUNCTION void scan(int n, const F& f) const {
    if constexpr (on_host) {
      int slot = 0;
      for (int k = 0; k < n; ++k)
        f(k, slot, true);
    } else {
      Kokkos::parallel_scan(Kokkos::ThreadVectorRange(*member, n), f);
    }
  }

  // The sum of what f(k, sum) adds for k in [0, n), spread over the row's lanes; every lane gets
  // it. On a CPU the entries are added in order.
  template <class T, class F> KOKKOS_INLINE_FUNCTION T sum(int n, const F& f) const {
    T s{};
    if constexpr (on_host) {
      for (int k = 0; k < n; ++k)
        f(k, s);
    } else {
      Kokkos::parallel_reduce(Kokkos::ThreadVectorRange(*member, n), f, s);
    }
    return s;
  }

  // The sum over the row's lanes of each lane's own `partial`, on every lane: every lane takes
  // exactly one index of a range as long as the lanes. On a CPU the partial is the sum.
  template <class T> KOKKOS_INLINE_FUNCTION T total(const T& partial) const {
    if constexpr (on_host) {
      return partial;
    } else {
      T sum{};
      Kokkos::parallel_reduce(
          Kokkos::ThreadVectorRange(*member, count), [&](int, T& s) { s += partial; }, sum);
      return sum;
    }
  }

  // f() once a row: the row's writes that are not a lane's.
  template <class F> KOKKOS_INLINE_FUNCTION void once(const F& f) const {
    if constexpr (on_host)
      f();
    else
      Kokkos::single(Kokkos::PerThread(*member), f);
  }
};

// body(i, lanes) for every row i in [0, rows).
template <class Body> void forEachRow(const char* label, int rows, const Body& body) {
  if constexpr (RowLanes::on_host) {
    Kokkos::parallel_for(
        label, Kokkos::RangePolicy<ExecSpace>(0, rows),
        KOKKOS_LAMBDA(int i) { body(i, RowLanes{nullptr}); });
  } else {
    const int teams = (rows + RowLanes::rows_per_team - 1) / RowLanes::rows_per_team;
    Kokkos::parallel_for(
        label, RowLanes::Policy(teams, RowLanes::rows_per_team, RowLanes::count),
        KOKKOS_LAMBDA(const RowLanes::Member& m) {
          const int i = m.league_rank() * RowLanes::rows_per_team + m.team_rank();
          if (i < rows)
            body(i, RowLanes{&m});
        });
  }
}

} // namespace mpsk
