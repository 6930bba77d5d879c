#include "mpsk/run/frames.hpp"

#include "mpsk/core/operators.hpp"
#include "mpsk/core/weight.hpp"
#include "mpsk/parallel/runtime.hpp"

#include <Kokkos_Core.hpp>

#include <filesystem>

namespace mpsk {

template <int Dim> FrameData takeFrame(Simulation<Dim>& sim) {
  sim.buildNeighbours();
  auto& p = sim.particles();
  const LatticeConstants& nd = sim.numberDensityConstants();
  numberDensity(p, sim.neighbours().list(), Weight(nd.re, sim.deck().l0), p.number_density);
  FrameData f;
  f.dim = Dim;
  f.step = sim.stepIndex();
  f.time = sim.time();
  f.l0 = sim.deck().l0;
  const int n = p.owned;
  p.forEachField([&](const char* name, const auto& v, unsigned roles) {
    if (roles & Framed)
      f.setContractField(name, hostCopy(v, n));
  });
  for (const auto& name : sim.deck().extra_fields) {
    FrameData::Extra e{name, std::vector<double>(n)};
    if (name == "free_surface") { // the flags of the last pressure solve
      auto s = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.free_surface);
      for (int i = 0; i < n; ++i)
        e.values[i] = s(i);
    } else if (name == "neighbour_count") {
      auto off =
          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sim.neighbours().list().offsets);
      for (int i = 0; i < n; ++i)
        e.values[i] = off(i + 1) - off(i);
    }
    f.extras.push_back(std::move(e));
  }
  if (sim.halo() && sim.deck().per_rank_frames) { // this rank's piece, with what orders the pieces
    f.extras.push_back({"seed_index", hostCopy(p.id, n)});
    return f;
  }
  if (sim.halo())
    return sim.halo()->gather(f, p.id); // rank 0 writes the whole scene, in seed order
  return f;
}

template <int Dim>
void writeFramePiece(const Simulation<Dim>& sim, const FrameData& f, int index,
                     const std::string& directory, FrameSeries* series) {
  const int rank = Runtime::rank();
  writeFrameHdf5((std::filesystem::path(directory) / framePieceName(index, rank)).string(), f);
  const std::vector<long> counts = sim.halo()->gatherCounts(long(f.count())); // after every write
  if (!series)
    return;
  std::vector<FrameSeries::Piece> pieces;
  for (int r = 0; r < int(counts.size()); ++r)
    pieces.push_back({framePieceName(index, r), std::size_t(counts[r])});
  std::vector<std::string> extras;
  for (const auto& e : f.extras)
    extras.push_back(e.name);
  series->addPieces(f.time, Dim, pieces, extras);
}

template FrameData takeFrame(Simulation<2>&);
template FrameData takeFrame(Simulation<3>&);
template void writeFramePiece(const Simulation<2>&, const FrameData&, int, const std::string&,
                              FrameSeries*);
template void writeFramePiece(const Simulation<3>&, const FrameData&, int, const std::string&,
                              FrameSeries*);

} // namespace mpsk
