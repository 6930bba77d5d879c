// Smoothed-aggregation algebraic multigrid: one symmetric V-cycle a CG iteration, built on the
// device from the PPE alone (Kokkos Kernels' distance-2 aggregation and SpGEMM), so the same
// source runs on CUDA and OpenMP. Levels: aggregates of the matrix graph (rows with no neighbour,
// the Dirichlet and dummy rows, left to the smoother), the prolongator P = (I - w D^-1 A) P_tent,
// the coarse operator P^T A P; below `coarse_rows` rows its dense inverse (from a Cholesky factor
// made on the host at each set-up), applied on the device. Damped Jacobi smoothing, `sweeps`
// before and after: the cycle is symmetric and, the smoother converging,
// positive definite whatever the coarse levels hold, so a hierarchy built for an earlier matrix of
// the same size stays a valid CG preconditioner; it is rebuilt when CG's iterations grow by half
// over those of the solve right after the last build. On several ranks each rank cycles on the
// block of its owned rows and columns (block Jacobi between ranks). The finest level's residuals
// run mpsk's own product, from A's values rounded to single precision by default on a GPU
// (pressure.multigrid_values; sums in double).
#include "mpsk/core/row_lanes.hpp"
#include "mpsk/parallel/ghost_exchange.hpp"
#include "mpsk/pressure/solvers/multigrid_parts.hpp"
#include "mpsk/pressure/solvers/solver_registry.hpp"

#include <KokkosBlas1_mult.hpp>
#include <KokkosBlas1_nrm2.hpp>
#include <KokkosBlas1_scal.hpp>

// In this order: Kokkos Kernels 3.4's SpGEMM needs the handle's graph headers, and breaks after
// the distance-2 aggregation's.
#include <KokkosKernels_Handle.hpp>

#include <KokkosSparse_spadd.hpp>
#include <KokkosSparse_spgemm.hpp>

#include <KokkosGraph_MIS2.hpp>
#include <KokkosSparse_spmv.hpp>
#ifdef KOKKOSKERNELS_VERSION // 4.x
#include <KokkosSparse_SortCrs.hpp>
#else
#include <KokkosKernels_SparseUtils.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <vector>

