#include "verification/many_disc.hpp"

#include <cmath>
#include <ctime>
#include <numbers>
#include <random>

#include "src/contact_law.hpp"
#include "src/error.hpp"
#include "src/neighbours.hpp"
#include "src/packing.hpp"
#include "src/system.hpp"
#include "verification/reference_solver.hpp"

namespace drumdem::verification {
namespace {

constexpr double kThickness = 1e-3, kSmall = 1e-3, kBig = 1.5e-3;

KernelSetup study_material(double drum_radius_m, double gravity) {
  KernelSetup k;
  k.thickness_m = kThickness;
  // A for e = 0.9 of two small discs head-on at 1 m/s (the default restitution of docs/scenes.md)
  const double y = contact::plane_modulus(1e7, 0.3);
  const double k_n = contact::hertz_stiffness(y, y, contact::effective_radius(kSmall, kSmall));
  const double m = 1000 * std::numbers::pi * kSmall * kSmall * kThickness;
  const double a = solve_dissipation_for_restitution(0.5 * m, k_n, 1.0, 0.9, EndCriterion::overlap);
  k.materials = {{"disc", 1e7, 0.3, a}};
  k.species = {{"small", kSmall, 1000, 0}, {"big", kBig, 1000, 0}};
  DrumWall wall;
  wall.radius_m = drum_radius_m;
  k.drums.push_back(wall);
  k.gravity_y_m_s2 = -gravity;
  return k;
}

double contact_time(const KernelSetup& k) {
  const PairTable t(k.materials, k.species, k.thickness_m, k.contact, k.flat_walls, k.drums);
  const PairLaw& L = t.disc(0, 0);
  return contact::hertz_duration(contact::kHertzDurationConstant, L.m_eff_kg, L.k_n, 1.0);
}

std::vector<std::size_t> equal_areas(std::size_t n) {
  // equal areas: n_small / n_big = (r_big / r_small)^2
  const double ratio = (kBig * kBig) / (kSmall * kSmall);
  const auto big = static_cast<std::size_t>(std::llround(static_cast<double>(n) / (1 + ratio)));
  return {n - big, big};
}

double energy_scale(const KernelSetup& k, const std::vector<Disc>& discs) {
  double e = 0;
  for (const Disc& d : discs) {
    const Species& s = k.species[d.species];
    const double m = disc_mass(s, k.thickness_m);
    e += 0.5 * m * (d.vx_m_s * d.vx_m_s + d.vy_m_s * d.vy_m_s) - m * k.gravity_y_m_s2 * (d.y_m + k.drums[0].radius_m);
  }
  return e;
}

double area_for(std::size_t n, double fraction) {
  const auto c = equal_areas(n);
  return std::numbers::pi * (static_cast<double>(c[0]) * kSmall * kSmall + static_cast<double>(c[1]) * kBig * kBig) /
         fraction;
}

}  // namespace

ManyDiscScene granular_gas(std::size_t n, std::uint64_t seed, double area_fraction) {
  ManyDiscScene s;
  s.name = "granular gas, " + std::to_string(n) + " discs";
  const double radius = std::sqrt(area_for(n, area_fraction) / std::numbers::pi);
  s.setup = study_material(radius, 0.0);
  s.discs = random_discs_in_circle(s.setup.species, equal_areas(n), 0, 0, radius, -radius, seed, 0.05 * kSmall);
  std::mt19937_64 rng(seed + 1);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (Disc& d : s.discs) {  // isotropic velocities of speed 1 m/s: impacts at the study's speeds
    const double phi = 2 * std::numbers::pi * uniform();
    d.vx_m_s = std::cos(phi);
    d.vy_m_s = std::sin(phi);
  }
  s.contact_time_s = contact_time(s.setup);
  s.energy_scale_J = energy_scale(s.setup, s.discs);
  return s;
}

ManyDiscScene loaded_pile(std::size_t n, std::uint64_t seed) {
  ManyDiscScene s;
  s.name = "loaded pile, " + std::to_string(n) + " discs";
  const double radius = std::sqrt(area_for(n, 0.45) / std::numbers::pi);
  s.setup = study_material(radius, 9.8);
  s.discs = random_discs_in_circle(s.setup.species, equal_areas(n), 0, 0, radius, -radius, seed, 0.05 * kSmall);
  s.contact_time_s = contact_time(s.setup);
  // settle with Verlet at a safe step until the pile is at rest
  std::vector<std::uint32_t> species;
  for (const Disc& d : s.discs) species.push_back(static_cast<std::uint32_t>(d.species));
  System sys(ForceKernel(s.setup, species), s.discs, PairList{});
  NeighbourList nl(s.skin_m);
  maintain_neighbours(sys, nl);
  auto verlet = make_integrator("verlet");
  const double dt = s.contact_time_s / 50;
  for (int k = 0; k < 400000 && sys.time() < 0.6; ++k) {
    verlet->advance(sys, dt);
    maintain_neighbours(sys, nl);
  }
  const auto v = sys.state().view();
  for (std::size_t i = 0; i < s.discs.size(); ++i)
    s.discs[i] = Disc{v.x()[i], v.y()[i], v.vx()[i], v.vy()[i], v.spin()[i], species[i]};
  s.energy_scale_J = energy_scale(s.setup, s.discs);
  return s;
}

ManyDiscRun run_many_disc(const ManyDiscScene& scene, const std::string& integrator, const IntegratorOptions& options,
                          double dt_s, double t_end_s) {
  ManyDiscRun out;
  std::vector<std::uint32_t> species;
  for (const Disc& d : scene.discs) species.push_back(static_cast<std::uint32_t>(d.species));
  System sys(ForceKernel(scene.setup, species), scene.discs, PairList{});
  NeighbourList nl(scene.skin_m);
  maintain_neighbours(sys, nl);
  auto it = make_integrator(integrator, options);
  const MechanicalEnergy e0 = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
  const std::clock_t c0 = std::clock();
  auto residual = [&] {
    const MechanicalEnergy e = sys.kernel().energy(sys.state().view(), sys.pairs(), sys.history());
    const EnergyLedger& l = sys.ledger();
    return (e.total() + l.damping_J + l.friction_J - l.wall_work_J - e0.total()) / scene.energy_scale_J;
  };
  try {
    std::uint64_t steps = 0;
    while (sys.time() < t_end_s - 1e-3 * dt_s) {
      it->advance(sys, std::min(dt_s, t_end_s - sys.time()));
      maintain_neighbours(sys, nl);
      out.max_overlap_fraction = std::max(out.max_overlap_fraction, sys.last_commit().max_overlap_fraction);
      if (++steps % 100 == 0 && residual() > 0.1) {
        out.failure = "energy gain above 10 % of the energy scale at t = " + std::to_string(sys.time()) + " s";
        break;
      }
    }
  } catch (const InstabilityError& e) {
    out.failure = e.what();
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // an adaptive integrator giving up (step too small, ...)
    out.failure = e.what();
  }
  out.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  out.stats = it->stats();
  if (out.failure.empty()) {
    out.energy_residual_relative = residual();
    if (out.energy_residual_relative > 0.1) out.failure = "energy gain above 10 % of the energy scale at the end";
  }
  const auto s = sys.state().view();
  out.final_state.assign(s.data, s.data + 5 * s.layout.discs);
  return out;
}

double position_error(const ManyDiscRun& a, const ManyDiscRun& ref, double r_min_m) {
  const std::size_t n = ref.final_state.size() / 5;
  double sum = 0;
  for (std::size_t i = 0; i < 2 * n; ++i)
    sum += (a.final_state[i] - ref.final_state[i]) * (a.final_state[i] - ref.final_state[i]);
  return std::sqrt(sum / static_cast<double>(n)) / r_min_m;
}

}  // namespace drumdem::verification
