#include "verification/collision_case.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "src/error.hpp"
#include "src/input_file.hpp"
#include "verification/collision_run.hpp"

namespace drumdem::verification {

const char* to_string(Partner p) {
  switch (p) {
    case Partner::disc:
      return "disc";
    case Partner::flat_wall:
      return "flat_wall";
    default:
      return "concave_wall";
  }
}

namespace {
using nlohmann::json;

// A value as an error message shows it: its JSON, cut to a line.
std::string shown(const json& v) {
  const std::string text = v.dump();
  return text.size() <= 80 ? text : text.substr(0, 77) + "...";
}

// A case file nests four deep (its object, "cases", a case, "inputs"); the limit refuses a
// document that would take the serialiser (and the recursion of its error messages) thousands of
// levels deep.
constexpr int kMaxDepth = 32;

struct Reader {
  const json& inputs;
  std::string where;  // "cases[2] (P3).inputs."
  std::set<std::string> used;

  const json* find(const std::string& key) {
    used.insert(key);
    auto it = inputs.find(key);
    return it == inputs.end() ? nullptr : &*it;
  }
  double number(const std::string& key, std::optional<double> fallback = std::nullopt) {
    const json* v = find(key);
    if (!v) {
      if (fallback) return *fallback;
      reject(where + key, "(missing)", "a number is required");
    }
    if (!v->is_number()) reject(where + key, shown(*v), "must be a number");
    return v->get<double>();
  }
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt) {
    const json* v = find(key);
    if (!v) {
      if (fallback) return *fallback;
      reject(where + key, "(missing)", "a string is required");
    }
    if (!v->is_string()) reject(where + key, shown(*v), "must be a string");
    return v->get<std::string>();
  }
  void positive(const std::string& key, double v, const char* unit) {
    if (!(v > 0) || !std::isfinite(v)) reject(where + key, v, std::string("must be a finite number > 0 ") + unit);
  }
  void poisson(const std::string& key, double v) {
    if (!(v > -1 && v < 0.5)) reject(where + key, v, "must lie in (-1, 0.5)");
  }
};

Partner parse_partner(const std::string& key, const std::string& v) {
  if (v == "disc") return Partner::disc;
  if (v == "flat_wall") return Partner::flat_wall;
  if (v == "concave_wall") return Partner::concave_wall;
  reject(key, "\"" + v + "\"", "allowed: \"disc\", \"flat_wall\", \"concave_wall\"");
}

CollisionCase parse_case(const json& j, std::size_t index) {
  CollisionCase c;
  std::string label = "cases[" + std::to_string(index) + "]";
  if (!j.is_object()) reject(label, shown(j), "must be an object");
  if (!j.contains("id") || !j["id"].is_string()) reject(label + ".id", "(missing)", "a string id is required");
  c.id = j["id"].get<std::string>();
  label += " (" + c.id + ")";
  if (j.contains("description") && !j["description"].is_string())
    reject(label + ".description", shown(j["description"]), "must be a string");
  c.description = j.value("description", "");
  if (!j.contains("inputs") || !j["inputs"].is_object())
    reject(label + ".inputs", "(missing)", "an object is required");
  Reader r{j["inputs"], label + ".inputs.", {}};
  c.partner = parse_partner(r.where + "partner", r.text("partner"));
  c.youngs_i_pa = r.number("E_i");
  r.positive("E_i", c.youngs_i_pa, "[Pa]");
  c.poisson_i = r.number("nu_i");
  r.poisson("nu_i", c.poisson_i);
  c.youngs_j_pa = r.number("E_j", c.youngs_i_pa);  // omitted: the partner is of the disc's material
  r.positive("E_j", c.youngs_j_pa, "[Pa]");
  c.poisson_j = r.number("nu_j", c.poisson_i);
  r.poisson("nu_j", c.poisson_j);
  c.density_i_kg_m3 = r.number("rho_i");
  r.positive("rho_i", c.density_i_kg_m3, "[kg/m^3]");
  c.radius_i_m = r.number("r_i");
  r.positive("r_i", c.radius_i_m, "[m]");
  if (c.partner == Partner::disc) {
    c.density_j_kg_m3 = r.number("rho_j");
    r.positive("rho_j", c.density_j_kg_m3, "[kg/m^3]");
    c.radius_j_m = r.number("r_j");
    r.positive("r_j", c.radius_j_m, "[m]");
  }
  c.thickness_m = r.number("thickness");
  r.positive("thickness", c.thickness_m, "[m]");
  c.impact_speed_m_s = r.number("impact_speed");
  r.positive("impact_speed", c.impact_speed_m_s, "[m/s]");
  c.impact_angle_deg = r.number("impact_angle_deg", 0.0);
  if (!(c.impact_angle_deg >= 0 && c.impact_angle_deg < 90))
    reject(r.where + "impact_angle_deg", c.impact_angle_deg, "must lie in [0, 90) degrees from the normal");
  c.omega0_rad_s = r.number("omega0", 0.0);
  if (!std::isfinite(c.omega0_rad_s)) reject(r.where + "omega0", c.omega0_rad_s, "must be finite [rad/s]");
  c.omega0_j_rad_s = r.number("omega0_j", 0.0);
  if (!std::isfinite(c.omega0_j_rad_s)) reject(r.where + "omega0_j", c.omega0_j_rad_s, "must be finite [rad/s]");
  if (c.omega0_j_rad_s != 0 && c.partner != Partner::disc)
    reject(r.where + "omega0_j", c.omega0_j_rad_s, "is the spin of a disc partner: only with partner \"disc\"");
  c.drum_omega_rad_s = r.number("drum_omega_rad_s", 0.0);
  if (!std::isfinite(c.drum_omega_rad_s))
    reject(r.where + "drum_omega_rad_s", c.drum_omega_rad_s, "must be finite [rad/s]");
  if (c.drum_omega_rad_s != 0 && c.partner != Partner::concave_wall)
    reject(r.where + "drum_omega_rad_s", c.drum_omega_rad_s, "turns the drum wall: only with partner \"concave_wall\"");
  c.tangential_law = parse_tangential_law(r.where + "tangential_law", r.text("tangential_law", "truncated"));
  c.wall_geometry = parse_wall_geometry(r.where + "wall_geometry", r.text("wall_geometry", "concave"));
  if (c.wall_geometry != WallGeometry::concave && c.partner != Partner::concave_wall)
    reject(r.where + "wall_geometry", "\"convex_particle\"", "is the drum wall's: only with partner \"concave_wall\"");
  c.lever_arm = parse_lever_arm(r.where + "lever_arm", r.text("lever_arm", "radius"));
  if (c.lever_arm != LeverArm::radius && c.partner != Partner::disc)
    reject(r.where + "lever_arm", "\"contact_point\"",
           "is a disc pair's (a wall keeps r_i): only with partner \"disc\"");
  c.mu = r.number("mu", 0.0);
  if (!(c.mu >= 0) || !std::isfinite(c.mu)) reject(r.where + "mu", c.mu, "must be a finite number >= 0");
  c.c_tn = r.number("C_tn", 3.21);
  r.positive("C_tn", c.c_tn, "(3.21 as printed, or 3.2180654597 exact)");
  c.drum_radius_m = r.number("R_drum", 0.1);
  r.positive("R_drum", c.drum_radius_m, "[m]");
  if (c.partner == Partner::concave_wall && !(c.drum_radius_m > 2 * c.radius_i_m))
    reject(r.where + "R_drum", c.drum_radius_m, "must exceed the disc diameter 2 r_i");
  c.end = parse_end_criterion(r.where + "end_criterion", r.text("end_criterion"));
  const bool has_a = r.inputs.contains("A"), has_e = r.inputs.contains("restitution");
  if (has_a == has_e)
    reject(r.where + "A", has_a ? "given with restitution" : "(missing)",
           "give exactly one of A [s] or restitution (with restitution_speed [m/s])");
  if (has_a) {
    c.dissipation_a_s = r.number("A");
    if (!(c.dissipation_a_s >= 0) || !std::isfinite(c.dissipation_a_s))
      reject(r.where + "A", c.dissipation_a_s, "must be a finite number >= 0 [s]");
  } else {
    const double e = r.number("restitution");
    if (!(e > 0 && e <= 1)) reject(r.where + "restitution", e, "must lie in (0, 1]");
    const double v_ref = r.number("restitution_speed", c.impact_speed_m_s);
    r.positive("restitution_speed", v_ref, "[m/s]");
    c.restitution_target = e;
    c.restitution_speed_m_s = v_ref;
    c.dissipation_a_s = dissipation_for_restitution(c, e, v_ref);
  }
  r.find("partner");
  for (const auto& [key, value] : r.inputs.items()) {
    static const std::set<std::string> known = {"partner",
                                                "E_i",
                                                "nu_i",
                                                "E_j",
                                                "nu_j",
                                                "rho_i",
                                                "rho_j",
                                                "r_i",
                                                "r_j",
                                                "thickness",
                                                "A",
                                                "restitution",
                                                "restitution_speed",
                                                "impact_speed",
                                                "impact_angle_deg",
                                                "omega0",
                                                "mu",
                                                "C_tn",
                                                "end_criterion",
                                                "R_drum",
                                                "omega0_j",
                                                "drum_omega_rad_s",
                                                "tangential_law",
                                                "wall_geometry",
                                                "lever_arm"};
    if (!known.count(key)) reject(r.where + key, shown(value), "unknown key");
  }
  if (j.contains("outputs") && j["outputs"].is_object())
    for (const auto& [key, value] : j["outputs"].items())
      if (value.is_number()) c.published[key] = value.get<double>();
  return c;
}
}  // namespace