namespace mpsk {

namespace detail {

namespace amg {

namespace {

using Rows = CrsMatrix::row_map_type::non_const_type;
using Cols = CrsMatrix::index_type::non_const_type;
using Vals = CrsMatrix::values_type::non_const_type;
using Policy = Kokkos::RangePolicy<ExecSpace>;

Vals allocValues(int n, const char* label) {
  return Vals(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n);
}
Cols allocColumns(int n, const char* label) {
  return Cols(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n);
}

int lastEntry(const Rows& map, int n) {
  int v = 0;
  Kokkos::deep_copy(v, Kokkos::subview(map, n));
  return v;
}

// Exclusive scan of per-row counts held in map(i + 1), in place.
void scanCounts(const Rows& map, int n) {
  Kokkos::parallel_scan(
      "mpsk::Amg::scan", Policy(0, n + 1), KOKKOS_LAMBDA(int i, int& sum, bool last) {
        const int c = i < n ? map(i + 1) : 0;
        if (last)
          map(i) = sum;
        sum += c;
      });
}

// The graph of a matrix's off-diagonal entries: what the aggregation reads.
void offDiagonalGraph(const CrsMatrix& a, Rows& map, Cols& cols) {
  const int n = a.numRows();
  auto rows = a.graph.row_map;
  auto entries = a.graph.entries;
  map = Rows("mpsk::Amg::graph_rows", n + 1);
  Kokkos::parallel_for(
      "mpsk::Amg::graphCount", Policy(0, n), KOKKOS_LAMBDA(int i) {
        int c = 0;
        for (int k = rows(i); k < rows(i + 1); ++k)
          c += entries(k) != i;
        map(i + 1) = c;
      });
  scanCounts(map, n);
  cols = allocColumns(lastEntry(map, n), "mpsk::Amg::graph_columns");
  Kokkos::parallel_for(
      "mpsk::Amg::graphFill", Policy(0, n), KOKKOS_LAMBDA(int i) {
        int c = map(i);
        for (int k = rows(i); k < rows(i + 1); ++k)
          if (entries(k) != i)
            cols(c++) = entries(k);
      });
}

// A matrix's off-diagonal pattern as a matrix of ones: a graph.
CrsMatrix onesOffDiagonal(const CrsMatrix& a) {
  Rows map;
  Cols cols;
  offDiagonalGraph(a, map, cols);
  const int n = a.numRows(), nnz = cols.extent(0);
  Vals ones("mpsk::Amg::graph_values", nnz);
  Kokkos::deep_copy(ones, 1.0);
  return CrsMatrix("mpsk::Amg::graph", n, n, nnz, ones, map, cols);
}

// The union of a graph and its transpose: the distance-2 aggregation needs a symmetric graph,
// which a strength test on a matrix symmetric only to round-off need not give.
CrsMatrix symmetrised(const CrsMatrix& g) {
  const int n = g.numRows();
  const CrsMatrix t = transpose(g);
  auto gr = g.graph.row_map;
  auto gc = g.graph.entries;
  auto tr = t.graph.row_map;
  auto tc = t.graph.entries;
  // The columns of t's row i not already in g's (rows of the strength graph are short).
  const auto extra = KOKKOS_LAMBDA(int i, int k) {
    for (int m = gr(i); m < gr(i + 1); ++m)
      if (gc(m) == tc(k))
        return false;
    return true;
  };
  Rows map("mpsk::Amg::symmetric_rows", n + 1);
  Kokkos::parallel_for(
      "mpsk::Amg::symmetriseCount", Policy(0, n), KOKKOS_LAMBDA(int i) {
        int c = gr(i + 1) - gr(i);
        for (int k = tr(i); k < tr(i + 1); ++k)
          c += extra(i, k);
        map(i + 1) = c;
      });
  scanCounts(map, n);
  const int nnz = lastEntry(map, n);
  Cols cols = allocColumns(nnz, "mpsk::Amg::symmetric_columns");
  Vals ones("mpsk::Amg::symmetric_values", nnz);
  Kokkos::deep_copy(ones, 1.0);
  Kokkos::parallel_for(
      "mpsk::Amg::symmetriseFill", Policy(0, n), KOKKOS_LAMBDA(int i) {
        int c = map(i);
        for (int m = gr(i); m < gr(i + 1); ++m)
          cols(c++) = gc(m);
        for (int k = tr(i); k < tr(i + 1); ++k)
          if (extra(i, k))
            cols(c++) = tc(k);
      });
  return CrsMatrix("mpsk::Amg::strong", n, n, nnz, ones, map, cols);
}

// The largest |a_ik| of each row off the diagonal.
Scalars largestOffDiagonal(const CrsMatrix& a) {
  auto rows = a.graph.row_map;
  auto entries = a.graph.entries;
  auto vals = a.values;
  Scalars m(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Amg::largest"), a.numRows());
  Kokkos::parallel_for(
      "mpsk::Amg::largestOffDiagonal", Policy(0, a.numRows()), KOKKOS_LAMBDA(int i) {
        double big = 0.0;
        for (int k = rows(i); k < rows(i + 1); ++k) {
          const double v = vals(k) < 0.0 ? -vals(k) : vals(k);
          if (entries(k) != i && v > big)
            big = v;
        }
        m(i) = big;
      });
  return m;
}

// |a_ij| >= theta max(m_i, m_j), m_i the largest |a_ik| of row i off the diagonal: entry k of
// row i is strong. Relative to both rows, so that the test is symmetric where A is.
struct StrongEntry {
  StrongEntry(const CrsMatrix& a, double theta_)
      : entries(a.graph.entries), vals(a.values), theta(theta_), largest(largestOffDiagonal(a)) {}
  KOKKOS_INLINE_FUNCTION bool operator()(int i, int k) const {
    const int j = entries(k);
    const double v = vals(k) < 0.0 ? -vals(k) : vals(k);
    const double m = largest(i) > largest(j) ? largest(i) : largest(j);
    return j != i && v > 0.0 && v >= theta * m;
  }
  CrsMatrix::index_type entries;
  CrsMatrix::values_type vals;
  double theta;
  Scalars largest;
};

} // namespace

// A's strong entries, each row's others added to its diagonal: the same row sums (the constants
// the aggregates carry stay in its near null space) on a sparser pattern.
CrsMatrix filteredOperator(const CrsMatrix& a, double theta) {
  const int n = a.numRows();
  auto rows = a.graph.row_map;
  auto entries = a.graph.entries;
  auto vals = a.values;
  const StrongEntry kept(a, theta);
  Rows map("mpsk::Amg::filtered_rows", n + 1);
  Kokkos::parallel_for(
      "mpsk::Amg::filteredCount", Policy(0, n), KOKKOS_LAMBDA(int i) {
        int c = 1; // the diagonal
        for (int k = rows(i); k < rows(i + 1); ++k)
          c += kept(i, k);
        map(i + 1) = c;
      });
  scanCounts(map, n);
  const int nnz = lastEntry(map, n);
  Cols cols = allocColumns(nnz, "mpsk::Amg::filtered_columns");
  Vals fvals = allocValues(nnz, "mpsk::Amg::filtered_values");
  Kokkos::parallel_for(
      "mpsk::Amg::filteredFill", Policy(0, n), KOKKOS_LAMBDA(int i) {
        const int first = map(i);
        int c = first + 1;
        double d = 0.0;
        for (int k = rows(i); k < rows(i + 1); ++k)
          if (kept(i, k)) {
            cols(c) = entries(k);
            fvals(c++) = vals(k);
          } else {
            d += vals(k); // the diagonal and the weak entries, in A's order
          }
        cols(first) = i;
        fvals(first) = d;
      });
  return CrsMatrix("mpsk::Amg::filtered", n, n, nnz, fvals, map, cols);
}

// Aggregates of a symmetric strength graph, labels 0..count-1, -1 for rows without a strong
// neighbour (an aggregate of their own would never coarsen). Roots: Kokkos Kernels' distance-2
// maximal independent set, numbered in row order; each root's neighbours join it (one root at
// most is a neighbour: two would be at distance 2); the rows left, each within distance 2 of a
// root, join the aggregate most of their neighbours joined (the smallest label on a tie). Every
// pass reads only the previous one's labels, so the aggregates do not depend on the threads
// (Kokkos Kernels' own aggregation races there, and frames would differ run to run).
Labels aggregate(const CrsMatrix& strong, int& count) {
  const int n = strong.numRows();
  const auto map = strong.graph.row_map;
  const auto cols = strong.graph.entries;
  using Map = std::decay_t<decltype(map)>;
  using Entries = std::decay_t<decltype(cols)>;
  Rows id("mpsk::Amg::root_ids", n + 1);
  if (n > 0) {
#ifdef KOKKOSKERNELS_VERSION
    const Cols roots = KokkosGraph::graph_d2_mis<DeviceType, Map, Entries, Cols>(map, cols);
#else
    const Cols roots =
        KokkosGraph::Experimental::graph_d2_mis<DeviceType, Map, Entries, Cols>(map, cols);
#endif
    Kokkos::parallel_for(
        "mpsk::Amg::markRoots", Policy(0, roots.extent(0)), KOKKOS_LAMBDA(int k) {
          const int v = roots(k);
          if (map(v + 1) > map(v))
            id(v + 1) = 1;
        });
  }
  scanCounts(id, n);
  count = lastEntry(id, n);
  const auto isRoot = KOKKOS_LAMBDA(int v) {
    return id(v + 1) > id(v);
  };
  Cols near(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Amg::near_labels"), n);
  Kokkos::parallel_for(
      "mpsk::Amg::joinRoots", Policy(0, n), KOKKOS_LAMBDA(int v) {
        int label = isRoot(v) ? id(v) : -1;
        for (int k = map(v); k < map(v + 1) && label < 0; ++k)
          if (isRoot(cols(k)))
            label = id(cols(k));
        near(v) = label;
      });
  Cols labels(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Amg::labels"), n);
  Kokkos::parallel_for(
      "mpsk::Amg::joinNeighbours", Policy(0, n), KOKKOS_LAMBDA(int v) {
        int best = near(v), votes = 0;
        for (int k = map(v); k < map(v + 1) && near(v) < 0; ++k) {
          const int c = near(cols(k));
          if (c < 0)
            continue;
          int same = 0;
          for (int m = map(v); m < map(v + 1); ++m)
            same += near(cols(m)) == c;
          if (same > votes || (same == votes && c < best)) {
            best = c;
            votes = same;
          }
        }
        labels(v) = best;
      });
  return labels;
}

// P_tent(i, label(i)) = 1: the aggregates' indicator.
CrsMatrix tentativeProlongator(const Labels& labels, int n, int coarse) {
  Rows map("mpsk::Amg::tentative_rows", n + 1);
  Kokkos::parallel_for(
      "mpsk::Amg::tentativeCount", Policy(0, n),
      KOKKOS_LAMBDA(int i) { map(i + 1) = labels(i) >= 0; });
  scanCounts(map, n);
  const int nnz = lastEntry(map, n);
  Cols cols = allocColumns(nnz, "mpsk::Amg::tentative_columns");
  Vals ones = allocValues(nnz, "mpsk::Amg::tentative_values");
  Kokkos::parallel_for(
      "mpsk::Amg::tentativeFill", Policy(0, n), KOKKOS_LAMBDA(int i) {
        if (labels(i) >= 0) {
          cols(map(i)) = labels(i);
          ones(map(i)) = 1.0;
        }
      });
  return CrsMatrix("mpsk::Amg::tentative", n, coarse, nnz, ones, map, cols);
}

namespace {

// The largest eigenvalue of D^-1 A by ten power iterations from a fixed pseudo-random start:
// what the smoother's and the prolongator's damping are set from (Gershgorin's bound, 2 on the
// PPE's rows, is far above it for the wide stencil and would damp both too much).
double largestEigenvalue(const CrsMatrix& a, const Scalars& inv_diag) {
  const int n = a.numRows();
  Scalars v(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Amg::power_v"), n);
  Scalars y(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Amg::power_y"), n);
  Kokkos::parallel_for(
      "mpsk::Amg::powerStart", Policy(0, n), KOKKOS_LAMBDA(int i) {
        unsigned h = static_cast<unsigned>(i) * 2654435761u;
        h ^= h >> 16;
        v(i) = 0.5 + double(h % 1024u) / 1024.0;
      });
  KokkosBlas::scal(v, 1.0 / KokkosBlas::nrm2(v), v);
  double lambda = 1.0;
  for (int it = 0; it < 10; ++it) { // |v| = 1: |D^-1 A v| tends to the largest eigenvalue
    KokkosSparse::spmv("N", 1.0, a, v, 0.0, y);
    KokkosBlas::mult(0.0, v, 1.0, head(inv_diag, n), y);
    lambda = KokkosBlas::nrm2(v);
    if (!(lambda > 0.0))
      return 1.0;
    KokkosBlas::scal(v, 1.0 / lambda, v);
  }
  return lambda;
}

} // namespace

CrsMatrix multiply(const CrsMatrix& a, const CrsMatrix& b, Accumulator accumulator) {
  using Handle = KokkosKernels::Experimental::KokkosKernelsHandle<int, int, double, ExecSpace,
                                                                  MemSpace, MemSpace>;
  constexpr bool host_memory = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;
  // The hashed accumulator on the host. On a GPU it spreads
  // a long row over a team whose threads add into one entry in the order they arrive (Kokkos
  // Kernels 3.4's SPREADTEAM kernels), so runs differ at round-off; the dense one adds each
  // entry's products in A's row order, one thread a row.
  if (accumulator == Accumulator::Backend)
    accumulator = host_memory ? Accumulator::Hashed : Accumulator::Dense;
  Handle h;
  h.create_spgemm_handle(accumulator == Accumulator::Dense    ? KokkosSparse::SPGEMM_KK_DENSE
                         : accumulator == Accumulator::Memory ? KokkosSparse::SPGEMM_KK_MEMORY
                                                              : KokkosSparse::SPGEMM_KK);
  CrsMatrix c;
  KokkosSparse::spgemm_symbolic(h, a, false, b, false, c);
  KokkosSparse::spgemm_numeric(h, a, false, b, false, c);
  // Columns in order on a GPU: its accumulators place them in the order its threads insert them,
  // and every product and SpMV that reads c sums a row in its stored order (the host's order is
  // the hash map's, the same on every run).
  if (!host_memory) {
#ifdef KOKKOSKERNELS_VERSION // 4.x
    KokkosSparse::sort_crs_matrix(c);
#else
    KokkosKernels::Impl::sort_crs_matrix(c);
#endif
  }
  return c;
}

namespace {

// Rows first .. last - 1 of a, their entries shared with it.
CrsMatrix rowBlock(const CrsMatrix& a, int first, int last) {
  const int m = last - first;
  auto rows = a.graph.row_map;
  int base = 0, end = 0;
  Kokkos::deep_copy(base, Kokkos::subview(rows, first));
  Kokkos::deep_copy(end, Kokkos::subview(rows, last));
  Rows map(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Amg::block_rows"), m + 1);
  Kokkos::parallel_for(
      "mpsk::Amg::blockRows", Policy(0, m + 1),
      KOKKOS_LAMBDA(int i) { map(i) = rows(first + i) - base; });
  const auto span = Kokkos::make_pair(base, end);
  return CrsMatrix("mpsk::Amg::block", m, a.numCols(), end - base, Kokkos::subview(a.values, span),
                   map, Kokkos::subview(a.graph.entries, span));
}

// x + y, the columns in order on a GPU (as multiply leaves them).
CrsMatrix add(const CrsMatrix& x, const CrsMatrix& y) {
  using Handle = KokkosKernels::Experimental::KokkosKernelsHandle<int, int, double, ExecSpace,
                                                                  MemSpace, MemSpace>;
  constexpr bool host_memory = Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible;
  Handle h;
  h.create_spadd_handle(!host_memory); // the host's hashed products leave rows unsorted
  CrsMatrix c;
  KokkosSparse::spadd_symbolic(&h, x, y, c);
  KokkosSparse::spadd_numeric(&h, 1.0, x, 1.0, y, c);
  // Kokkos Kernels 3.4 sizes c's columns from its entries before they are filled: x's instead.
  return CrsMatrix("mpsk::Amg::sum", x.numRows(), x.numCols(), c.nnz(), c.values, c.graph.row_map,
                   c.graph.entries);
}

} // namespace

CrsMatrix galerkinProduct(const CrsMatrix& a, const CrsMatrix& p, const CrsMatrix& r, int rows) {
  const int n = a.numRows();
  if (n <= rows)
    return multiply(r, multiply(a, p));
  CrsMatrix sum;
  for (int first = 0; first < n; first += rows) {
    const int last = std::min(n, first + rows);
    const CrsMatrix part =
        multiply(transpose(rowBlock(p, first, last)), multiply(rowBlock(a, first, last), p));
    sum = first == 0 ? part : add(sum, part);
  }
  return sum;
}

// P^T, its rows sorted so that the products that read it sum in a fixed order.
CrsMatrix transpose(const CrsMatrix& p) {
  const int n = p.numRows(), m = p.numCols();
  auto rows = p.graph.row_map;
  auto entries = p.graph.entries;
  auto vals = p.values;
  Rows map("mpsk::Amg::transpose_rows", m + 1);
  Kokkos::parallel_for(
      "mpsk::Amg::transposeCount", Policy(0, n), KOKKOS_LAMBDA(int i) {
        for (int k = rows(i); k < rows(i + 1); ++k)
          Kokkos::atomic_increment(&map(entries(k) + 1));
      });
  scanCounts(map, m);
  const int nnz = lastEntry(map, m);
  Cols cols = allocColumns(nnz, "mpsk::Amg::transpose_columns");
  Vals tvals = allocValues(nnz, "mpsk::Amg::transpose_values");
  Rows fill("mpsk::Amg::transpose_fill", m);
  Kokkos::parallel_for(
      "mpsk::Amg::transposeFill", Policy(0, n), KOKKOS_LAMBDA(int i) {
        for (int k = rows(i); k < rows(i + 1); ++k) {
          const int c = entries(k);
          const int at = map(c) + Kokkos::atomic_fetch_add(&fill(c), 1);
          cols(at) = i;
          tvals(at) = vals(k);
        }
      });
  Kokkos::parallel_for(
      "mpsk::Amg::transposeSort", Policy(0, m), KOKKOS_LAMBDA(int r) {
        // Shell sort (Ciura's gaps): a restriction's rows hold hundreds of entries in 3D, in
        // the atomics' order.
        const int gaps[8] = {701, 301, 132, 57, 23, 10, 4, 1};
        const int first = map(r), len = map(r + 1) - map(r);
        for (int g : gaps) {
          if (g >= len)
            continue;
          for (int k = g; k < len; ++k) {
            const int c = cols(first + k);
            const double v = tvals(first + k);
            int j = k;
            for (; j >= g && cols(first + j - g) > c; j -= g) {
              cols(first + j) = cols(first + j - g);
              tvals(first + j) = tvals(first + j - g);
            }
            cols(first + j) = c;
            tvals(first + j) = v;
          }
        }
      });
  return CrsMatrix("mpsk::Amg::restriction", m, n, nnz, tvals, map, cols);
}

namespace {

// Rows order(0), ..., order(kept - 1) of p, in that order: a prolongator whose fine rows were
// renumbered (a locality sort) or dropped (particles removed). Each row keeps its stored order.
CrsMatrix selectedRows(const CrsMatrix& p, const Indices& order, int kept) {
  auto rows = p.graph.row_map;
  auto entries = p.graph.entries;
  auto vals = p.values;
  Rows map("mpsk::Amg::selected_rows", kept + 1);
  Kokkos::parallel_for(
      "mpsk::Amg::selectedCount", Policy(0, kept),
      KOKKOS_LAMBDA(int i) { map(i + 1) = rows(order(i) + 1) - rows(order(i)); });
  scanCounts(map, kept);
  const int nnz = lastEntry(map, kept);
  Cols cols = allocColumns(nnz, "mpsk::Amg::selected_columns");
  Vals svals = allocValues(nnz, "mpsk::Amg::selected_values");
  Kokkos::parallel_for(
      "mpsk::Amg::selectedFill", Policy(0, kept), KOKKOS_LAMBDA(int i) {
        const int from = rows(order(i));
        for (int k = map(i); k < map(i + 1); ++k) {
          cols(k) = entries(from + k - map(i));
          svals(k) = vals(from + k - map(i));
        }
      });
  return CrsMatrix("mpsk::Amg::prolongator", kept, p.numCols(), nnz, svals, map, cols);
}

// Whether a dropped row reaches the coarse levels (its prolongator row holds entries). A splash
// particle leaving the domain does not: on the free surface, its row of the PPE is its diagonal
// alone, so no aggregate holds it. An unknown's removal would leave a hole in the coarse space
// (measured on the 2D tank: 2 % of the rows dropped at random took CG from 9 to 19 iterations).
bool reachedRowsDropped(const CrsMatrix& p, const Indices& order, int kept) {
  auto rows = p.graph.row_map;
  int reached = 0;
  Kokkos::parallel_reduce(
      "mpsk::Amg::droppedReached", Policy(kept, static_cast<int>(order.extent(0))),
      KOKKOS_LAMBDA(int i, int& sum) { sum += rows(order(i) + 1) > rows(order(i)); }, reached);
  return reached > 0;
}

} // namespace

// The finest level's strength graph: the filtered operator's off-diagonal entries (A's strong
// ones) as a matrix of ones, made symmetric. The PPE's wide stencil would otherwise make
// aggregates of hundreds of rows.
CrsMatrix strongGraph(const CrsMatrix& a, double theta) {
  return symmetrised(onesOffDiagonal(filteredOperator(a, theta)));
}

// P = (I - w D^-1 A) P_tent.
CrsMatrix smoothedProlongator(const CrsMatrix& a, const CrsMatrix& tentative, const Labels& labels,
                              double w) {
  const int n = a.numRows();
  CrsMatrix p = multiply(a, tentative); // A P_tent: its pattern holds P_tent's (A_ii != 0)
  auto rows = a.graph.row_map;
  auto entries = a.graph.entries;
  auto vals = a.values;
  auto prow = p.graph.row_map;
  auto pcol = p.graph.entries;
  auto pval = p.values;
  Kokkos::parallel_for(
      "mpsk::Amg::smoothProlongator", Policy(0, n), KOKKOS_LAMBDA(int i) {
        double d = 0.0;
        for (int k = rows(i); k < rows(i + 1); ++k)
          if (entries(k) == i)
            d += vals(k);
        for (int k = prow(i); k < prow(i + 1); ++k)
          pval(k) = (pcol(k) == labels(i) ? 1.0 : 0.0) - w * pval(k) / d;
      });
  return p;
}

// The next level's strength graph: aggregates I and J are strongly connected when some strong
// pair joins them (P_tent^T S P_tent less its diagonal). Symmetric as S is, whatever the round-off
// of the coarse operators, and as sparse as the aggregates' adjacency.
CrsMatrix coarseGraph(const CrsMatrix& strong, const CrsMatrix& tentative,
                      const CrsMatrix& tentative_t) {
  return onesOffDiagonal(multiply(tentative_t, multiply(strong, tentative)));
}

namespace {

// x = M b for the coarsest level's dense inverse M (symmetric): a team a row, its lanes reading
// the row together (a thread a row read its 400 entries one after another: 81 us a call on one
// H200, where the cycle's other kernels at 1.2e5 rows take 30-70).
void applyDense(const Scalars& m, int n, const Scalars& b, const Scalars& x) {
  using Team = Kokkos::TeamPolicy<ExecSpace>;
  Kokkos::parallel_for(
      "mpsk::Amg::coarsestSolve", Team(n, Kokkos::AUTO), KOKKOS_LAMBDA(const Team::member_type& t) {
        const int i = t.league_rank();
        double s = 0.0;
        Kokkos::parallel_reduce(
            Kokkos::TeamThreadRange(t, n),
            [&](int k, double& acc) { acc += m(static_cast<std::size_t>(i) * n + k) * b(k); }, s);
        Kokkos::single(Kokkos::PerTeam(t), [&]() { x(i) = s; });
      });
}

// The coarsest operator's inverse, from its dense Cholesky factor on the host at each set-up and
// applied on the device: a cycle's coarsest solve is then one kernel, where the triangular solves
// on the host cost two copies across the bus and n^2 serial operations a CG iteration.
class CoarsestInverse {
public:
  // False when the operator is not positive definite in round-off: the caller smooths instead.
  bool compute(const CrsMatrix& a) {
    _n = a.numRows();
    const std::size_t n = _n;
    std::vector<double> l(n * n, 0.0); // the operator, then its factor L in the lower triangle
    const auto at = [&](std::size_t i, std::size_t j) -> double& { return l[i * n + j]; };
    auto rows = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.graph.row_map);
    auto cols = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.graph.entries);
    auto vals = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.values);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = rows(i); k < rows(i + 1); ++k)
        at(i, cols(k)) += vals(k);
    for (std::size_t j = 0; j < n; ++j) {
      double d = at(j, j);
      for (std::size_t k = 0; k < j; ++k)
        d -= at(j, k) * at(j, k);
      if (!(d > 0.0))
        return false;
      at(j, j) = std::sqrt(d);
      for (std::size_t i = j + 1; i < n; ++i) {
        double s = at(i, j);
        for (std::size_t k = 0; k < j; ++k)
          s -= at(i, k) * at(j, k);
        at(i, j) = s / at(j, j);
      }
    }
    // X = L^-1 (lower), then M = X^T X, each entry of M once for i <= j: symmetric exactly.
    std::vector<double> x(n * n, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      x[j * n + j] = 1.0 / at(j, j);
      for (std::size_t i = j + 1; i < n; ++i) {
        double s = 0.0;
        for (std::size_t k = j; k < i; ++k)
          s -= at(i, k) * x[k * n + j];
        x[i * n + j] = s / at(i, i);
      }
    }
    if (_inverse.extent(0) < n * n)
      _inverse =
          Scalars(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Amg::coarsest"), n * n);
    auto m = Kokkos::create_mirror_view(_inverse);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j) {
        double s = 0.0;
        for (std::size_t k = j; k < n; ++k)
          s += x[k * n + i] * x[k * n + j];
        m(j * n + i) = m(i * n + j) = s;
      }
    Kokkos::deep_copy(_inverse, m);
    return true;
  }
  void solve(const Scalars& b, const Scalars& x) const { applyDense(_inverse, _n, b, x); }

private:
  int _n = 0;
  Scalars _inverse;
};

} // namespace

void singleValuesAndInverseDiagonal(const CrsMatrix& a, SingleValues& values, Scalars inverse) {
  const int nnz = a.nnz();
  if (static_cast<int>(values.extent(0)) < nnz) // room for the next steps' pairs too
    values = SingleValues(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string("mpsk::Amg::single_values")),
        nnz + nnz / 8);
  auto rows = a.graph.row_map;
  auto cols = a.graph.entries;
  auto vals = a.values;
  auto single = values;
  forEachRow(
      "mpsk::Amg::singleValues", a.numRows(), KOKKOS_LAMBDA(int i, RowLanes lanes) {
        const int first = rows(i);
        const int n = rows(i + 1) - first;
        lanes.forEach(n, [&](int k) { single(first + k) = static_cast<float>(vals(first + k)); });
        const double d = lanes.sum<double>(n, [&](int k, double& s) {
          if (cols(first + k) == i)
            s += vals(first + k);
        });
        lanes.once([&] { inverse(i) = d != 0.0 ? 1.0 / d : 1.0; });
      });
}

void fineResidual(const CrsMatrix& a, const Scalars& b, const Scalars& x, const Scalars& t) {
  detail::residual(a, b, x, t);
}

void fineResidual(const CrsMatrix& a, const SingleValues& values, const Scalars& b,
                  const Scalars& x, const Scalars& t) {
  detail::residual(a, values, b, x, t);
}

namespace {

struct Level {
  CrsMatrix a;
  // The finest level's residuals run mpsk's product, from `single` when it holds A's values in
  // single precision; the coarse levels' run Kokkos Kernels'.
  bool finest = false;
  SingleValues single;
  Scalars weight;      // w / D: damped Jacobi
  double lambda = 2.0; // largest eigenvalue of D^-1 A
  CrsMatrix p, r;      // to and from the next coarser level
  Scalars b, x, t;     // right-hand side, iterate, residual
};

} // namespace

} // namespace amg

using namespace amg;

// Fine rows a block of the Galerkin product takes: A P, the set-up's largest product, was 1.2 KB
// a particle of the 9.15e6 tank's peak whole (one H100, 2026-12-25).
constexpr int galerkin_rows = 1 << 20;

class SmoothedAggregationAmg final : public Preconditioner {
public:
  explicit SmoothedAggregationAmg(bool single_values) : _single_values(single_values) {}
  std::string name() const override { return "amg"; }
  // The V-cycle's products with the finest matrix (residuals and sweeps): the cost model's unit.
  int spmvPerApply() const override { return 2 * sweeps; }

