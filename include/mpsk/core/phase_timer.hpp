#pragma once
// Wall time per phase of a step. Each phase boundary fences the device, so a phase is charged
// for its own kernels and not for asynchronous work launched before it.
#include <Kokkos_Core.hpp>

#include <array>
#include <chrono>

namespace mpsk {

enum class Phase { Neighbours, Explicit, Assembly, Solve, Update, Output };
constexpr int PhaseCount = 6;

inline const char* phaseName(Phase p) {
  constexpr const char* names[PhaseCount] = {"neighbours", "explicit", "assembly",
                                             "solve",      "update",   "output"};
  return names[static_cast<int>(p)];
}

class PhaseTimes {
public:
  using Clock = std::chrono::steady_clock;

  // Charges the time from construction to destruction to one phase.
  class Scope {
  public:
    Scope(PhaseTimes& t, Phase p) : _t(t), _p(p) {
      Kokkos::fence();
      _start = Clock::now();
    }
    ~Scope() {
      Kokkos::fence();
      _t._seconds[static_cast<int>(_p)] +=
          std::chrono::duration<double>(Clock::now() - _start).count();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    PhaseTimes& _t;
    Phase _p;
    Clock::time_point _start;
  };

  Scope scope(Phase p) { return Scope(*this, p); }
  double seconds(Phase p) const { return _seconds[static_cast<int>(p)]; }
  double total() const {
    double s = 0.0;
    for (double x : _seconds)
      s += x;
    return s;
  }
  void reset() { _seconds.fill(0.0); }

private:
  std::array<double, PhaseCount> _seconds{};
};

} // namespace mpsk