std::vector<CollisionCase> parse_cases(const std::string& text, const std::string& origin) {
  json doc;
  try {
    std::vector<std::set<std::string>> keys;  // of each object open, innermost last
    doc = json::parse(text, [&](int depth, json::parse_event_t event, json& parsed) {
      if (depth > kMaxDepth)
        reject(origin, "(nested " + std::to_string(depth) + " deep)",
               "a case file must nest at most " + std::to_string(kMaxDepth) + " levels deep");
      if (event == json::parse_event_t::object_start) keys.emplace_back();
      if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
      // JSON leaves a repeated key to the reader (RFC 8259 4); nlohmann keeps the last silently
      if (event == json::parse_event_t::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
        reject(origin, "\"" + parsed.get<std::string>() + "\"",
               "a key given twice in one object; allowed: each key once");
      return true;
    });
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number beyond a double (1e505)
    reject(origin, "(not JSON)", std::string("the file must be JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("cases") || !doc["cases"].is_array())
    reject(origin + ": cases", "(missing)", "the file must hold an object with a \"cases\" array");
  std::vector<CollisionCase> out;
  std::set<std::string> ids;
  for (std::size_t k = 0; k < doc["cases"].size(); ++k) {
    out.push_back(parse_case(doc["cases"][k], k));
    if (!ids.insert(out.back().id).second)
      reject("cases[" + std::to_string(k) + "].id", out.back().id, "ids must be unique");
  }
  if (out.empty()) reject(origin + ": cases", "[]", "at least one case is required");
  return out;
}

std::string read_case_file(const std::string& path) {
  return read_input_file(path, "case file", "a collision case file for --cases (JSON, docs/verification.md)");
}

std::vector<CollisionCase> load_cases(const std::string& path) { return parse_cases(read_case_file(path), path); }

}  // namespace drumdem::verification