  void compute(const CrsMatrix& a) override {
    const bool ghosts = _halo && _halo->owned() < a.numRows();
    const CrsMatrix fine = ghosts ? ownedBlock(a, _halo->owned()) : a;
    const Cause cause = _levels.empty()                ? Cause::First
                        : _rebuild != Cause::None      ? _rebuild
                        : fineRows() != fine.numRows() ? Cause::Size
                                                       : Cause::None;
    if (cause == Cause::None) {
      _levels[0].a = fine; // the coarse levels stay: still a positive definite cycle
      smootherWeights(_levels[0], false);
      return;
    }
    Kokkos::Timer timer;
    build(fine);
    Kokkos::fence();
    _build_seconds += timer.seconds();
    ++_builds[int(cause)];
    _rebuild = Cause::None;
    _fresh_iterations = -1;
  }

  void solved(int iterations) override {
    if (_fresh_iterations < 0)
      _fresh_iterations = iterations;
    else if (iterations > 1.5 * _fresh_iterations + 2 && _rebuild == Cause::None)
      _rebuild = Cause::Iterations;
  }

  void setUpAfresh() override { _rebuild = Cause::Afresh; }

  // The hierarchy follows its particles: the finest prolongator's rows are renumbered or dropped
  // with them, R = P^T again, and the coarse levels stay (P^T A P from the last build's A and P,
  // positive definite, so the cycle still is). A hierarchy whose finest level is its coarsest (a
  // direct solve of the matrix itself), one on a rank's owned block (the rows move between ranks
  // unannounced), a renumbering of rows it never saw (particles added since) or one dropping rows
  // the coarse levels reach is built again.
  void renumbered(const Indices& order, int kept) override {
    if (_levels.empty() || _rebuild != Cause::None)
      return;
    if (_levels.size() < 2 || _halo || static_cast<int>(order.extent(0)) != fineRows() ||
        reachedRowsDropped(_levels[0].p, order, kept)) {
      _rebuild = Cause::Renumbered;
      return;
    }
    Level& l = _levels[0];
    l.p = selectedRows(l.p, order, kept);
    l.r = transpose(l.p);
    ++_followed;
  }

