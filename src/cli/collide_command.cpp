// drumdem collide: the public (or any) binary-collision cases as real two-body simulations.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <memory>

#include "src/output/atomic_output.hpp"
#include "src/cli/commands.hpp"
#include "src/error.hpp"
#include "verification/collision_report.hpp"
#include "verification/convergence_study.hpp"
#include "verification/reference_case_file.hpp"

namespace drumdem::cli {

namespace {
struct CollideArgs {
  std::string cases_path, json_out, integrator = "verlet", write_reference;
  std::vector<std::string> ids;
  double steps_per_tc = 200;
  double dt_s = 0, flight_steps = 2.5;
  bool convergence = false;
};

// The dt (or tolerance) ladder of one integrator on each case, with the fitted orders.
void run_convergence(const std::vector<verification::CollisionCase>& cases, const std::string& integrator,
                     const std::string& json_out) {
  using namespace verification;
  nlohmann::json all = nlohmann::json::object();
  for (const CollisionCase& c : cases) {
    const ConvergenceResult r = run_ladder(c, integrator);
    std::printf("== %s, %s: %s ladder\n   %-12s %-11s %10s %10s %10s %10s %10s %8s\n", c.id.c_str(), integrator.c_str(),
                r.adaptive ? "tolerance" : "dt", r.adaptive ? "rel_tol" : "steps/t_c", "dt [s]", "e_n", "t_c", "xi_max",
                "energy", "f-evals", "cpu [s]");
    nlohmann::json points = nlohmann::json::array();
    for (const LadderPoint& p : r.points) {
      std::printf("   %-12.4g %-11.4g %10.2e %10.2e %10.2e %10.2e %10llu %8.2e\n", p.control, p.dt_s,
                  p.errors.at("e_n"), p.errors.at("t_c"), p.errors.at("xi_max"), p.errors.at("energy"),
                  static_cast<unsigned long long>(p.force_evaluations), p.cpu_s);
      points.push_back({{"control", p.control},
                        {"dt_s", p.dt_s},
                        {"cpu_s", p.cpu_s},
                        {"force_evaluations", p.force_evaluations},
                        {"errors", p.errors}});
    }
    nlohmann::json orders;
    std::printf("   measured order (least-squares slope vs %s):", r.adaptive ? "rel_tol" : "dt");
    for (const auto& [name, f] : r.orders) {
      std::printf(" %s %.2f (r^2 %.2f);", name.c_str(), f.order, f.r_squared);
      orders[name] = {{"order", f.order}, {"r_squared", f.r_squared}};
    }
    std::printf("\n");
    all[c.id] = {{"integrator", integrator}, {"adaptive", r.adaptive}, {"points", points}, {"orders", orders}};
  }
  if (!json_out.empty()) output::write_text_atomically(json_out, all.dump(1) + "\n");
}
}  // namespace

void add_collide(CLI::App& app) {
  auto args = std::make_shared<CollideArgs>();
  CLI::App* sub = app.add_subcommand("collide", "run binary-collision cases and compare them with the reference");
  sub->add_option("--cases", args->cases_path, "case file (JSON, schema of tests/data/public_cases.json)")
      ->check(a_path())
      ->required();
  sub->add_option("--id", args->ids, "run only these case ids (repeatable)");
  sub->add_option("--integrator", args->integrator, "time integrator (see `drumdem integrators`)");
  auto* spt = sub->add_option("--steps-per-tc", args->steps_per_tc, "steps per elastic contact time (default 200)");
  auto* dt = sub->add_option("--dt", args->dt_s, "time step [s], instead of --steps-per-tc");
  spt->excludes(dt);
  sub->add_option("--flight-steps", args->flight_steps,
                  "steps of free flight before the touch (default 2.5: the onset mid-step; 0: on a step boundary)");
  sub->add_option("--json", args->json_out, "also write the results as one JSON object to this file")->check(a_path());
  sub->add_option("--write-reference", args->write_reference,
                  "write the case file again with every case's outputs set to drumdem's 2-D reference solution "
                  "(no simulation)")
      ->check(a_path());
  sub->add_flag("--convergence", args->convergence,
                "run a dt ladder (tolerance ladder for adaptive integrators) and fit the observed order");
  sub->callback([args, dt] {
    using namespace verification;
    const std::vector<CollisionCase> all = load_cases(args->cases_path);
    if (!args->write_reference.empty()) {
      output::write_text_atomically(args->write_reference,
                                    with_reference_outputs(read_case_file(args->cases_path), args->cases_path));
      std::printf("wrote %zu cases with the 2-D reference's outputs to %s\n", all.size(),
                  args->write_reference.c_str());
      return;
    }
    std::vector<CollisionCase> chosen;
    for (const std::string& id : args->ids) {
      bool found = false;
      for (const CollisionCase& c : all) found = found || c.id == id;
      if (!found) reject("--id", id, "no case with this id in " + args->cases_path);
    }
    for (const CollisionCase& c : all)
      if (args->ids.empty() || std::find(args->ids.begin(), args->ids.end(), c.id) != args->ids.end())
        chosen.push_back(c);
    CollisionOptions opt;
    opt.integrator = args->integrator;
    opt.steps_per_tc = args->steps_per_tc;
    opt.flight_steps = args->flight_steps;
    if (dt->count()) opt.dt_s = args->dt_s;
    make_integrator(opt.integrator);  // an unknown name fails before any work
    if (args->convergence) return run_convergence(chosen, opt.integrator, args->json_out);
    std::vector<CollisionOutcome> outcomes;
    for (const CollisionCase& c : chosen) {
      outcomes.push_back(run_collision(c, opt));
      print_collision_table(std::cout, c, outcomes.back());
    }
    if (!args->json_out.empty()) output::write_text_atomically(args->json_out, collision_json(outcomes).dump(1) + "\n");
  });
}

void add_integrators(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("integrators", "list the time integrators with their order and kind");
  sub->callback([] {
    for (const IntegratorInfo& i : available_integrators())
      std::cout << i.name << "\t order " << i.nominal_order << "\t" << (i.adaptive ? "adaptive" : "fixed-step") << "\t"
                << i.description << "\n";
  });
}

}  // namespace drumdem::cli
