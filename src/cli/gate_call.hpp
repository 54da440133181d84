#pragma once
// The gate as `drumdem run` and `drumdem verify` call it: a scene that misses is refused with an
// InputError (exit 2) naming the step, the failing numbers and the recommended step.
#include <string>

#include "src/drum/scene.hpp"
#include "verification/gate.hpp"

namespace drumdem::cli {

// The checks that come before any gate collision: dt <= 0.2 t_c (the hard bound) and the run
// length (a step of 1e-68 s from tc_impact_speed_m_s = 1e308 would make the collisions endless).
void check_step_before_gate(const drum::Scene& scene);
[[noreturn]] void refuse_scene(const drum::Scene& scene, const verification::GateResult& r);
// The quick gate before a run: refuses a scene that misses, else returns the gate's summary for
// summary.json (RunOptions::verification_json); one line on stderr unless quiet.
std::string gate_before_run(const drum::Scene& scene, bool quiet);

}  // namespace drumdem::cli