  std::string summary() const override {
    int total = 0;
    for (int b : _builds)
      total += b;
    char line[400];
    std::snprintf(line, sizeof line,
                  "multigrid hierarchy built %d times in %.3g s: %d at the start, %d after "
                  "checkpoints, %d after renumberings it could not follow, %d as the particle "
                  "count changed, %d as CG's iterations grew by half; its rows followed the "
                  "particles through %d locality sorts and removals",
                  total, _build_seconds, builds(Cause::First), builds(Cause::Afresh),
                  builds(Cause::Renumbered), builds(Cause::Size), builds(Cause::Iterations),
                  _followed);
    return line;
  }

  // One rank only: with ghosts the finest level is the owned block, not the whole of A.
  SingleValues singleValues(const CrsMatrix& a) const override {
    if (_levels.empty() || _halo || _levels[0].a.numRows() != a.numRows())
      return {};
    return _levels[0].single;
  }

  void apply(const CrsMatrix& a, const Scalars& r, const Scalars& z) override {
    const int n = _levels[0].a.numRows();
    if (n < a.numRows()) // ghost entries: other ranks' cycles, refreshed before each product
      Kokkos::deep_copy(Kokkos::subview(z, Kokkos::make_pair(n, a.numRows())), 0.0);
    cycle(0, head(r, n), head(z, n));
  }

private:
  static constexpr int sweeps = 1;        // Jacobi sweeps before and after the coarse correction
  static constexpr int coarse_rows = 400; // the dense solve's size
  // The finest level's strong pairs: the nearest neighbours (the next shell's weight is 0.57 of
  // theirs at r_e = 3.1 l0, 0.44 at 2.1 l0); measured best of 0.3, 0.5, 0.8 on the coarse drop.
  static constexpr double strength = 0.8;
  static constexpr int max_levels = 12;
  // The finest level's prolongator is smoothed with the entries of at least half the largest:
  // the two nearest shells (w = 2.1 and 1.19 at r_e = 3.1 l0), against 0.3 and 0.8 measured.
  static constexpr double prolongator_strength = 0.5;

