#pragma once
// A probe: a time series of the flow that the run loop writes to its own CSV file (columns time,
// step, then the probe's) at every frame or at its own interval, and that may follow the run
// between rows. The deck's
// probes are made by makeProbes (src/probes/probe_registry.cpp, one line each), in the order of
// their files; a probe absent from the deck is not made: nothing allocated or launched.
#include "mpsk/config/deck.hpp"
#include "mpsk/io/checkpoint.hpp"
#include "mpsk/stepping/simulation.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mpsk {

template <int Dim> class Probe {
public:
  virtual ~Probe() = default;
  virtual std::string file() const = 0;                 // in the output directory
  virtual std::vector<std::string> columns() const = 0; // after "time" and "step"
  // Simulated seconds between its rows: < 0 at every frame, 0 after every step.
  virtual double interval() const { return -1.0; }
  // A fresh run's initial state, and the state after each step: what the probe follows between
  // frames (collective on a decomposed run).
  virtual void begin(const Simulation<Dim>&) {}
  virtual void afterStep(const Simulation<Dim>&) {}
  // The row at a frame (after the frame was taken) or at its interval (collective; rank 0 writes
  // it). Empty: no row.
  virtual std::vector<double> row(const Simulation<Dim>&) = 0;
  // What a checkpoint carries of the probe, and its lines in the run's summary (empty: none;
  // several separated by '\n').
  virtual void save(Checkpoint&) const {}
  virtual void restore(const Checkpoint&) {}
  virtual std::string summary() const { return {}; }
};

template <int Dim> std::vector<std::unique_ptr<Probe<Dim>>> makeProbes(const Deck& deck);

// `mpsk check`'s words for the deck's probes and their files.
std::string describeProbes(const Deck& deck);

} // namespace mpsk
