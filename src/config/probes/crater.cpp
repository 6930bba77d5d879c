// [probes.crater]: the crater depth under an impact axis (crater.csv), the drop-impact scene's
// measured quantity.
#include "mpsk/config/model_entry.hpp"

#include <sstream>

namespace mpsk {

ModelEntry craterEntry() {
  return {"crater",
          [](DeckSection& s, Deck& d) {
            if (!s.has("crater"))
              return;
            DeckSection c = s.sub("crater");
            CraterProbeSettings p;
            const auto axis =
                c.vector("axis", d.dim - 1, "the horizontal coordinates of the impact axis");
            if (!axis)
              c.missing("axis", "the horizontal coordinates of the impact axis");
            p.axis = *axis;
            p.radius = c.real("radius", 2.0 * d.l0, 0.0, 1e3, true,
                              "the probe radius around the axis in m, > 0");
            p.surface_level = c.optionalReal("surface_level", -1e9, 1e9, false,
                                             "the height of the initial free surface in m");
            c.finish();
            d.crater = p;
          },
          [](const Deck& d) { return d.crater.has_value(); },
          [](const Deck& d) {
            std::ostringstream s;
            s << "crater(axis";
            for (int k = 0; k + 1 < d.dim; ++k)
              s << (k ? ", " : " ") << d.crater->axis[k];
            s << ", radius " << (d.crater->radius > 0.0 ? d.crater->radius : 2.0 * d.l0)
              << " m; crater.csv)";
            return s.str();
          }};
}

} // namespace mpsk