  // The damping from the largest eigenvalue of D^-1 A, estimated afresh or (a kept hierarchy)
  // the last estimate's: the matrix changes little from one step to the next.
  void smootherWeights(Level& l, bool estimate = true, bool single = true) {
    const int n = l.a.numRows();
    reserve(l.weight, n, "mpsk::Amg::weight");
    if (l.finest && _single_values && single)
      singleValuesAndInverseDiagonal(l.a, l.single, l.weight);
    else
      inverseDiagonal(l.a, l.weight);
    // 4 / (3 lambda): the sweep converges (w lambda_max < 2, which keeps the cycle positive
    // definite) while the true largest eigenvalue is below 1.5 lambda, far above the power
    // iteration's error (it estimates from below) and the drift of a kept estimate.
    if (estimate)
      l.lambda = largestEigenvalue(l.a, l.weight);
    KokkosBlas::scal(head(l.weight, n), 4.0 / (3.0 * l.lambda), head(l.weight, n));
  }

  void build(const CrsMatrix& fine) {
    _levels.clear();
    _levels.push_back(Level{fine, true});
    CrsMatrix strong = strongGraph(fine, strength);
    while (true) {
      Level& l = _levels.back();
      smootherWeights(l, true, false);
      const int n = l.a.numRows();
      allocate(l, n);
      if (n <= coarse_rows || static_cast<int>(_levels.size()) == max_levels)
        break;
      int coarse = 0;
      const Cols labels = aggregate(strong, coarse);
      if (coarse == 0 || coarse > 0.8 * n) // nothing left to coarsen
        break;
      const CrsMatrix tentative = tentativeProlongator(labels, n, coarse);
      const CrsMatrix tentative_t = transpose(tentative);
      l.p = prolongator(l, tentative, labels, _levels.size() == 1);
      l.r = transpose(l.p);
      CrsMatrix next = galerkinProduct(l.a, l.p, l.r, galerkin_rows);
      strong = coarseGraph(strong, tentative, tentative_t);
      _levels.push_back(Level{next});
    }
    _direct = _levels.back().a.numRows() <= coarse_rows && _coarsest.compute(_levels.back().a);
    // The finest values in single precision once the products are done: made before them, they
    // added 0.5 KB a particle to the set-up's peak (one H200, the 9.15e6 tank, 2026-12-25).
    if (_single_values)
      smootherWeights(_levels[0], false);
  }

