#pragma once
// The band a drop-impact crater's maximum depth must fall in at a given resolution, derived from
// the measurement and the project's convergence study rather than from the run under test
// (tests/regression/test_droplet_impact.cpp, tests/stability/test_stability.cpp).
//
// Reference: the measured maximum depth of the study scene, 4.115 mm (../shared/MPS_SPEC.md; the
// study states no uncertainty, so the band is the discretisation error alone).
// Convergence estimate: every run of the study scene at R/l0 >= 3 with the current crater probe
// (docs/validation.md), at dt = 5e-5 s (Courant 0.3-0.8 at impact, so they carry the time error of
// the study's Courant number too), error against 4.115 mm:
//   R/l0 = 3: 3.72 mm, -9.6 % (2 CPU cores, 2026-12-15, 7999be2)
//   R/l0 = 4: 3.831 mm, -6.9 % (2 CPU cores, 2026-12-18, 03bad03); 3.714 mm, -9.7 % (H100,
//             2026-12-22, 89f0dbf, docs/data/crater-fill-volume-h100-2026-12-22)
//   R/l0 = 5: 4.511 mm, +9.6 % (2 CPU cores, 2026-12-18, 64ba9ad); 4.408 mm, +7.1 % (H200,
//             2026-12-20, babf219, ../shared/data/crater-h200-2026-12-20)
//   R/l0 = 6: 4.296 mm, +4.4 %; R/l0 = 8: 4.258 mm, +3.5 % (H200, 2026-12-20, babf219)
// An envelope, not a fit: one constant C bounds every magnitude, |e| <= C l0 / R, C = 0.481 set by
// the CPU's R/l0 = 5 run (the others: 0.29, 0.28-0.39, 0.36, 0.26, 0.28). First order is the lowest
// credible order here (the three-point fit's p = 7, docs/validation.md, is not credible and would
// give a narrower band); the Richardson limit of R/l0 = 6 and 8 with p = 1, 4.144 mm, lies within
// 0.7 % of the measurement. The sign changes between R/l0 = 4 and 5, so the band is symmetric. The
// coarse deck's own run (R/l0 = 2) is not among the points.
#include <cmath>

namespace mpsk::test {

struct CraterBand {
  double lower_mm, upper_mm, relative;
};

inline constexpr double measured_crater_mm = 4.115;
// The envelope's constant from the point that sets it: R/l0 = 5, 4.511 mm.
inline const double crater_error_constant = std::abs(4.511 / measured_crater_mm - 1.0) * 5.0;

// The band at drop radius over particle spacing R/l0.
inline CraterBand craterBand(double radius_over_l0) {
  const double e = crater_error_constant / radius_over_l0;
  return {measured_crater_mm * (1.0 - e), measured_crater_mm * (1.0 + e), e};
}

} // namespace mpsk::test
