// [effects] collision = true, or { distance, restitution }: pairs closer than the distance
// bounce apart (a velocity correction the step applies after the forces, not a force).
#include "mpsk/config/model_entry.hpp"

namespace mpsk {

ModelEntry collisionEntry() {
  ModelEntry e{"collision",
               [](DeckSection& s, Deck& d) {
                 const DeckSection::Kind kind = s.kind("collision");
                 if (kind == DeckSection::Kind::Absent)
                   return;
                 if (kind == DeckSection::Kind::Boolean) {
                   if (s.boolean("collision", false))
                     d.collision = CollisionSettings{};
                 } else if (kind == DeckSection::Kind::Table) {
                   DeckSection c = s.sub("collision");
                   CollisionSettings cs;
                   cs.distance = c.real("distance", 0.5, 0.0, 1.0, true,
                                        "the collision distance in units of l0, in (0, 1]");
                   cs.restitution =
                       c.real("restitution", 0.2, 0.0, 1.0, false, "a restitution in [0, 1]");
                   c.finish();
                   d.collision = cs;
                 } else {
                   s.fail("collision", "true, false or a table {distance, restitution}");
                 }
               },
               [](const Deck& d) { return d.collision.has_value(); },
               [](const Deck&) { return std::string("collision"); }};
  e.bytesPerParticle = [](const Deck& d) { return 8.0 * d.dim; }; // velocities before the pass
  return e;
}

} // namespace mpsk
