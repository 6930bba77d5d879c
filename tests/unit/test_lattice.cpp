// n0 and lambda on the square/cubic lattice against the table of MPS_SPEC.md section 2.
#include "mpsk/core/lattice.hpp"

#include <gtest/gtest.h>

namespace {

struct Row {
  int dim;
  double re;
  double n0, lambda;
  int neighbours;
};

TEST(Lattice, MatchesSpecTable) {
  const Row table[] = {{2, 2.1, 6.539697, 1.388351, 12},
                       {2, 3.1, 18.976417, 2.448472, 28},
                       {2, 4.0, 35.609223, 3.707100, 44},
                       {3, 2.1, 14.418575, 1.701738, 32},
                       {3, 3.1, 54.321209, 3.243422, 122}};
  for (const double l0 : {1.0, 2e-4}) {
    for (const Row& r : table) {
      const auto k = mpsk::latticeConstants(r.dim, r.re, l0);
      SCOPED_TRACE(testing::Message() << r.dim << "D re=" << r.re << " l0=" << l0);
      EXPECT_NEAR(k.n0, r.n0, 1e-6); // the table's 6 decimals
      EXPECT_NEAR(k.lambda / (l0 * l0), r.lambda, 1e-6);
      EXPECT_EQ(k.neighbours, r.neighbours);
      EXPECT_DOUBLE_EQ(k.re, r.re * l0);
    }
  }
}

} // namespace