  // P = (I - w D^-1 A) P_tent, on the finest level from A filtered: its weak entries widen P and
  // every product after it. From 1e5 to 1.3e6 particles (2 threads) this took the set-up to
  // 0.49-0.69 of its time, each cycle to 0.78-0.94 and the memory to 0.76-0.83, at the same 7-8
  // iterations;
  // filtering the coarse levels too raised them to 13-21
  // (docs/data/amg_filtered_openmp_2026-12-24.txt).
  static CrsMatrix prolongator(const Level& l, const CrsMatrix& tentative, const Cols& labels,
                               bool finest) {
    if (!finest)
      return smoothedProlongator(l.a, tentative, labels, 4.0 / (3.0 * l.lambda));
    const CrsMatrix filtered = filteredOperator(l.a, prolongator_strength);
    Scalars inverse(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Amg::filtered_weight"),
                    filtered.numRows());
    inverseDiagonal(filtered, inverse);
    return smoothedProlongator(filtered, tentative, labels,
                               4.0 / (3.0 * largestEigenvalue(filtered, inverse)));
  }

  static void allocate(Level& l, int n) {
    reserve(l.b, n, "mpsk::Amg::b");
    reserve(l.x, n, "mpsk::Amg::x");
    reserve(l.t, n, "mpsk::Amg::t");
  }

