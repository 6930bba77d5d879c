// pressure.source = "standard": Koshizuka & Oka's density-deviation source, relaxed by gamma.
#include "mpsk/config/model_entry.hpp"

#include <sstream>

namespace mpsk {

ModelEntry standardSourceEntry() {
  ModelEntry e{"standard",
               [](DeckSection& s, Deck& d) {
                 d.source_model = SourceModel::Standard;
                 d.gamma =
                     s.real("gamma", 0.2, 0.0, 1.0, true, "the source relaxation gamma in (0, 1]");
               },
               [](const Deck& d) { return d.source_model == SourceModel::Standard; },
               [](const Deck& d) {
                 std::ostringstream s;
                 s << "standard source, gamma " << d.gamma;
                 return s.str();
               }};
  e.tolerated = {"gamma"};
  return e;
}

} // namespace mpsk
