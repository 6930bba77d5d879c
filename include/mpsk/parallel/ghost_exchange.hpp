#pragma once
// The one view of a domain decomposition that kernels and solvers see: owned rows, ghost refreshes
// and sums over ranks (a build without MPI never makes one; include/mpsk/parallel/halo.hpp does).
#include "mpsk/core/types.hpp"

namespace mpsk {

// What the PPE and its solver need of a decomposition: how many rows a rank owns and ghost values
// taken from their owners.
class GhostExchange {
public:
  virtual ~GhostExchange() = default;
  virtual int owned() const = 0;
  // Ghost entries (index >= owned) take their owners' values.
  virtual void refresh(const Indices& v) const = 0;
  virtual void refresh(const Scalars& v) const = 0;
  virtual void refresh(const Vectors<2>& v) const = 0;
  virtual void refresh(const Vectors<3>& v) const = 0;
  // Host values indexed like the particles (owned then ghosts), in place.
  virtual void refreshHost(double* v) const = 0;
  // The sum and the minimum over every rank.
  virtual long sum(long v) const = 0;
  virtual double sum(double v) const = 0;
  virtual double min(double v) const = 0;
};

} // namespace mpsk
