// One drum run in progress (drum_context.hpp): set-up, resume, the step and its health checks,
// checkpoints.
#include "src/drum/drum_context.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "src/drum/derived_checks.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/observables.hpp"
#include "src/drum/scene_validate.hpp"
#include "src/drum/stop_signals.hpp"
#include "src/error.hpp"

namespace drumdem::drum {
namespace {

std::vector<std::string> names_of(const Scene& scene) {
  std::vector<std::string> names;
  for (const SpeciesSpec& sp : scene.species) names.push_back(sp.name);
  return names;
}

// The placed fill as a System at rest (no pairs until the first neighbour build).
System fill_system(const KernelSetup& setup, const std::vector<Disc>& discs) {
  std::vector<std::uint32_t> species;
  for (const Disc& d : discs) species.push_back(static_cast<std::uint32_t>(d.species));
  return System(ForceKernel(setup, species), discs, PairList{});
}

}  // namespace

DrumRun::DrumRun(const Scene& scene_, const RunOptions& options_, std::string resolved)
    : scene(scene_),
      options(options_),
      resolved_scene(std::move(resolved)),
      log(options_.quiet),
      setup(kernel_setup(scene_)),
      dt_s(time_step_s(scene_, setup)),
      smallest_tc_s([&] {
        const double tc = smallest_contact_time_s(scene_, setup);
        check_time_step(scene_, dt_s, tc);
        check_run_length(scene_, dt_s, tc);  // before the fill is placed
        return tc;
      }()),
      counts(disc_counts(scene_)),
      species_names(names_of(scene_)),
      radius_m(drum_radius_m(scene_)),
      omega_rad_s(drum_omega_rad_s(scene_)),
      checkpoint_path((std::filesystem::path(options_.out_dir) / checkpoint_file_name).string()),
      sys(fill_system(setup, initial_placement(scene_, counts))),
      neighbours(scene_.neighbour_skin_m),
      integrator(make_integrator(scene_.integrator)) {
  rc.rotations_target = scene.output.rotations;
}

void DrumRun::resume(Checkpoint& c, const std::string& path) {
  auto refuse = [&](const std::string& what) {
    throw InputError("checkpoint " + path + ": " + what + "; allowed: a checkpoint of this scene");
  };
  const std::size_t discs = sys.state().layout().discs;
  if (c.system.state.layout().discs != discs)
    refuse("it holds " + std::to_string(c.system.state.layout().discs) + " discs, the scene places " +
           std::to_string(discs));
  if (c.integrator != scene.integrator)
    refuse("integrator \"" + c.integrator + "\", the scene's is \"" + scene.integrator + "\"");
  if (c.neighbour_skin_m != scene.neighbour_skin_m) refuse("a different neighbour skin");
  try {
    sys.restore(c.system);
  } catch (const std::invalid_argument& e) {
    refuse(e.what());
  }
  if (c.format_version < 5 && setup.contact.tangential_law == TangentialLaw::truncated) sys.rebook_tangential();
  neighbours.restore(c.neighbours);
  resumed = true;
  resumed_exactly = integrator->restore_state(sys, c.integrator_state);
  rc = c.run;
  c.system = {};  // the large arrays are in sys now
  budget0_J_ = budget_J();
}

void DrumRun::start() {
  maintain_neighbours(sys, neighbours);
  budget0_J_ = budget_J();
}

double DrumRun::budget_J() const { return energy_sample(sys).budget_J(); }

double DrumRun::energy_in_play_J() const {
  const auto v = sys.state().view();
  const DiscProperties& d = sys.kernel().discs();
  double e = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    e += d.mass_kg[i] *
         (0.5 * (v.vx()[i] * v.vx()[i] + v.vy()[i] * v.vy()[i]) + scene.gravity_m_s2 * (v.y()[i] + radius_m));
  return e + std::abs(sys.ledger().wall_work_J);
}

void DrumRun::step() {
  try {
    integrator->advance(sys, dt_s);
    maintain_neighbours(sys, neighbours);
    ++rc.steps;
    if (rc.steps % 1000 == 0 && budget_J() - budget0_J_ > 0.1 * energy_in_play_J())
      throw InstabilityError("t = " + std::to_string(sys.time()) +
                             " s: the energy budget grew by more than 10 % of the energy in play");
  } catch (const InstabilityError& e) {
    std::ostringstream os;
    os << e.what() << " (dt = " << dt_s << " s is " << dt_s / smallest_tc_s
       << " x the smallest contact time t_c = " << smallest_tc_s << " s; try a smaller "
       << (scene.time_step.dt_s ? "time_step.dt_s" : "time_step.fraction_of_tc") << ")";
    throw InstabilityError(os.str());
  }
}

void DrumRun::save_checkpoint(RunPhase phase) {
  rc.phase = phase;
  Checkpoint c;
  c.scene_toml = resolved_scene;
  c.run = rc;
  c.system = sys.snapshot();
  c.neighbour_skin_m = scene.neighbour_skin_m;
  c.neighbours = neighbours.snapshot();
  c.integrator = scene.integrator;
  integrator->save_state(c.integrator_state);
  write_checkpoint(checkpoint_path, c);
}

RunInterrupted DrumRun::interrupted(RunPhase phase) {
  const int sig = StopSignals::pending();
  save_checkpoint(phase);
  std::ostringstream os;
  os << "interrupted by " << signal_name(sig) << " at t = " << sys.time() << " s after " << rc.steps
     << " steps; checkpoint " << checkpoint_path << " written; continue with: drumdem run --resume " << options.out_dir;
  return RunInterrupted(sig, os.str());
}

}  // namespace drumdem::drum
