// The gate as the commands call it (src/cli/gate_call.hpp).
#include "src/cli/gate_call.hpp"

#include <cstdio>
#include <iostream>

#include "src/drum/derived_checks.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/scene_validate.hpp"
#include "src/error.hpp"

namespace drumdem::cli {

void refuse_scene(const drum::Scene& scene, const verification::GateResult& r) {
  std::string allowed =
      "the scene fails the gate (`drumdem verify` for the table; `drumdem run --no-verify` runs "
      "it anyway):\n" +
      verification::gate_failures(r);
  if (r.recommended.contains(scene.integrator)) {
    const auto& rec = r.recommended[scene.integrator];
    char buf[160];
    if (rec["dt_over_tc"].is_number())
      std::snprintf(buf, sizeof buf, "  recommended for %s: time_step.fraction_of_tc = %.3g (dt_s = %.3g s)",
                    scene.integrator.c_str(), rec["dt_over_tc"].get<double>(), rec["dt_s"].get<double>());
    else
      std::snprintf(buf, sizeof buf, "  no recommended step for %s: %s", scene.integrator.c_str(),
                    rec.value("reason", std::string("none")).c_str());
    allowed += buf;
  }
  if (scene.time_step.dt_s) reject("time_step.dt_s", r.dt_s, allowed);
  reject("time_step.fraction_of_tc", scene.time_step.fraction_of_tc, allowed);
}

void check_step_before_gate(const drum::Scene& scene) {
  const auto setup = drum::kernel_setup(scene);
  const double dt_s = drum::time_step_s(scene, setup), tc_s = drum::smallest_contact_time_s(scene, setup);
  drum::check_time_step(scene, dt_s, tc_s);
  drum::check_run_length(scene, dt_s, tc_s);
}

std::string gate_before_run(const drum::Scene& scene, bool quiet) {
  check_step_before_gate(scene);
  verification::GateOptions o;
  o.quick = true;
  o.recommend_for = {scene.integrator};
  const verification::GateResult r = verification::run_gate(scene, o);
  if (!r.passed) refuse_scene(scene, r);
  if (!quiet) {
    std::size_t n = r.checks.size();
    std::fprintf(stderr,
                 "drumdem run: verified (quick gate: %zu checks passed in %.2f s; `drumdem verify` for the table)\n", n,
                 r.seconds);
  }
  nlohmann::json j = verification::to_json(r);
  return j.dump();
}

}  // namespace drumdem::cli
