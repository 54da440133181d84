#pragma once
// What build of drumdem this is: its version, the git commit it was built from (and whether the
// tracked sources differed from it), the compiler and the flags. `drumdem --version` prints it and
// every summary.json and sweep-point.json attempt records it, so a number can be traced to the
// code that made it.
#include <nlohmann/json.hpp>
#include <string>

namespace drumdem {

struct BuildInfo {
  std::string version;     // the project's (CMakeLists.txt)
  std::string commit;      // git rev-parse --short=12 HEAD at build time; "unknown" outside a checkout
  bool dirty = false;      // tracked files differed from that commit
  std::string compiler;    // e.g. "GNU 12.2.0"
  std::string build_type;  // e.g. "Release"
  std::string flags;       // the optimisation and CPU flags, e.g. "-O3 -DNDEBUG -march=native"
};

const BuildInfo& build_info();
// One line: "drumdem 0.1.0 (commit 0123456789ab, GNU 12.2.0, Release, -O3 -DNDEBUG -march=native)".
std::string build_description();
// {"version", "commit", "dirty", "compiler", "build_type", "flags"}.
nlohmann::json build_json();

}  // namespace drumdem
