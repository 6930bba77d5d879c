// The lanes that share a CRS row (row_lanes.hpp) give what one thread's loop over the row gives:
// sums and a scan's slots (a compaction in row order), for rows shorter than, as long as and
// longer than a warp's 32 lanes. On a CPU a row has one lane.
#include "mpsk/core/row_lanes.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace mpsk;

// Values exact in binary, so that any order of summation gives the same sum.
KOKKOS_INLINE_FUNCTION double valueAt(int k) {
  return (k % 7) + 0.25 * (k % 3);
}
KOKKOS_INLINE_FUNCTION bool selected(int k) {
  return k % 3 == 0;
}

struct RowProbe {
  Indices off;
  Scalars value, sums;
  Indices picked, counts;

  KOKKOS_INLINE_FUNCTION void operator()(int i, const RowLanes& lanes) const {
    const int first = off(i), n = off(i + 1) - first;
    double sum = 0.0;
    int count = 0;
    lanes.forEach(n, [&](int k) { sum += value(first + k); });
    lanes.scan(n, [&](int k, int& slot, bool final) {
      const bool take = selected(first + k);
      if (take && final) {
        picked(first + slot) = first + k;
        ++count;
      }
      slot += take ? 1 : 0;
    });
    sum = lanes.total(sum);
    count = lanes.total(count);
    lanes.once([&]() {
      sums(i) = sum;
      counts(i) = count;
    });
  }
};

TEST(RowLanes, RowsGiveWhatOneThreadsLoopGives) {
  const std::vector<int> lengths = {0, 1, 5, 31, 32, 33, 64, 100, 257, 3};
  const int rows = static_cast<int>(lengths.size());
  std::vector<int> offsets(rows + 1, 0);
  for (int i = 0; i < rows; ++i)
    offsets[i + 1] = offsets[i] + lengths[i];
  const int total = offsets[rows];
  RowProbe probe{Indices("off", rows + 1), Scalars("value", total), Scalars("sums", rows),
                 Indices("picked", total), Indices("counts", rows)};
  auto ho = Kokkos::create_mirror_view(probe.off);
  auto hv = Kokkos::create_mirror_view(probe.value);
  for (int i = 0; i <= rows; ++i)
    ho(i) = offsets[i];
  for (int k = 0; k < total; ++k)
    hv(k) = valueAt(k);
  Kokkos::deep_copy(probe.off, ho);
  Kokkos::deep_copy(probe.value, hv);
  Kokkos::deep_copy(probe.picked, -1);
  forEachRow("test::RowLanes::probe", rows, probe);

  auto sums = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe.sums);
  auto counts = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe.counts);
  auto picked = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), probe.picked);
  for (int i = 0; i < rows; ++i) {
    double sum = 0.0;
    std::vector<int> take;
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
      sum += valueAt(k);
      if (selected(k))
        take.push_back(k);
    }
    EXPECT_EQ(sums(i), sum) << "row " << i << " of " << lengths[i];
    ASSERT_EQ(counts(i), static_cast<int>(take.size())) << "row " << i;
    for (std::size_t s = 0; s < take.size(); ++s) // in row order, from the row's first slot
      EXPECT_EQ(picked(offsets[i] + s), take[s]) << "row " << i << " slot " << s;
    for (int s = offsets[i] + static_cast<int>(take.size()); s < offsets[i + 1]; ++s)
      EXPECT_EQ(picked(s), -1) << "row " << i << " wrote past its picks";
  }
}

} // namespace
