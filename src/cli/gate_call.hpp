#pragma once
// The gate as `drumdem run` and `drumdem verify` call it: a scene that misses is refused with an
// InputError (exit 2) naming the step, the failing numbers and the recommended step.
#include <string>

#include "src/drum/scene.hpp"
#include "verification/gate.hpp"

namespace drumdem::cli {

[[noreturn]] void refuse_scene(const drum::Scene& scene, const verification::GateResult& r);
// The quick gate before a run: refuses a scene that misses, else returns the gate's summary for
// summary.json (RunOptions::verification_json); one line on stderr unless quiet.
std::string gate_before_run(const drum::Scene& scene, bool quiet);

}  // namespace drumdem::cli
