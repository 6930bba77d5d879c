// [effects] viscosity = true, or { wall = "fixed" | "mirror" }: the MPS Laplacian of velocity
// with fluid.viscosity, and the velocity it gives walls (at rest, or mirrored: no-slip faces).
#include "mpsk/config/model_entry.hpp"
#include "mpsk/config/time_step_limits.hpp"

#include <cstdio>

namespace mpsk {

ModelEntry viscosityEntry() {
  ModelEntry e{
      "viscosity",
      [](DeckSection& s, Deck& d) {
        const DeckSection::Kind kind = s.kind("viscosity");
        if (kind == DeckSection::Kind::Table) {
          DeckSection v = s.sub("viscosity");
          d.viscosity_enabled = true;
          d.viscous_wall = v.choice("wall", "fixed", {"fixed", "mirror"}) == "mirror"
                               ? Deck::WallVelocity::Mirror
                               : Deck::WallVelocity::Fixed;
          v.finish();
        } else if (kind != DeckSection::Kind::Absent && kind != DeckSection::Kind::Boolean) {
          s.fail("viscosity", "true, false or a table {wall = \"fixed\" or \"mirror\"}");
        } else {
          d.viscosity_enabled = s.boolean("viscosity", false);
        }
        if (d.viscosity_enabled && !(d.viscosity > 0.0))
          throw DeckError(d.source + ": effects.viscosity = true needs fluid.viscosity > 0");
      },
      [](const Deck& d) { return d.viscosity_enabled; },
      [](const Deck& d) {
        return std::string(d.viscous_wall == Deck::WallVelocity::Mirror
                               ? "viscosity(mirrored no-slip walls)"
                               : "viscosity");
      }};
  e.timeStepLimit = [](const Deck& d) {
    return viscousTimeStep(d.diffusion_number, d.l0, d.viscosity / d.density);
  };
  e.limit_name = "viscous";
  e.limitBasis = [](const Deck& d) {
    char b[64];
    std::snprintf(b, sizeof b, "diffusion number %.2g", d.diffusion_number);
    return std::string(b);
  };
  // Mirrored walls: every particle's distance to its tank face.
  e.bytesPerParticle = [](const Deck& d) {
    return d.viscous_wall == Deck::WallVelocity::Mirror ? 8.0 : 0.0;
  };
  return e;
}

} // namespace mpsk
