#pragma once
// Where a run starts: a deck's scene or a checkpoint, on one rank or cut into slabs over several.
#include "mpsk/config/deck.hpp"
#include "mpsk/io/checkpoint.hpp"
#include "mpsk/run/run_loop.hpp"

namespace mpsk {

// Runs a deck of either dimension.
RunSummary runDeck(const Deck& deck, const RunOptions& options);
// Continues the run saved in `c`; `deck` is the checkpoint's deck (with any new overrides). The
// particle arrays of `c` are dropped once restored.
RunSummary restartRun(const Deck& deck, Checkpoint c, const RunOptions& options);

} // namespace mpsk
