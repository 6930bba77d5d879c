// [effects] gravity = [gx, gy(, gz)]: a uniform body force.
#include "mpsk/config/model_entry.hpp"

namespace mpsk {

ModelEntry gravityEntry() {
  return {"gravity",
          [](DeckSection& s, Deck& d) {
            d.gravity = s.vector("gravity", d.dim, "the gravitational acceleration in m/s^2");
          },
          [](const Deck& d) { return d.gravity.has_value(); },
          [](const Deck& d) { return "gravity" + vectorText(*d.gravity, d.dim); }};
}

} // namespace mpsk