  // x += w (b - A x), or x = w b from zero.
  static void sweep(const Level& l, const Scalars& b, const Scalars& x, const Scalars& t,
                    bool from_zero) {
    const int n = l.a.numRows();
    auto w = head(l.weight, n);
    if (from_zero) {
      KokkosBlas::mult(0.0, x, 1.0, w, b);
      return;
    }
    residual(l, b, x, t);
    KokkosBlas::mult(1.0, x, 1.0, w, t);
  }

  static void residual(const Level& l, const Scalars& b, const Scalars& x, const Scalars& t) {
    if (l.finest && l.single.extent(0) > 0)
      return fineResidual(l.a, l.single, b, x, t);
    if (l.finest)
      return fineResidual(l.a, b, x, t);
    Kokkos::deep_copy(t, b);
    KokkosSparse::spmv("N", -1.0, l.a, x, 1.0, t);
  }

  void cycle(int k, const Scalars& b, const Scalars& x) {
    Level& l = _levels[k];
    const int n = l.a.numRows();
    auto t = head(l.t, n);
    if (k + 1 == static_cast<int>(_levels.size())) {
      if (_direct) {
        _coarsest.solve(b, x);
        return;
      }
      for (int s = 0; s < 4 * sweeps; ++s) // a coarsest level too large to factor: smooth it
        sweep(l, b, x, t, s == 0);
      return;
    }
    for (int s = 0; s < sweeps; ++s)
      sweep(l, b, x, t, s == 0);
    residual(l, b, x, t);
    Level& c = _levels[k + 1];
    const int m = c.a.numRows();
    auto bc = head(c.b, m), xc = head(c.x, m);
    KokkosSparse::spmv("N", 1.0, l.r, t, 0.0, bc);
    cycle(k + 1, bc, xc);
    KokkosSparse::spmv("N", 1.0, l.p, xc, 1.0, x);
    for (int s = 0; s < sweeps; ++s)
      sweep(l, b, x, t, false);
  }

