#include "mpsk/physics/force_registry.hpp"

#include "mpsk/config/registry.hpp"
#include "mpsk/physics/surface_curvature.hpp"

#include <cstdio>

namespace mpsk {

namespace {

template <int Dim>
std::unique_ptr<ForceEffect<Dim>> makeGravity(const Deck& d, const LatticeConstants&) {
  return std::make_unique<Gravity<Dim>>(*d.gravity);
}

double viscousLimit(const Deck& d) {
  return d.diffusion_number * d.l0 * d.l0 * d.density / d.viscosity;
}
template <int Dim>
std::unique_ptr<ForceEffect<Dim>> makeViscosity(const Deck& d, const LatticeConstants& lap) {
  const double nu = d.viscosity / d.density;
  if (d.viscous_wall == Deck::WallVelocity::Mirror) // no-slip walls: the tanks' faces
    return std::make_unique<Viscosity<Dim>>(lap, d.l0, nu, d.diffusion_number, d.tanks, d.periodic);
  return std::make_unique<Viscosity<Dim>>(lap, d.l0, nu, d.diffusion_number);
}

bool curvatureModel(const Deck& d) {
  return d.surface_tension->model == SurfaceTensionSettings::Model::Curvature;
}
template <int Dim>
std::unique_ptr<ForceEffect<Dim>> makeSurfaceTension(const Deck& d, const LatticeConstants&) {
  if (curvatureModel(d))
    return std::make_unique<SurfaceCurvature<Dim>>(
        *d.surface_tension, d.l0, d.density,
        GradientChoice{latticeConstants(Dim, d.re_gradient, d.l0), d.gradient_minimum,
                       d.gradient == GradientModel::Iribe, d.iribe_min_det});
  return std::make_unique<SurfaceTension<Dim>>(*d.surface_tension, d.l0, d.density);
}

template <int Dim>
std::unique_ptr<ForceEffect<Dim>> makeAirDrag(const Deck& d, const LatticeConstants&) {
  return std::make_unique<AirDrag<Dim>>(
      *d.air_drag, latticeConstants(Dim, d.re_number_density, d.l0), d.l0, d.density);
}

double nothing(const Deck&) {
  return 0.0;
}

} // namespace

const std::vector<ForceEffectModel>& forceEffectModels() {
  static const std::vector<ForceEffectModel> models = {
      {"gravity", [](const Deck& d) { return d.gravity.has_value(); },
       [](const Deck& d) { return "gravity" + vectorText(*d.gravity, d.dim); }, nullptr, "",
       nullptr, nothing, makeGravity<2>, makeGravity<3>},
      {"viscosity", [](const Deck& d) { return d.viscosity_enabled; },
       [](const Deck& d) {
         return std::string(d.viscous_wall == Deck::WallVelocity::Mirror
                                ? "viscosity(mirrored no-slip walls)"
                                : "viscosity");
       },
       viscousLimit, "viscous",
       [](const Deck& d) {
         char b[64];
         std::snprintf(b, sizeof b, "diffusion number %.2g", d.diffusion_number);
         return std::string(b);
       },
       // Mirrored walls: every particle's distance to its tank face.
       [](const Deck& d) { return d.viscous_wall == Deck::WallVelocity::Mirror ? 8.0 : 0.0; },
       makeViscosity<2>, makeViscosity<3>},
      {"surface_tension", [](const Deck& d) { return d.surface_tension.has_value(); },
       [](const Deck& d) {
         return "surface_tension(" + std::string(curvatureModel(d) ? "curvature" : "kondo2007") +
                ", sigma " + std::to_string(d.surface_tension->sigma) + " N/m)";
       },
       [](const Deck& d) { return capillaryTimeStep(d.density, d.l0, d.surface_tension->sigma); },
       "capillary", [](const Deck&) { return std::string("sqrt(rho l0^3 / (2 pi sigma))"); },
       // The curvature model: colour, its gradient norm and normal, curvature.
       [](const Deck& d) { return curvatureModel(d) ? 8.0 * (d.dim + 3) : 0.0; },
       makeSurfaceTension<2>, makeSurfaceTension<3>},
      {"air_drag", [](const Deck& d) { return d.air_drag.has_value(); },
       [](const Deck&) { return std::string("air_drag"); }, nullptr, "", nullptr, nothing,
       makeAirDrag<2>, makeAirDrag<3>},
  };
  return models;
}

template <int Dim>
std::vector<std::unique_ptr<ForceEffect<Dim>>> makeForceEffects(const Deck& deck,
                                                                const LatticeConstants& lap) {
  return makeEnabled<Dim>(forceEffectModels(), deck, lap);
}

template std::vector<std::unique_ptr<ForceEffect<2>>> makeForceEffects<2>(const Deck&,
                                                                          const LatticeConstants&);
template std::vector<std::unique_ptr<ForceEffect<3>>> makeForceEffects<3>(const Deck&,
                                                                          const LatticeConstants&);

} // namespace mpsk
