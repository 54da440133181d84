// The gate in front of a drum run (verification/gate.hpp).
#include "verification/gate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "src/drum/drum_setup.hpp"
#include "src/error.hpp"
#include "verification/momentum_cloud.hpp"

namespace drumdem::verification {
namespace {

constexpr double kObliqueDeg = 30;  // the oblique impact of every pair: the line of centres turns (issue #10 item 1)

// A collision case of the scene: materials i and j (j the wall's for partner concave_wall), the
// pair's dissipation (the mean of the two materials' A, as src/pair_table.cpp mixes it).
CollisionCase make_case(const drum::Scene& s, const KernelSetup& k, std::size_t a, std::optional<std::size_t> b,
                        double v, double angle_deg) {
  CollisionCase c;
  const Species& si = k.species[a];
  const Material& mi = k.materials[si.material];
  const Material& mj = b ? k.materials[k.species[*b].material] : k.materials[k.drums[0].material];
  c.partner = b ? Partner::disc : Partner::concave_wall;
  c.youngs_i_pa = mi.youngs_modulus_pa;
  c.poisson_i = mi.poisson_ratio;
  c.youngs_j_pa = mj.youngs_modulus_pa;
  c.poisson_j = mj.poisson_ratio;
  c.dissipation_a_s = 0.5 * (mi.dissipation_a_s + mj.dissipation_a_s);
  c.density_i_kg_m3 = si.density_kg_m3;
  c.radius_i_m = si.radius_m;
  if (b) {
    c.density_j_kg_m3 = k.species[*b].density_kg_m3;
    c.radius_j_m = k.species[*b].radius_m;
  } else {
    c.drum_radius_m = drum::drum_radius_m(s);
    c.drum_omega_rad_s = drum::drum_omega_rad_s(s);  // the wall at full speed
  }
  c.thickness_m = s.drum.thickness_m;
  c.impact_speed_m_s = v;
  c.impact_angle_deg = angle_deg;
  c.mu = b ? s.contact.friction_mu : s.drum.wall_friction_mu.value_or(s.contact.friction_mu);  // a wall: its own
  c.c_tn = s.contact.c_tn;
  c.end = s.contact.end;
  c.tangential_law = s.contact.tangential_law;  // the scene's model, which the reference solves too
  c.wall_geometry = s.drum.wall_geometry;
  if (b) c.lever_arm = s.contact.lever_arm;  // a wall keeps r_i
  c.id = k.species[a].name + "-" + (b ? k.species[*b].name : std::string("wall"));
  return c;
}

std::string number(double x, const char* format = "%.3g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

GateCheck collision_check(const CollisionVerdict& v) {
  GateCheck g;
  g.name = v.collision->label;
  g.kind = "collision";
  g.value = v.worst_ratio;
  g.value_label = "max error/tolerance";
  g.tolerance = 1;
  g.passed = v.passed();
  nlohmann::json errors = nlohmann::json::object();
  for (const ToleranceCheck& t : v.checks)
    errors[t.quantity] = {{"error", finite_or_null(t.error)}, {"tolerance", t.tolerance}, {"passed", t.passed()}};
  const CollisionCase& c = v.collision->collision;
  g.numbers = {{"pair", v.collision->pair},
               {"impact_speed_m_s", c.impact_speed_m_s},
               {"speed", v.collision->speed_name},
               {"impact_angle_deg", c.impact_angle_deg},
               {"dt_over_case_tc", v.dt_over_case_tc},
               {"worst_quantity", v.worst_quantity},
               {"worst_error_over_tolerance", finite_or_null(v.worst_ratio)},
               {"errors", errors}};
  if (c.partner == Partner::concave_wall) g.numbers["drum_omega_rad_s"] = c.drum_omega_rad_s;
  if (!v.failure.empty()) g.numbers["failure"] = v.failure;
  return g;
}

// The largest tried fraction of the scene's t_c at which it and every finer tried fraction pass
// the collision checks (a single coarse rung can pass by the phase of the onset in the step,
// docs/integrators.md), capped by the stability bound.
nlohmann::json recommend(const std::vector<SceneCollision>& set, const std::string& integrator, double tc_s,
                         double tc_1_s) {
  nlohmann::json r;
  const std::optional<double> bound = stability_bound_dt_over_tc(integrator);
  nlohmann::json tried = nlohmann::json::array();
  const std::optional<double> best = coarsest_passing(tried_fractions(), [&](double f) {
    const bool ok = all_passed(judge_collisions(set, integrator, f * tc_s));
    tried.push_back({{"dt_over_tc", f}, {"collisions_passed", ok}});
    return ok;
  });
  r["tried"] = tried;
  r["rule"] =
      "largest tried dt/t_c at which it and every finer tried step pass every collision check, capped by the "
      "stability bound";
  if (!best) {
    r["dt_over_tc"] = nullptr;
    r["reason"] = "no tried step passes every collision check";
    return r;
  }
  double f = *best;
  r["collisions_dt_over_tc"] = f;
  r["limited_by"] = "collisions";
  if (bound) {
    // the bound is in t_c at 1 m/s; the scene's t_c may be at another speed
    const double bound_scene = *bound * tc_1_s / tc_s;
    r["stability_bound_dt_over_tc"] = bound_scene;
    if (bound_scene < f) {
      f = bound_scene;
      r["limited_by"] = "stability";
    }
  }
  r["dt_over_tc"] = f;
  r["dt_s"] = f * tc_s;
  return r;
}

}  // namespace

double free_fall_speed_m_s(const drum::Scene& s) { return std::sqrt(2 * s.gravity_m_s2 * s.drum.diameter_m); }
double wall_speed_twice_m_s(const drum::Scene& s) {
  return 2 * std::abs(drum::drum_omega_rad_s(s)) * drum::drum_radius_m(s);
}

double scene_contact_time_s(const drum::Scene& s) { return drum::smallest_contact_time_s(s, drum::kernel_setup(s)); }
double contact_time_at_1m_s(const drum::Scene& s) {
  drum::Scene one = s;
  one.time_step.tc_impact_speed_m_s = 1.0;
  return drum::smallest_contact_time_s(one, drum::kernel_setup(one));
}

std::vector<SceneCollision> scene_collisions(const drum::Scene& s) {
  const KernelSetup k = drum::kernel_setup(s);
  const std::vector<std::pair<std::string, double>> speeds = {{"free fall sqrt(2 g D)", free_fall_speed_m_s(s)},
                                                              {"2 Omega R", wall_speed_twice_m_s(s)}};
  std::vector<SceneCollision> out;
  for (const auto& [speed_name, v] : speeds) {
    if (!(v > 0)) continue;  // no gravity, or a drum at rest
    for (std::size_t a = 0; a < k.species.size(); ++a) {
      std::vector<std::optional<std::size_t>> partners;
      for (std::size_t b = a; b < k.species.size(); ++b) partners.push_back(b);
      partners.push_back(std::nullopt);  // the wall
      for (const auto& b : partners)
        for (double angle : {0.0, kObliqueDeg}) {
          SceneCollision sc;
          sc.collision = make_case(s, k, a, b, v, angle);
          sc.pair = sc.collision.id;
          sc.speed_name = speed_name;
          sc.label = sc.pair + " " + number(v) + " m/s " + (speed_name[0] == 'f' ? "free fall" : "2 Omega R") + ", " +
                     number(angle, "%.0f") + " deg";
          sc.collision.id = sc.label;
          sc.reference.id = sc.label;
          try {
            attach_reference(sc.collision, sc.reference);
          } catch (const InputError&) {
            throw;
          } catch (const std::runtime_error& e) {  // the reference solver's own failure: the scene's contact law
            std::ostringstream os;
            os.precision(6);
            os << "the gate's collision " << sc.label << " (E " << sc.collision.youngs_i_pa << " and "
               << sc.collision.youngs_j_pa << " Pa, A = " << sc.collision.dissipation_a_s
               << " s, mu = " << sc.collision.mu << ") has no reference solution: " << e.what()
               << "; allowed: materials (youngs_modulus_pa, dissipation_a_s or restitution and "
                  "restitution_speed_m_s) and contact settings under which such a collision ends";
            throw InputError(os.str());
          }
          out.push_back(std::move(sc));
        }
    }
  }
  return out;
}

std::vector<CollisionVerdict> judge_collisions(const std::vector<SceneCollision>& set, const std::string& integrator,
                                               double dt_s, const IntegratorOptions& options) {
  std::vector<CollisionVerdict> out;
  CollisionOptions o;
  o.integrator = integrator;
  o.dt_s = dt_s;
  o.integrator_options = options;
  for (const SceneCollision& sc : set) {
    CollisionVerdict v;
    v.collision = &sc;
    v.dt_over_case_tc = dt_s / elastic_duration(sc.collision);
    try {
      const CollisionOutcome m = simulate_collision(sc.collision, o);
      v.checks = tolerance_checks(sc.collision, m.measured, sc.reference.reference);
      for (const ToleranceCheck& t : v.checks) {
        const double ratio = t.passed() ? t.error / t.tolerance : std::max(t.error / t.tolerance, 1.0);
        if (!(ratio <= v.worst_ratio)) {  // NaN counts as the worst
          v.worst_ratio = std::isnan(ratio) ? std::numeric_limits<double>::infinity() : ratio;
          v.worst_quantity = t.quantity;
        }
      }
    } catch (const InstabilityError& e) {
      v.failure = e.what();
      v.worst_ratio = std::numeric_limits<double>::infinity();
      v.worst_quantity = "unstable";
    }
    out.push_back(std::move(v));
  }
  return out;
}

bool all_passed(const std::vector<CollisionVerdict>& v) {
  for (const CollisionVerdict& c : v)
    if (!c.passed()) return false;
  return true;
}

std::optional<DrumStability> drum_stability(const std::string& integrator) {
  // docs/verification.md "Stability in the drum" (scripts/drum_stability_ladder.sh): the largest
  // dt/t_c(1 m/s) of the ladder 0.05, 0.07, 0.1, 0.12, 0.15, 0.2 at which the scene ran through,
  // with every finer rung, for fill seeds 1 and 2. Small test scene: 227 discs, settling <= 0.3 s,
  // spin-up, half a rotation. S-type: the study-size scene, 3,620 discs, settling <= 1.5 s, spin-up
  // 0.5 s, 3 rotations; odeint-rkn failed its first rung, 0.05, and passed 0.035 (the ladder goes
  // down from a failed first rung). 0.2 is the ladder's top (scene validation refuses more), not a
  // failure. Every failure was the run's energy-gain check, while settling but for one in spin-up
  // (gear5, S-type, seed 2, 0.12); the S-type scene is the less forgiving. Friction booked by its work
  // (issue #10 item 3); booked at the truncations, the over-booked budget had tripped that check at
  // smaller steps. In a 300-disc pile (docs/integrators.md "Stability") the same integrators
  // survived 2.5-4x larger steps (verlet, gear5, gear6) and at least 1.0 t_c (odeint-rkn, arkode-fixed).
  static const std::map<std::string, DrumStability> drum = {{"verlet", {0.15, 0.12}},
                                                            {"gear5", {0.15, 0.1}},
                                                            {"gear6", {0.12, 0.05}},
                                                            {"odeint-rkn", {0.15, 0.035}},
                                                            {"arkode-fixed", {0.2, 0.2}}};
  const auto it = drum.find(integrator);
  if (it == drum.end()) return std::nullopt;
  return it->second;
}

std::optional<double> measured_stable_dt_over_tc(const std::string& integrator) {
  const std::optional<DrumStability> d = drum_stability(integrator);
  if (!d) return std::nullopt;
  return std::min(d->small_test_dt_over_tc, d->s_type_dt_over_tc);  // the less forgiving scene
}

std::optional<double> stability_bound_dt_over_tc(const std::string& integrator) {
  const std::optional<double> m = measured_stable_dt_over_tc(integrator);
  if (!m) return std::nullopt;
  return std::min(*m / kStabilityMargin, kHardBoundDtOverTc);
}

const std::vector<double>& tried_fractions() {
  static const std::vector<double> f = {0.2, 0.15, 0.1, 0.07, 0.05, 0.035, 0.025, 0.02, 0.015, 0.01, 0.007, 0.005};
  return f;
}

std::optional<double> coarsest_passing(const std::vector<double>& coarse_to_fine,
                                       const std::function<bool(double)>& passes) {
  std::optional<double> best;
  for (auto it = coarse_to_fine.rbegin(); it != coarse_to_fine.rend(); ++it) {
    if (!passes(*it)) break;
    best = *it;
  }
  return best;
}

GateResult run_gate(const drum::Scene& scene, const GateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  GateResult r;
  r.scene = scene.name;
  r.integrator = scene.integrator;
  r.scene_tc_s = scene_contact_time_s(scene);
  r.dt_s = drum::time_step_s(scene, drum::kernel_setup(scene));
  r.dt_over_tc = r.dt_s / r.scene_tc_s;
  const double tc_1 = contact_time_at_1m_s(scene);

  const std::vector<SceneCollision> set = scene_collisions(scene);
  for (const CollisionVerdict& v : judge_collisions(set, scene.integrator, r.dt_s))
    r.checks.push_back(collision_check(v));

  {  // the stability margin
    GateCheck g;
    g.name = "stability: dt/t_c(1 m/s) against the integrator's bound";
    g.kind = "stability";
    g.value = r.dt_s / tc_1;
    g.value_label = "dt/t_c(1 m/s)";
    const std::optional<double> measured = measured_stable_dt_over_tc(scene.integrator);
    g.tolerance = stability_bound_dt_over_tc(scene.integrator).value_or(kHardBoundDtOverTc);
    g.passed = g.value <= g.tolerance;
    g.numbers = {{"dt_s", r.dt_s},
                 {"t_c_1m_s", tc_1},
                 {"dt_over_tc", g.value},
                 {"bound_dt_over_tc", g.tolerance},
                 {"margin", g.tolerance / g.value},
                 {"hard_bound_dt_over_tc", kHardBoundDtOverTc}};
    if (measured) {
      const DrumStability d = *drum_stability(scene.integrator);
      g.numbers["measured_stable_dt_over_tc"] = *measured;
      g.numbers["measured_small_test_dt_over_tc"] = d.small_test_dt_over_tc;
      g.numbers["measured_s_type_dt_over_tc"] = d.s_type_dt_over_tc;
      g.numbers["safety_factor"] = kStabilityMargin;
      g.numbers["source"] =
          "docs/verification.md Stability in the drum: the smaller of the small test and the S-type scene, "
          "fill seeds 1 and 2";
    } else {
      g.numbers["source"] =
          "adaptive integrator: its step is its own; dt is the output interval, held to the hard bound";
    }
    r.checks.push_back(g);
  }

  {  // the momentum budget of a colliding cloud at the scene's step (in t_c) and integrator
    CloudOptions co;
    co.discs = options.quick ? 100 : 300;
    co.duration_tc = options.quick ? 40 : 150;
    co.steps_per_tc = r.scene_tc_s / r.dt_s * (tc_1 / r.scene_tc_s);  // the cloud's t_c is at 1 m/s
    co.integrator = scene.integrator;
    co.lever_arm = scene.contact.lever_arm;  // the cloud is where the arm shows: L kept or not
    GateCheck lin, ang;
    lin.kind = ang.kind = "momentum";
    lin.name = "momentum cloud: linear momentum change against round-off";
    ang.name = "momentum cloud: angular momentum change against the lever-arm torque bound";
    try {
      const CloudResult c = run_momentum_cloud(co);
      lin.value = c.linear_change_Ns / c.momentum_scale_Ns;
      lin.tolerance = c.linear_bound_Ns / c.momentum_scale_Ns;
      lin.value_label = "|dP|/sum m|v|";
      lin.passed = c.linear_change_Ns <= c.linear_bound_Ns;
      // |dL| <= integral of sum u |F_t| dt (u = xi with the radius arm, 0 with the contact-point
      // arm: momentum_cloud.hpp), plus the round-off of L itself
      ang.value = std::abs(c.angular_change_Js) / c.angular_scale_Js;
      ang.tolerance = (c.torque_bound_Js + c.angular_round_off_Js) / c.angular_scale_Js;
      ang.value_label = "|dL|/sum(m|x x v| + I|w|)";
      ang.passed = ang.value <= ang.tolerance;
      const nlohmann::json n = {{"discs", c.discs},
                                {"steps", c.steps},
                                {"dt_s", c.dt_s},
                                {"collisions_estimate", c.collisions_estimate},
                                {"linear_change_Ns", c.linear_change_Ns},
                                {"linear_bound_Ns", c.linear_bound_Ns},
                                {"angular_change_Js", c.angular_change_Js},
                                {"torque_integral_Js", c.torque_integral_Js},
                                {"torque_bound_Js", c.torque_bound_Js},
                                {"angular_round_off_Js", c.angular_round_off_Js},
                                {"lever_arm", to_string(co.lever_arm)},
                                {"max_overlap_fraction", c.max_overlap_fraction},
                                {"material",
                                 "the study's (E 1e7 Pa, nu 0.3, e 0.9 at 1 m/s, mu 0.5; r 1.0/1.5 mm), "
                                 "not the scene's: verification/momentum_cloud.hpp"}};
      lin.numbers = ang.numbers = n;
    } catch (const InstabilityError& e) {
      lin.numbers = ang.numbers = {{"failure", e.what()}};
      lin.value = ang.value = std::numeric_limits<double>::infinity();
    }
    r.checks.push_back(lin);
    r.checks.push_back(ang);
  }

  r.passed = true;
  for (const GateCheck& g : r.checks) r.passed = r.passed && g.passed;

  if (options.recommend) {
    for (const IntegratorInfo& info : available_integrators()) {
      const auto& only = options.recommend_for;
      if (!only.empty() && std::find(only.begin(), only.end(), info.name) == only.end()) continue;
      if (info.adaptive) {
        r.recommended[info.name] = {
            {"dt_over_tc", nullptr},
            {"reason", "adaptive: the step follows its tolerance; dt is only the output interval"}};
        continue;
      }
      r.recommended[info.name] = recommend(set, info.name, r.scene_tc_s, tc_1);
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

nlohmann::json to_json(const GateResult& r) {
  nlohmann::json checks = nlohmann::json::array();
  for (const GateCheck& g : r.checks)
    checks.push_back({{"name", g.name},
                      {"kind", g.kind},
                      {"value", finite_or_null(g.value)},
                      {"value_is", g.value_label},
                      {"tolerance", g.tolerance},
                      {"passed", g.passed},
                      {"numbers", g.numbers}});
  nlohmann::json j = {
      {"passed", r.passed},
      {"scene", r.scene},
      {"integrator", r.integrator},
      {"dt_s", r.dt_s},
      {"t_c_s", r.scene_tc_s},
      {"dt_over_tc", r.dt_over_tc},
      {"t_c_is", "smallest elastic contact time over the scene's pairs at time_step.tc_impact_speed_m_s"},
      {"checks", checks},
      {"seconds", r.seconds}};
  if (!r.recommended.is_null()) j["recommended_dt_over_tc"] = r.recommended;
  if (!r.note.empty()) j["note"] = r.note;
  return j;
}

std::string gate_table(const GateResult& r) {
  std::ostringstream os;
  os << "drumdem verify: scene " << r.scene << ", integrator " << r.integrator << ", dt = " << number(r.dt_s)
     << " s = " << number(r.dt_over_tc) << " t_c\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-58s %-10s %10s %10s  %s\n", "check", "kind", "value", "tolerance", "verdict");
  os << line;
  for (const GateCheck& g : r.checks) {
    std::string what = g.passed ? "pass" : "FAIL";
    if (g.kind == "collision") what += " (" + g.numbers.value("worst_quantity", std::string()) + ")";
    std::snprintf(line, sizeof line, "  %-58s %-10s %10.3g %10.3g  %s\n", g.name.c_str(), g.kind.c_str(), g.value,
                  g.tolerance, what.c_str());
    os << line;
  }
  if (!r.recommended.is_null()) {
    os << "  recommended dt/t_c:";
    for (const auto& [name, rec] : r.recommended.items())
      if (!rec["dt_over_tc"].is_null())
        os << " " << name << " " << number(rec["dt_over_tc"].get<double>()) << " ("
           << rec["limited_by"].get<std::string>() << ");";
    os << "\n";
  }
  if (!r.note.empty()) os << "  note: " << r.note << "\n";
  os << "  " << (r.passed ? "passed" : "FAILED") << " in " << number(r.seconds, "%.2f") << " s\n";
  return os.str();
}

std::string gate_failures(const GateResult& r) {
  std::ostringstream os;
  for (const GateCheck& g : r.checks) {
    if (g.passed) continue;
    os << "  " << g.name << ": " << g.value_label << " = " << number(g.value) << " (tolerance " << number(g.tolerance)
       << ")";
    if (g.kind == "collision") {
      os << "; worst " << g.numbers.value("worst_quantity", std::string());
      if (g.numbers.contains("failure")) os << ": " << g.numbers["failure"].get<std::string>();
      for (const auto& [q, e] : g.numbers["errors"].items())
        if (!e["passed"].get<bool>())
          os << "; " << q << " error " << (e["error"].is_null() ? std::string("nan") : number(e["error"].get<double>()))
             << " > " << number(e["tolerance"].get<double>());
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace drumdem::verification
