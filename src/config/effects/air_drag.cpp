// [effects.air_drag]: drag of still air on free-surface particles (MPS_SPEC.md section 6).
#include "mpsk/config/model_entry.hpp"

namespace mpsk {

ModelEntry airDragEntry() {
  return {"air_drag",
          [](DeckSection& s, Deck& d) {
            if (!s.has("air_drag"))
              return;
            DeckSection ad = s.sub("air_drag");
            AirDragSettings a;
            a.density = ad.real("density", 1.2, 0.0, 1e4, true, "the air density in kg/m^3, > 0");
            a.viscosity =
                ad.real("viscosity", 1.8e-5, 0.0, 1e3, true, "the air viscosity in Pa s, > 0");
            a.length =
                ad.real("length", std::nullopt, 0.0, 1e3, true,
                        "the reference diameter of the drag law in m (the drop diameter), > 0");
            ad.finish();
            d.air_drag = a;
          },
          [](const Deck& d) { return d.air_drag.has_value(); },
          [](const Deck&) { return std::string("air_drag"); }};
}

} // namespace mpsk
