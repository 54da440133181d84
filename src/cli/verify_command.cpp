// drumdem verify: the gate of a drum scene (verification/gate.hpp, docs/verification.md "The gate"):
// a table on stdout, optionally the JSON; exit 2 when the scene misses.
#include <iostream>
#include <memory>

#include "src/cli/commands.hpp"
#include "src/cli/gate_call.hpp"
#include "src/drum/scene_io.hpp"
#include "src/output/atomic_output.hpp"

namespace drumdem::cli {

namespace {
struct VerifyArgs {
  std::string scene_path, json_out;
  std::vector<std::string> overrides;
  bool quick = false;
};
}  // namespace

void add_verify(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* sub = app.add_subcommand(
      "verify", "check a scene's collisions, step and momentum budget before a run (no scene: the built-in S-type)");
  sub->add_option("scene", args->scene_path, "scene file (TOML); see docs/scenes.md");
  sub->add_option("--set", args->overrides, "override a scene key, e.g. --set time_step.fraction_of_tc=0.05");
  sub->add_flag("--quick", args->quick,
                "the quick gate that `drumdem run` runs: a 100-disc momentum cloud over 40 t_c (else 300 over 150)");
  sub->add_option("--json", args->json_out, "also write the gate's results as JSON to this file");
  sub->callback([args] {
    const drum::Scene scene = drum::load_scene(args->scene_path, args->overrides);
    check_step_before_gate(scene);
    verification::GateOptions o;
    o.quick = args->quick;
    const verification::GateResult r = verification::run_gate(scene, o);
    std::cout << verification::gate_table(r);
    if (!args->json_out.empty()) output::write_text_atomically(args->json_out, verification::to_json(r).dump(2) + "\n");
    if (!r.passed) refuse_scene(scene, r);
  });
}

}  // namespace drumdem::cli
