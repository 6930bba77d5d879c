#pragma once
// Frames out of a simulation: the output contract's fields (the `Framed` fields of the particle
// table) and the deck's extra fields, at the current positions.
#include "mpsk/io/output.hpp"
#include "mpsk/stepping/simulation.hpp"

#include <string>

namespace mpsk {

// Rebuilds neighbours and number density at the current positions and copies a frame out; on
// several ranks collective: rank 0 gets the whole scene in seed order, or with per-rank frames
// each rank its piece.
template <int Dim> FrameData takeFrame(Simulation<Dim>& sim);

// This rank's piece of frame `index` (output.frames = "per_rank"); rank 0 lists the frame.
template <int Dim>
void writeFramePiece(const Simulation<Dim>& sim, const FrameData& f, int index,
                     const std::string& directory, FrameSeries* series);

} // namespace mpsk
