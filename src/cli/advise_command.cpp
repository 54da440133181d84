// drumdem advise: for each integrator, the largest step (fixed-step) or tolerance (adaptive) at
// which the scene's collisions (verification/gate.hpp) meet an e_n or t_c error target, and its
// measured cost per rotation on one thread (src/bench/step_timing.hpp). docs/verification.md
// "The advisor".
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>

#include "src/bench/prepared_state.hpp"
#include "src/bench/step_timing.hpp"
#include "src/cli/commands.hpp"
#include "src/cli/gate_call.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/scene_io.hpp"
#include "src/error.hpp"
#include "src/output/atomic_output.hpp"
#include "verification/gate.hpp"

namespace drumdem::cli {

namespace {
struct AdviseArgs {
  std::string scene_path, json_out, cache_dir;
  std::vector<std::string> overrides;
  double target_en = 0, target_tc = 0;
  std::uint64_t steps = 200;
  bool flow = false;
};

struct Worst {
  double e_n = 0, t_c = 0;
  bool unstable = false;
};

Worst worst_errors(const std::vector<verification::CollisionVerdict>& v) {
  Worst w;
  for (const auto& c : v) {
    if (!c.failure.empty()) w.unstable = true;
    for (const auto& t : c.checks) {
      if (t.quantity == "e_n") w.e_n = std::isnan(t.error) ? INFINITY : std::max(w.e_n, t.error);
      if (t.quantity == "t_c") w.t_c = std::isnan(t.error) ? INFINITY : std::max(w.t_c, t.error);
    }
  }
  return w;
}

bool meets(const Worst& w, const AdviseArgs& a) {
  return !w.unstable && (a.target_en <= 0 || w.e_n <= a.target_en) && (a.target_tc <= 0 || w.t_c <= a.target_tc);
}

const std::vector<double> kRelTols = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};  // loose to tight

}  // namespace

