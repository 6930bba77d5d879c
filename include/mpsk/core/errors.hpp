#pragma once
// Exit codes of the mpsk binary and the error that carries one out of a run.
#include <stdexcept>
#include <string>

namespace mpsk {

enum ExitCode : int {
  ExitOk = 0,
  ExitUsage = 1,      // command line
  ExitDeck = 2,       // deck invalid: nothing ran
  ExitUnstable = 3,   // NaN/Inf or runaway speed
  ExitSolver = 4,     // pressure solve did not converge (on_failure = "stop")
  ExitLeftDomain = 5, // a particle left the domain box
  ExitOutput = 6,     // results could not be written
  ExitInternal = 7,
  ExitInterrupted = 8, // SIGINT/SIGTERM: the step finished, a checkpoint was written
};

class RunError : public std::runtime_error {
public:
  RunError(ExitCode code, const std::string& what) : std::runtime_error(what), _code(code) {}
  ExitCode code() const { return _code; }

private:
  ExitCode _code;
};

} // namespace mpsk
