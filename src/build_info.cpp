// The build's identity (build_info.hpp): the commit from the header cmake/build_info.cmake writes at
// every build, the rest from the configuration (src/CMakeLists.txt).
#include "src/build_info.hpp"

#include "drumdem_build_commit.hpp"

namespace drumdem {

const BuildInfo& build_info() {
  static const BuildInfo info{DRUMDEM_VERSION,  DRUMDEM_GIT_COMMIT, DRUMDEM_GIT_DIRTY,
                              DRUMDEM_COMPILER, DRUMDEM_BUILD_TYPE, DRUMDEM_BUILD_FLAGS};
  return info;
}

std::string build_description() {
  const BuildInfo& b = build_info();
  return "drumdem " + b.version + " (commit " + b.commit + (b.dirty ? " with local changes" : "") + ", " + b.compiler +
         ", " + b.build_type + ", " + b.flags + ")";
}

nlohmann::json build_json() {
  const BuildInfo& b = build_info();
  return {{"version", b.version},   {"commit", b.commit},         {"dirty", b.dirty},
          {"compiler", b.compiler}, {"build_type", b.build_type}, {"flags", b.flags}};
}

}  // namespace drumdem
