#pragma once
#define MPSK_VERSION "0.1.0"

namespace mpsk {
// The commit the binary was built from (`git describe --always --dirty`), or "unknown".
const char* buildCommit();
} // namespace mpsk
