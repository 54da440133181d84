// drumdem collide: the public (or any) binary-collision cases as real two-body simulations.
#include <iostream>
#include <memory>

#include "src/cli/atomic_file.hpp"
#include "src/cli/commands.hpp"
#include "src/error.hpp"
#include "verification/collision_report.hpp"

namespace drumdem::cli {

namespace {
struct CollideArgs {
  std::string cases_path, json_out, integrator = "verlet";
  std::vector<std::string> ids;
  double steps_per_tc = 200;
  double dt_s = 0;
};
}  // namespace

void add_collide(CLI::App& app) {
  auto args = std::make_shared<CollideArgs>();
  CLI::App* sub = app.add_subcommand("collide", "run binary-collision cases and compare them with the reference");
  sub->add_option("--cases", args->cases_path, "case file (JSON, schema of tests/data/public_cases.json)")->required();
  sub->add_option("--id", args->ids, "run only these case ids (repeatable)");
  sub->add_option("--integrator", args->integrator, "time integrator (see `drumdem integrators`)");
  auto* spt = sub->add_option("--steps-per-tc", args->steps_per_tc, "steps per elastic contact time (default 200)");
  auto* dt = sub->add_option("--dt", args->dt_s, "time step [s], instead of --steps-per-tc");
  spt->excludes(dt);
  sub->add_option("--json", args->json_out, "also write the results as one JSON object to this file");
  sub->callback([args, dt] {
    using namespace verification;
    const std::vector<CollisionCase> all = load_cases(args->cases_path);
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
    if (dt->count()) opt.dt_s = args->dt_s;
    make_integrator(opt.integrator);  // an unknown name fails before any work
    std::vector<CollisionOutcome> outcomes;
    for (const CollisionCase& c : chosen) {
      outcomes.push_back(run_collision(c, opt));
      print_collision_table(std::cout, c, outcomes.back());
    }
    if (!args->json_out.empty()) write_file_atomically(args->json_out, collision_json(outcomes).dump(1) + "\n");
  });
}

void add_integrators(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("integrators", "list the time integrators with their order and kind");
  sub->callback([] {
    for (const IntegratorInfo& i : available_integrators())
      std::cout << i.name << "\t order " << i.nominal_order << "\t" << (i.adaptive ? "adaptive" : "fixed-step")
                << "\t" << i.description << "\n";
  });
}

}  // namespace drumdem::cli
