#include "verification/collision_report.hpp"

#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

namespace drumdem::verification {

double relative_error(double measured, double reference) {
  return reference == 0 ? std::abs(measured) : std::abs(measured - reference) / std::abs(reference);
}

namespace {
// The table's rows after the reference outputs: the slips and the fixed-normal schema's names.
const char* const kSchemaOutputs[] = {"v_s0", "v_s_final", "v_t_final", "omega_final"};
// Shown only where the case file publishes them (the fixed-normal schema's names of v_i_final_x, omega_i_final).
bool schema_alias(const std::string& k) { return k == "v_t_final" || k == "omega_final"; }
const char* unit(const std::string& k) {
  if (k == "t_c" || k == "t_xi_max") return "s";
  if (k == "xi_max" || k == "xi_end") return "m";
  if (k.find("omega") == 0) return "rad/s";
  if (k == "line_of_centres_turn_rad") return "rad";
  if (k == "wall_work_J") return "J";
  if (k.find("v_") == 0) return "m/s";
  return "-";
}
std::string line(const char* fmt, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}
}  // namespace

void print_collision_table(std::ostream& os, const CollisionCase& c, const CollisionOutcome& o) {
  os << "== " << c.id << ": " << c.description << "\n"
     << "   partner " << to_string(c.partner) << ", end criterion " << to_string(c.end) << ", integrator "
     << o.integrator.name << ", dt = " << line("%.4g", o.dt_s) << " s ("
     << line("%.1f", o.reference.at("t_hertz_elastic") / o.dt_s) << " steps per elastic t_c), " << o.steps << " steps ("
     << o.stats.steps << " accepted, " << o.stats.rejected_steps << " rejected), " << o.stats.force_evaluations
     << " force evaluations\n";
  os << line("   %-12s %-6s %19s %19s %10s %19s %10s\n", "output", "unit", "drumdem", "reference", "rel.err",
             "published", "ref-pub");
  if (c.tangential_law != TangentialLaw::truncated || c.wall_geometry != WallGeometry::concave ||
      c.lever_arm != LeverArm::radius)
    os << "   tangential law " << to_string(c.tangential_law)
       << (c.partner == Partner::concave_wall ? std::string(", wall geometry ") + to_string(c.wall_geometry) : "")
       << (c.partner == Partner::disc ? std::string(", lever arm ") + to_string(c.lever_arm) : "")
       << " (kernel and references alike)\n";
  std::vector<const char*> rows(std::begin(kReferenceOutputs), std::end(kReferenceOutputs));
  rows.insert(rows.end(), std::begin(kSchemaOutputs), std::end(kSchemaOutputs));
  for (const char* k : rows) {
    if (!o.measured.count(k) || (schema_alias(k) && !o.published.count(k))) continue;
    const double m = o.measured.at(k), r = o.reference.count(k) ? o.reference.at(k) : NAN;
    std::string pub = "-", rp = "-";
    if (o.published.count(k)) {
      pub = line("%19.12g", o.published.at(k));
      rp = line("%10.2e", relative_error(r, o.published.at(k)));
    }
    os << line("   %-12s %-6s %19.12g %19.12g %10.2e %19s %10s\n", k, unit(k), m, r, relative_error(m, r), pub.c_str(),
               rp.c_str());
  }
  if (o.fixed_normal.count("e_n")) {
    os << line(
        "   fixed-normal reference (the 1-D problem): e_n = %.10f (2-D - fixed = %+.2e), t_c = %.10g s (%+.2e rel.)",
        o.fixed_normal.at("e_n"), o.reference.at("e_n") - o.fixed_normal.at("e_n"), o.fixed_normal.at("t_c"),
        o.reference.at("t_c") / o.fixed_normal.at("t_c") - 1);
    if (o.fixed_normal.count("e_t") && o.reference.count("e_t"))
      os << line(", e_t = %.10f (%+.2e)", o.fixed_normal.at("e_t"), o.reference.at("e_t") - o.fixed_normal.at("e_t"));
    os << "\n"
       << line("   2-D reference energy budget closes to %.1e of the initial kinetic energy\n",
               o.reference_energy_residual);
  }
  os << line("   closed forms: b = %.6g, e_n series (docs/verification.md) = %.10f (reference - series = %.2e)\n",
             o.reference.at("b"), o.reference.at("e_n_series"), o.reference.at("e_n") - o.reference.at("e_n_series"));
  const EnergyBudget& e = o.energy;
  os << line(
      "   energy [J]: initial kinetic %.6e, final kinetic %.6e, elastic left %.3e, damping %.6e, "
      "friction %.6e, wall work %.6e, residual %.3e (%.2e of initial)\n",
      e.initial_kinetic_J, e.final_kinetic_J, e.final_elastic_J, e.damping_J, e.friction_J, e.wall_work_J, e.residual_J,
      e.residual_relative);
  if (o.linear_momentum_error)
    os << line("   momentum: linear error %.2e (relative), angular error %.2e (of m v (r_i + r_j))\n",
               *o.linear_momentum_error, *o.angular_momentum_error);
  else
    os << "   momentum: not conserved against a wall (external force)\n";
}

nlohmann::json collision_json(const std::vector<CollisionOutcome>& outcomes) {
  nlohmann::json all = nlohmann::json::object();
  for (const CollisionOutcome& o : outcomes) {
    nlohmann::json j;
    for (const auto& [k, v] : o.measured) j[k] = v;  // also at the top level, as before the 2-D outputs
    j["measured"] = o.measured;
    j["reference"] = o.reference;
    j["fixed_normal_reference"] = o.fixed_normal;
    j["reference_energy_residual"] = o.reference_energy_residual;
    j["tangential_law"] = to_string(o.tangential_law);
    j["wall_geometry"] = to_string(o.wall_geometry);
    j["published"] = o.published;
    nlohmann::json err;
    for (const auto& [k, v] : o.measured)
      if (o.reference.count(k)) err[k] = relative_error(v, o.reference.at(k));
    j["relative_error"] = err;
    j["energy"] = {{"initial_kinetic_J", o.energy.initial_kinetic_J},
                   {"final_kinetic_J", o.energy.final_kinetic_J},
                   {"final_elastic_J", o.energy.final_elastic_J},
                   {"damping_J", o.energy.damping_J},
                   {"friction_J", o.energy.friction_J},
                   {"wall_work_J", o.energy.wall_work_J},
                   {"residual_J", o.energy.residual_J},
                   {"residual_relative", o.energy.residual_relative}};
    j["momentum_error"] = {{"linear", o.linear_momentum_error ? nlohmann::json(*o.linear_momentum_error) : nullptr},
                           {"angular", o.angular_momentum_error ? nlohmann::json(*o.angular_momentum_error) : nullptr}};
    j["run"] = {{"integrator", o.integrator.name},
                {"dt_s", o.dt_s},
                {"steps", o.steps},
                {"force_evaluations", o.stats.force_evaluations}};
    all[o.id] = j;
  }
  return all;
}

}  // namespace drumdem::verification
