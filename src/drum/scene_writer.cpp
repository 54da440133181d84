// The TOML writer of scenes (scene_writer.hpp): one key line per field, in docs/scenes.md's order.
#include "src/drum/scene_writer.hpp"

#include <cstdint>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "src/drum/scene_text.hpp"

namespace drumdem::drum {

using namespace scene_text;

namespace {

std::string toml_value(double v) { return number_text(v); }
std::string toml_value(bool v) { return v ? "true" : "false"; }
std::string toml_value(const std::string& v) { return quoted(v); }
std::string toml_value(std::uint64_t v) { return std::to_string(v); }
std::string toml_value(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number_text(v[i]);
  return out + "]";
}

class TomlWriter {
 public:
  template <class T>
  void key(std::string_view k, const T& v) {
    os_ << k << " = " << toml_value(v) << "\n";
  }
  template <class T>
  void key(std::string_view k, const std::optional<T>& v) {
    if (v) key(k, *v);
  }
  void header(std::string_view h) { os_ << "\n" << h << "\n"; }
  std::string str() const { return os_.str(); }

 private:
  std::ostringstream os_;
};

}  // namespace

std::string to_toml(const Scene& s) {
  TomlWriter w;
  w.key("name", s.name);
  w.key("integrator", s.integrator);
  w.key("gravity_m_s2", s.gravity_m_s2);
  w.key("neighbour_skin_m", s.neighbour_skin_m);
  w.header("[drum]");
  w.key("diameter_m", s.drum.diameter_m);
  w.key("thickness_m", s.drum.thickness_m);
  w.key("rotation_rpm", s.drum.rotation_rpm);
  w.key("clockwise", s.drum.clockwise);
  w.key("spin_up_s", s.drum.spin_up_s);
  w.key("wall_material", s.drum.wall_material);
  w.key("wall_geometry", std::string(to_string(s.drum.wall_geometry)));
  w.key("wall_friction_mu", s.drum.wall_friction_mu);  // written only when given: older scenes read the same
  for (const MaterialSpec& m : s.materials) {
    w.header("[[materials]]");
    w.key("name", m.name);
    w.key("youngs_modulus_pa", m.youngs_modulus_pa);
    w.key("poisson_ratio", m.poisson_ratio);
    w.key("dissipation_a_s", m.dissipation_a_s);
    w.key("restitution", m.restitution);
    w.key("restitution_speed_m_s", m.restitution_speed_m_s);
  }
  for (const SpeciesSpec& sp : s.species) {
    w.header("[[species]]");
    w.key("name", sp.name);
    w.key("radius_m", sp.radius_m);
    w.key("density_kg_m3", sp.density_kg_m3);
    w.key("material", sp.material);
    w.key("colour", sp.colour);
    w.key("volume_fraction", sp.volume_fraction);
  }
  w.header("[contact]");
  w.key("friction_mu", s.contact.friction_mu);
  w.key("c_tn", s.contact.c_tn);
  w.key("end_criterion", std::string(to_string(s.contact.end)));
  w.key("tangential_law", std::string(to_string(s.contact.tangential_law)));
  w.key("lever_arm", std::string(to_string(s.contact.lever_arm)));
  w.key("impact_speed_floor_m_s", s.contact.impact_speed_floor_m_s);
  w.key("max_overlap_fraction", s.contact.max_overlap_fraction);
  w.header("[fill]");
  w.key("height_fraction", s.fill.height_fraction);
  w.key("packing_fraction", s.fill.packing_fraction);
  w.key("seed", s.fill.seed);
  w.key("settle_max_s", s.fill.settle_max_s);
  w.key("settle_speed_m_s", s.fill.settle_speed_m_s);
  w.header("[time_step]");
  w.key("dt_s", s.time_step.dt_s);
  w.key("fraction_of_tc", s.time_step.fraction_of_tc);
  w.key("tc_impact_speed_m_s", s.time_step.tc_impact_speed_m_s);
  w.header("[output]");
  w.key("rotations", s.output.rotations);
  w.key("sample_every_rotations", s.output.sample_every_rotations);
  w.key("fine_sample_s", s.output.fine_sample_s);
  w.key("snapshot_rotations", s.output.snapshot_rotations);
  w.key("vtk", s.output.vtk);
  w.key("checkpoint_every_rotations", s.output.checkpoint_every_rotations);
  w.key("summary_last_rotations", s.output.summary_last_rotations);
  return w.str();
}

}  // namespace drumdem::drum