void add_advise(CLI::App& app) {
  auto args = std::make_shared<AdviseArgs>();
  CLI::App* sub = app.add_subcommand(
      "advise",
      "the step (or tolerance) each integrator needs for a collision-error target, and its cost per rotation");
  sub->add_option("scene", args->scene_path, "scene file (TOML); none: the built-in S-type scene")->check(a_path());
  sub->add_option("--set", args->overrides, "override a scene key (repeatable)");
  sub->add_option("--target-en-error", args->target_en,
                  "largest absolute e_n error allowed over the scene's collisions (e.g. 1e-4)");
  sub->add_option("--target-tc-error", args->target_tc, "largest relative t_c error allowed (e.g. 1e-4)");
  sub->add_option("--steps", args->steps, "steps timed per integrator for the cost (default 200)")
      ->check(CLI::Range(1, 100000000));
  sub->add_flag("--flow", args->flow,
                "time from the bench's prepared state (established flow; prepared and cached on first use, which "
                "takes as long as the scene's settling, spin-up and one rotation) instead of the initial fill");
  sub->add_option("--cache", args->cache_dir, "bench cache folder for --flow (default as drumdem bench)")
      ->check(a_path());
  sub->add_option("--json", args->json_out, "also write the advice as JSON to this file")->check(a_path());
  sub->callback([args] {
    using namespace verification;
    if (!(args->target_en > 0) && !(args->target_tc > 0))
      reject("--target-en-error", args->target_en, "give --target-en-error and/or --target-tc-error, each > 0");
    if (args->target_en < 0 || !std::isfinite(args->target_en))
      reject("--target-en-error", args->target_en, "must be a finite number > 0");
    if (args->target_tc < 0 || !std::isfinite(args->target_tc))
      reject("--target-tc-error", args->target_tc, "must be a finite number > 0");
    const drum::Scene scene = drum::load_scene(args->scene_path, args->overrides);
    check_step_before_gate(scene);
    omp_set_num_threads(1);
    const double tc = scene_contact_time_s(scene), dt_scene = drum::time_step_s(scene, drum::kernel_setup(scene));
    const double rotation_s = 2 * std::numbers::pi / std::abs(drum::drum_omega_rad_s(scene));
    const std::vector<SceneCollision> set = scene_collisions(scene);
    std::optional<bench::PreparedState> prepared;
    if (args->flow) prepared = bench::prepared_state(scene, args->cache_dir, false);
    const char* start = args->flow ? "the bench's prepared state (established flow)"
                                   : "the initial fill at rest as it starts to fall (fewer contacts than in flow)";
    std::printf(
        "drumdem advise: scene %s, %zu collisions (every species pair and species on the turning wall; %.3g "
        "and %.3g m/s; 0 and 30 deg), target%s%s\n",
        scene.name.c_str(), set.size(), free_fall_speed_m_s(scene), wall_speed_twice_m_s(scene),
        args->target_en > 0 ? (" e_n error <= " + std::to_string(args->target_en)).c_str() : "",
        args->target_tc > 0 ? (", t_c relative error <= " + std::to_string(args->target_tc)).c_str() : "");
    std::printf("  t_c = %.3g s (smallest at %.3g m/s); cost: %llu steps timed on 1 thread from %s\n", tc,
                scene.time_step.tc_impact_speed_m_s, static_cast<unsigned long long>(args->steps), start);
    std::printf("  %-16s %-9s %-12s %10s %10s %10s %12s %9s\n", "integrator", "kind", "step", "dt [s]", "e_n err",
                "t_c err", "s/rotation", "f-ev/step");
    nlohmann::json out = {{"scene", scene.name},
                          {"t_c_s", tc},
                          {"targets", {{"e_n_absolute", args->target_en}, {"t_c_relative", args->target_tc}}},
                          {"timing", {{"steps", args->steps}, {"threads", 1}, {"from", start}}},
                          {"rule",
                           "fixed-step: largest tried dt/t_c at which it and every finer tried step meet the target on "
                           "every collision; adaptive: loosest rel_tol (abs_tol = 1e-3 rel_tol) at which it and every "
                           "tighter one meet it, with outputs every scene dt"}};
    for (const IntegratorInfo& info : available_integrators()) {
      std::optional<double> best;
      Worst at_best;
      IntegratorOptions io;
      if (!info.adaptive) {
        best = coarsest_passing(tried_fractions(), [&](double f) {
          const Worst w = worst_errors(judge_collisions(set, info.name, f * tc));
          if (meets(w, *args)) at_best = w;
          return meets(w, *args);
        });
      } else {
        best = coarsest_passing(kRelTols, [&](double tol) {
          IntegratorOptions o;
          o.rel_tol = tol;
          o.abs_tol = 1e-3 * tol;
          const Worst w = worst_errors(judge_collisions(set, info.name, dt_scene, o));
          if (meets(w, *args)) at_best = w;
          return meets(w, *args);
        });
        if (best) {
          io.rel_tol = *best;
          io.abs_tol = 1e-3 * *best;
        }
      }
      nlohmann::json j = {{"adaptive", info.adaptive}};
      if (!best) {
        std::printf("  %-16s %-9s %-12s (no tried %s meets the target)\n", info.name.c_str(),
                    info.adaptive ? "adaptive" : "fixed", "-", info.adaptive ? "tolerance" : "step");
        j["reason"] = info.adaptive ? "no tried rel_tol (1e-3 ... 1e-8) meets the target"
                                    : "no tried dt/t_c (0.2 ... 0.005) meets the target";
        out["integrators"][info.name] = j;
        continue;
      }
      const double dt = info.adaptive ? dt_scene : *best * tc;
      std::string cost_text;
      try {
        const bench::StepTiming t =
            bench::time_scene_steps(scene, info.name, io, dt, args->steps, prepared ? &prepared->checkpoint : nullptr);
        const double per_rotation = t.seconds_per_step * rotation_s / dt;
        j["seconds_per_rotation"] = per_rotation;
        j["force_evaluations_per_step"] = t.force_evaluations_per_step;
        j["seconds_per_step"] = t.seconds_per_step;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%12.3g %9.3g", per_rotation, t.force_evaluations_per_step);
        cost_text = buf;
      } catch (const InstabilityError& e) {
        j["timing_failure"] = e.what();
        cost_text = "  unstable in the timing";
      }
      char step[32];
      if (info.adaptive) {
        std::snprintf(step, sizeof step, "rel_tol %.0e", *best);
        j["rel_tol"] = *best;
        j["output_dt_s"] = dt;
      } else {
        std::snprintf(step, sizeof step, "%.3g t_c", *best);
        j["dt_over_tc"] = *best;
      }
      j["dt_s"] = dt;
      j["worst_e_n_error"] = at_best.e_n;
      j["worst_t_c_error"] = at_best.t_c;
      std::printf("  %-16s %-9s %-12s %10.3g %10.2e %10.2e %s\n", info.name.c_str(),
                  info.adaptive ? "adaptive" : "fixed", step, dt, at_best.e_n, at_best.t_c, cost_text.c_str());
      out["integrators"][info.name] = j;
    }
    if (!args->json_out.empty()) output::write_text_atomically(args->json_out, out.dump(2) + "\n");
  });
}

}  // namespace drumdem::cli