  // Why the next set-up builds the hierarchy anew (None: it keeps the coarse levels).
  enum class Cause { None, First, Afresh, Renumbered, Size, Iterations };

  bool _single_values;
  std::vector<Level> _levels;
  CoarsestInverse _coarsest;
  bool _direct = false;
  Cause _rebuild = Cause::None;
  int _fresh_iterations = -1;
  int _followed = 0; // renumberings the hierarchy followed
  int _builds[int(Cause::Iterations) + 1] = {};
  int builds(Cause c) const { return _builds[int(c)]; }
  // The finest level's rows as the hierarchy numbers them now: its prolongator's, which follow
  // the renumberings (the matrix there is the last set-up's until the next one).
  int fineRows() const {
    return _levels.size() > 1 ? _levels[0].p.numRows() : _levels[0].a.numRows();
  }
  double _build_seconds = 0.0;
};

} // namespace detail

PreconditionerModel amgPreconditioner() {
  // Host, against Jacobi (perf/README.md, 2026-12-23, 2 threads on the 2-core machine): 7-12
  // iterations whatever the size (coarse drop 7, hydrostatic 3D 8-12 from 2.3e4 to 7e5
  // particles, 2D tank 10). With the filtered prolongator (2026-12-24, quiet, same machine,
  // docs/data/amg_cost_openmp_2026-12-24/) each costs 3.82, 3.89 and 4.48 Jacobi iterations on
  // the coarse drop and the 3D tank at l0 = 5 and 2.5 mm: 4.0 (4.8 before the filter).
  // CUDA, one H100 with the finest residuals in single precision (2026-12-24, mpsk_bench and
  // runs, docs/data/crater-settled-h100-2026-12-24/): the solve costs 2.60 (study scene) and 2.68
  // ns (4.8e6-particle tank) per particle and iteration over a benchmark's steps, 2.89 over the
  // study scene's 40 ms with its hierarchy set-ups: 2.8 ns, 4.0 Jacobi iterations (0.7 ns). The
  // iterations are flat but not one number: 8.1 (tank), 11.1-13.3 (the impact at R/l0 = 4-8,
  // 11.7 over the study's 40 ms): 10.
  return {"amg",
          [](const Deck&) {
            return RelativeCost{1.0, 4.0, 9.0};
          },
          [](const Deck&) {
            return RelativeCost{1.0, 4.0, 10.0};
          },
          // Four vectors a level, and at the set-up's peak (its products) a multiple of the
          // PPE's bytes: with the filtered prolongator 0.51-0.62 on the 3D tank from 1.2e5 to
          // 1.3e6 particles (Kokkos Kernels 3.4, docs/data/amg_filtered_openmp_2026-12-24.jsonl),
          // 0.15 and 0.49 on the memory tests' 3D and 2D scenes with 3.4, 0.33 and 0.70 with 4.6:
          // 0.9 of them, with a tenth for margin.
          // On a GPU Kokkos Kernels' SpGEMM also holds a memory pool while it multiplies: a chunk
          // per (threads / vector length), each sized by the longest row of the product. With the
          // dense accumulator and the filtered prolongator, on one H100 (270,336 threads,
          // 2026-12-24, docs/data/multigrid-cuda-h100-2026-12-24/) the peak beyond the rest of
          // this estimate was 609 MiB on the memory tests' 3D scene (5.6e3 rows), 242 on the 2D
          // one (3.6e3), 1.1 and 1.9 GiB on the 3D tank at 2.3e4 and 1.2e5, and within 1.4 GiB
          // from 7e5 to 4.8e6: 650 MiB plus 1,000 a decade above 5,563 rows, at most 2,000, 0.4 of
          // it in 2D, scaled by the threads.
          // The finest values in single precision (4 bytes an entry) are made after the set-up's
          // products and are smaller than what those hold: they never add to the peak.
          // A finest level of more than one row block of the Galerkin product holds one block's
          // A P and the running sum: 5.1 and 5.2 bytes a PPE entry beyond the pool at 4.8e6 and
          // 1.0e7 particles (one H200, 2026-12-25, docs/data/tank-scaling-h200-2026-12-25/), 0.39
          // of the whole product's 12 x 1.1: 0.43 with a tenth for margin. Its pool was 4.91 and
          // 4.94 GB there and 5.02 GB at 9.15e6 on one H100 (the same 270,336 threads): 4,800 MiB.
          [](const Deck&, const LinearSystemSize& s) {
            const bool blocked = s.rows > detail::galerkin_rows;
            const double fill = blocked ? 0.43 : 0.9;
            const double pool_mib =
                (s.dim == 3 ? 1.0 : 0.4) *
                (blocked
                     ? 4800.0
                     : std::min(2000.0,
                                650.0 + 1000.0 * std::max(0.0, std::log10(std::max(1.0, s.rows) /
                                                                          5563.0))));
            return (s.rows * 8 * 4 + s.nonzeros * 12 * 1.1 * fill) * s.slack * s.owned +
                   pool_mib * 1048576.0 * s.device_threads / 270336.0;
          },
          [](const PreconditionerSettings& s) -> std::unique_ptr<Preconditioner> {
            return std::make_unique<detail::SmoothedAggregationAmg>(s.single_values);
          }};
}

} // namespace mpsk
