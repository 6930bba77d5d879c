// pressure.source = "mixed": divergence of u* with a density-error correction over a physical
// relaxation time (gamma = dt / tau), or a fixed gamma when given.
#include "mpsk/config/model_entry.hpp"

#include <sstream>

namespace mpsk {

ModelEntry mixedSourceEntry() {
  ModelEntry e{"mixed",
               [](DeckSection& s, Deck& d) {
                 d.source_model = SourceModel::Mixed;
                 d.gamma =
                     s.real("gamma", 0.2, 0.0, 1.0, true, "the source relaxation gamma in (0, 1]");
                 // A physical time, so that a smaller dt does not stiffen the correction.
                 if (s.has("relaxation_time") && s.has("gamma"))
                   s.fail("relaxation_time", "either gamma or relaxation_time, not both");
                 if (!s.has("gamma"))
                   d.relaxation_time = s.real("relaxation_time", 0.2, 0.0, 1e6, true,
                                              "the density relaxation time in s, > 0");
               },
               [](const Deck& d) { return d.source_model == SourceModel::Mixed; },
               [](const Deck& d) {
                 std::ostringstream s;
                 s << "mixed source, ";
                 if (d.relaxation_time > 0.0)
                   s << "gamma = dt / " << d.relaxation_time << " s";
                 else
                   s << "gamma " << d.gamma;
                 return s.str();
               }};
  e.keys = {"relaxation_time"};
  e.tolerated = {"gamma"};
  return e;
}

} // namespace mpsk
