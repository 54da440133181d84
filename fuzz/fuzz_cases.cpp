// libFuzzer target: the collision-case reader (verification/collision_case.hpp), as
// `drumdem collide --cases FILE` uses it. The input is the file's text. A list of cases or an
// InputError is the only allowed outcome; a crash, a sanitizer report, a hang or any other
// exception is a finding. docs/reliability.md: how to run it.
#include <cstdint>
#include <string>

#include "src/error.hpp"
#include "verification/collision_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    drumdem::verification::parse_cases(text, "fuzz input");
  } catch (const drumdem::InputError&) {
  }
  return 0;
}
