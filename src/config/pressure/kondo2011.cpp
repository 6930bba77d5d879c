// pressure.source = "kondo2011": Kondo & Koshizuka's (2011) higher-order source, with the
// history of the number density (docs/models.md).
#include "mpsk/config/model_entry.hpp"

#include <sstream>

namespace mpsk {

ModelEntry kondo2011SourceEntry() {
  ModelEntry e{"kondo2011",
               [](DeckSection& s, Deck& d) {
                 d.source_model = SourceModel::Kondo2011;
                 d.kondo_beta = s.real("kondo_beta", 0.9, 0.0, 2.0, true, "Kondo's beta in (0, 2)");
                 d.kondo_gamma =
                     s.real("kondo_gamma", 0.1, 0.0, 4.0, true, "Kondo's gamma in (0, 4)");
                 // Stability of the density-error recurrence e' = (2 - 2b) e + (2b - g - 1) e_prev.
                 const double b = d.kondo_beta, g = d.kondo_gamma;
                 if (!(g < 2 * b && g > 2 * b - 2 && g > 4 * b - 4))
                   s.fail("kondo_gamma",
                          "coefficients with 2 beta - 2 < gamma < 2 beta and gamma > 4 beta - 4 "
                          "(otherwise the density error grows)",
                          s.has("kondo_gamma") ? "kondo_gamma" : "source");
               },
               [](const Deck& d) { return d.source_model == SourceModel::Kondo2011; },
               [](const Deck& d) {
                 std::ostringstream s;
                 s << "kondo2011 source, beta " << d.kondo_beta << ", gamma " << d.kondo_gamma;
                 return s.str();
               }};
  e.tolerated = {"kondo_beta", "kondo_gamma"};
  return e;
}

} // namespace mpsk
