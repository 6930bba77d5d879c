#pragma once
// Bytes held in the device memory space, counted by Kokkos Tools allocation callbacks: what a
// scene really allocates, to hold `mpsk check`'s estimate against. One meter at a time.
#include "mpsk/core/types.hpp"

#include <Kokkos_Core.hpp>

#include <cstdint>
#include <cstring>
#include <map>
#include <string>

namespace mpsk {

class DeviceMemoryMeter {
public:
  DeviceMemoryMeter() {
    state() = {};
    namespace kt = Kokkos::Tools::Experimental;
    kt::set_allocate_data_callback(&onAllocate);
    kt::set_deallocate_data_callback(&onDeallocate);
  }
  ~DeviceMemoryMeter() {
    namespace kt = Kokkos::Tools::Experimental;
    kt::set_allocate_data_callback(nullptr);
    kt::set_deallocate_data_callback(nullptr);
  }
  DeviceMemoryMeter(const DeviceMemoryMeter&) = delete;
  DeviceMemoryMeter& operator=(const DeviceMemoryMeter&) = delete;

  // Net bytes allocated since the meter was installed (negative if earlier data was freed).
  double currentBytes() const { return double(state().current); }
  double peakBytes() const { return double(state().peak); }
  // Live bytes per allocation label (what the memory is made of).
  const std::map<std::string, std::int64_t>& bytesByLabel() const { return state().by_label; }
  // The same at the peak: what the largest footprint was made of.
  const std::map<std::string, std::int64_t>& peakBytesByLabel() const { return state().at_peak; }

private:
  struct State {
    std::int64_t current = 0, peak = 0;
    std::map<std::string, std::int64_t> by_label, at_peak;
  };
  static State& state() {
    static State s;
    return s;
  }
  static bool isDevice(const Kokkos::Profiling::SpaceHandle& h) {
    return std::strcmp(h.name, MemSpace::name()) == 0;
  }
  static void onAllocate(Kokkos::Profiling::SpaceHandle h, const char* label, const void*,
                         std::uint64_t size) {
    if (!isDevice(h))
      return;
    State& s = state();
    s.current += std::int64_t(size);
    s.by_label[label] += std::int64_t(size);
    if (s.current > s.peak) {
      s.peak = s.current;
      s.at_peak = s.by_label;
    }
  }
  static void onDeallocate(Kokkos::Profiling::SpaceHandle h, const char* label, const void*,
                           std::uint64_t size) {
    if (!isDevice(h))
      return;
    state().current -= std::int64_t(size);
    auto& live = state().by_label[label];
    live -= std::int64_t(size);
    if (live == 0)
      state().by_label.erase(label);
  }
};

} // namespace mpsk
