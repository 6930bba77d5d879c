#pragma once
// Runs the mpsk binary on a shipped deck and reads its frames back.
#include "mpsk/output.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace mpsk::test {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  fs::path directory;
  std::vector<fs::path> frames;
};

// Compiled-in locations, overridable from the environment (a build carried to another machine).
inline std::string setting(const char* env, const char* fallback) {
  const char* v = std::getenv(env);
  return v && *v ? v : fallback;
}

inline RunResult runDeck(const std::string& deck, const std::string& name,
                         const std::string& extra = "") {
  RunResult r;
  r.directory = fs::path(setting("MPSK_WORK_DIR", MPSK_WORK_DIR)) / name;
  fs::remove_all(r.directory);
  fs::create_directories(r.directory);
  const std::string cmd = "\"" + setting("MPSK_BINARY", MPSK_BINARY) + "\" run \"" +
                          setting("MPSK_SOURCE_DIR", MPSK_SOURCE_DIR) + "/" + deck + "\" -o \"" +
                          r.directory.string() + "\" --set output.progress_interval=0 " + extra +
                          " > \"" + (r.directory / "log.txt").string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  for (const auto& e : fs::directory_iterator(r.directory))
    if (e.path().extension() == ".h5")
      r.frames.push_back(e.path());
  std::sort(r.frames.begin(), r.frames.end());
  return r;
}

inline std::string logOf(const RunResult& r) {
  std::ifstream in(r.directory / "log.txt");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace mpsk::test
