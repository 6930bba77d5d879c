#include "mpsk/boundary/boundary.hpp"

#include "mpsk/boundary/mesh_wall_guard.hpp"
#include "mpsk/boundary/wall_guard.hpp"
#include "mpsk/config/registry.hpp"

namespace mpsk {

// Each maker is defined next to its boundary, in its own file.
template <int Dim> std::unique_ptr<Boundary<Dim>> makePeriodicAxes(const Deck&); // periodic_axes
template <int Dim> std::unique_ptr<Boundary<Dim>> makeOutflow(const Deck&);      // outflow.cpp

namespace {

template <int Dim> std::unique_ptr<Boundary<Dim>> makeTankWalls(const Deck& d) {
  return std::make_unique<WallGuard<Dim>>(d.tanks, d.l0,
                                          d.collision ? d.collision->restitution : 0.0, d.periodic);
}

template <int Dim> std::unique_ptr<Boundary<Dim>> makeStlWalls(const Deck& d) {
  return std::make_unique<MeshWallGuard<Dim>>(d, d.collision ? d.collision->restitution : 0.0);
}

template <int Dim> using BoundaryMaker = std::unique_ptr<Boundary<Dim>> (*)(const Deck&);

struct BoundaryModel {
  const char* name;
  bool (*enabled)(const Deck&);
  std::string (*describe)(const Deck&);
  BoundaryMaker<2> make2;
  BoundaryMaker<3> make3;
};

bool anyPeriodic(const Deck& d) {
  for (int k = 0; k < d.dim; ++k)
    if (d.periodic[k])
      return true;
  return false;
}

const std::vector<BoundaryModel>& boundaryModels() {
  static const std::vector<BoundaryModel> models = {
      {"periodic_axes", anyPeriodic,
       [](const Deck& d) {
         std::string axes;
         for (int k = 0; k < d.dim; ++k)
           if (d.periodic[k])
             axes += "xyz"[k];
         return "periodic_axes(" + axes + ")";
       },
       makePeriodicAxes<2>, makePeriodicAxes<3>},
      {"outflow", [](const Deck& d) { return d.remove_escaped; },
       [](const Deck&) { return std::string("outflow(fluid leaving the domain is removed)"); },
       makeOutflow<2>, makeOutflow<3>},
      {"tank_walls", [](const Deck& d) { return !d.tanks.empty(); },
       [](const Deck& d) {
         return "tank_walls(" + std::to_string(d.tanks.size()) +
                (d.tanks.size() == 1 ? " tank)" : " tanks)");
       },
       makeTankWalls<2>, makeTankWalls<3>},
      {"stl_walls", [](const Deck& d) { return !d.wall_meshes.empty(); },
       [](const Deck& d) {
         return "stl_walls(" + std::to_string(d.wall_meshes.size()) +
                (d.wall_meshes.size() == 1 ? " surface)" : " surfaces)");
       },
       makeStlWalls<2>, makeStlWalls<3>},
  };
  return models;
}

} // namespace

template <int Dim> std::vector<std::unique_ptr<Boundary<Dim>>> makeBoundaries(const Deck& deck) {
  return makeEnabled<Dim>(boundaryModels(), deck);
}

std::string describeBoundaries(const Deck& deck) {
  return describeEnabled(boundaryModels(), deck, "none");
}

template std::vector<std::unique_ptr<Boundary<2>>> makeBoundaries<2>(const Deck&);
template std::vector<std::unique_ptr<Boundary<3>>> makeBoundaries<3>(const Deck&);

} // namespace mpsk
