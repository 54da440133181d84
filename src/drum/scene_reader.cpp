// Reading a scene from TOML (scene_reader.hpp): a TableReader per table, one read_* per section.
#include "src/drum/scene_reader.hpp"

#include <algorithm>
#include <optional>
#include <string_view>
#include <vector>

#include "src/drum/scene_text.hpp"
#include "src/drum/toml_guard.hpp"
#include "src/error.hpp"
#include "src/input_file.hpp"

namespace drumdem::drum {

using namespace scene_text;

namespace {

// ---------------------------------------------------------------------------------------------
// Reading: one TableReader per TOML table. It knows every key it was asked for, so finish()
// can reject the others and list the allowed ones.

double as_number(const toml::node& n, const std::string& key) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  wrong_type(n, key, "a number");
}

struct Entry {  // one table of an array of tables, e.g. species[1]
  const toml::table* table;
  std::string path;
};

class TableReader {
 public:
  TableReader(const toml::table& table, std::string path) : table_(table), path_(std::move(path)) {}

  std::string key_path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  bool has(std::string_view key) const { return table_.contains(key); }

  const toml::node* get(std::string_view key) {
    known_.emplace_back(key);
    return table_.get(key);
  }

  void read(std::string_view key, double& out) {
    if (const toml::node* n = get(key)) out = as_number(*n, key_path(key));
  }
  void read(std::string_view key, std::optional<double>& out) {
    if (const toml::node* n = get(key)) out = as_number(*n, key_path(key));
  }
  void read(std::string_view key, bool& out) {
    const toml::node* n = get(key);
    if (!n) return;
    if (!n->is_boolean()) wrong_type(*n, key_path(key), "true or false");
    out = n->as_boolean()->get();
  }
  void read(std::string_view key, std::string& out) {
    const toml::node* n = get(key);
    if (!n) return;
    if (!n->is_string()) wrong_type(*n, key_path(key), "a string in quotes");
    out = n->as_string()->get();
  }
  void read(std::string_view key, std::uint64_t& out) {
    const toml::node* n = get(key);
    if (!n) return;
    if (!n->is_integer() || n->as_integer()->get() < 0) wrong_type(*n, key_path(key), "an integer >= 0");
    out = static_cast<std::uint64_t>(n->as_integer()->get());
  }
  void read(std::string_view key, std::vector<double>& out) {
    const toml::node* n = get(key);
    if (!n) return;
    if (!n->is_array()) wrong_type(*n, key_path(key), "an array of numbers, e.g. [1.0, 2.5]");
    out.clear();
    const toml::array& a = *n->as_array();
    for (std::size_t i = 0; i < a.size(); ++i)
      out.push_back(as_number(*a.get(i), key_path(key) + "[" + std::to_string(i) + "]"));
  }

  // A sub-table ([drum]), or nullptr if absent.
  const toml::table* table(std::string_view key) {
    const toml::node* n = get(key);
    if (n && !n->is_table()) wrong_type(*n, key_path(key), "a table, [" + key_path(key) + "]");
    return n ? n->as_table() : nullptr;
  }

  // The entries of an array of tables ([[species]]), or nullopt if absent.
  std::optional<std::vector<Entry>> entries(std::string_view key) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    const std::string path = key_path(key);
    if (!n->is_array()) wrong_type(*n, path, "an array of tables, [[" + path + "]]");
    std::vector<Entry> out;
    const toml::array& a = *n->as_array();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      if (!a.get(i)->is_table()) wrong_type(*a.get(i), p, "a table, one [[" + path + "]] entry");
      out.push_back({a.get(i)->as_table(), p});
    }
    return out;
  }

  // Every key of the table must have been asked for.
  void finish() const {
    for (auto&& [k, v] : table_) {
      if (std::find(known_.begin(), known_.end(), k.str()) != known_.end()) continue;
      const std::string where = path_.empty() ? "at the top level" : "in " + path_;
      reject(key_path(k.str()), describe(v), "unknown key; allowed " + where + ": " + join(known_) + location(v));
    }
  }

 private:
  const toml::table& table_;
  std::string path_;
  std::vector<std::string> known_;
};

// A key with a fixed set of string values (an enum E): parse(key path, text) throws InputError
// naming the key, the value and the allowed values; the file location is added.
template <class E>
void read_choice(TableReader& r, const toml::table& t, const char* key, E& value,
                 E (*parse)(const std::string&, const std::string&)) {
  std::string text = to_string(value);
  r.read(key, text);
  try {
    value = parse(r.key_path(key), text);
  } catch (const InputError& err) {
    throw InputError(err.what() + location(*t.get(key)));
  }
}

DrumSpec read_drum(const toml::table& t) {
  DrumSpec d;
  TableReader r(t, "drum");
  r.read("diameter_m", d.diameter_m);
  r.read("thickness_m", d.thickness_m);
  r.read("rotation_rpm", d.rotation_rpm);
  r.read("clockwise", d.clockwise);
  r.read("spin_up_s", d.spin_up_s);
  r.read("wall_material", d.wall_material);
  read_choice(r, t, "wall_geometry", d.wall_geometry, parse_wall_geometry);
  r.read("wall_friction_mu", d.wall_friction_mu);
  r.finish();
  return d;
}

MaterialSpec read_material(const Entry& e) {
  MaterialSpec m;
  TableReader r(*e.table, e.path);
  r.read("name", m.name);
  r.read("youngs_modulus_pa", m.youngs_modulus_pa);
  r.read("poisson_ratio", m.poisson_ratio);
  r.read("dissipation_a_s", m.dissipation_a_s);
  r.read("restitution", m.restitution);
  r.read("restitution_speed_m_s", m.restitution_speed_m_s);
  // The default restitution applies only to a material that gives no dissipation_a_s.
  if (r.has("dissipation_a_s") && !r.has("restitution")) m.restitution.reset();
  r.finish();
  return m;
}

SpeciesSpec read_species(const Entry& e) {
  SpeciesSpec s;
  TableReader r(*e.table, e.path);
  r.read("name", s.name);
  r.read("radius_m", s.radius_m);
  r.read("density_kg_m3", s.density_kg_m3);
  r.read("material", s.material);
  r.read("colour", s.colour);
  r.read("volume_fraction", s.volume_fraction);
  r.finish();
  return s;
}

ContactSettings read_contact(const toml::table& t) {
  ContactSettings c;
  TableReader r(t, "contact");
  r.read("friction_mu", c.friction_mu);
  r.read("c_tn", c.c_tn);
  read_choice(r, t, "end_criterion", c.end, parse_end_criterion);
  read_choice(r, t, "tangential_law", c.tangential_law, parse_tangential_law);
  read_choice(r, t, "lever_arm", c.lever_arm, parse_lever_arm);
  r.read("impact_speed_floor_m_s", c.impact_speed_floor_m_s);
  r.read("max_overlap_fraction", c.max_overlap_fraction);
  r.finish();
  return c;
}

FillSpec read_fill(const toml::table& t) {
  FillSpec f;
  TableReader r(t, "fill");
  r.read("height_fraction", f.height_fraction);
  r.read("packing_fraction", f.packing_fraction);
  r.read("seed", f.seed);
  r.read("settle_max_s", f.settle_max_s);
  r.read("settle_speed_m_s", f.settle_speed_m_s);
  r.finish();
  return f;
}

TimeStepSpec read_time_step(const toml::table& t) {
  TimeStepSpec ts;
  TableReader r(t, "time_step");
  r.read("dt_s", ts.dt_s);
  r.read("fraction_of_tc", ts.fraction_of_tc);
  r.read("tc_impact_speed_m_s", ts.tc_impact_speed_m_s);
  r.finish();
  return ts;
}

OutputSpec read_output(const toml::table& t) {
  OutputSpec o;
  TableReader r(t, "output");
  r.read("rotations", o.rotations);
  r.read("sample_every_rotations", o.sample_every_rotations);
  r.read("fine_sample_s", o.fine_sample_s);
  r.read("snapshot_rotations", o.snapshot_rotations);
  r.read("vtk", o.vtk);
  r.read("checkpoint_every_rotations", o.checkpoint_every_rotations);
  r.read("summary_last_rotations", o.summary_last_rotations);
  r.finish();
  return o;
}

}  // namespace

Scene scene_from_table(const toml::table& root) {
  Scene s;
  TableReader r(root, "");
  r.read("name", s.name);
  if (const toml::table* t = r.table("drum")) s.drum = read_drum(*t);
  r.read("gravity_m_s2", s.gravity_m_s2);
  if (auto list = r.entries("materials")) {
    s.materials.clear();
    for (const Entry& e : *list) s.materials.push_back(read_material(e));
  }
  if (auto list = r.entries("species")) {
    s.species.clear();
    for (const Entry& e : *list) s.species.push_back(read_species(e));
  }
  if (const toml::table* t = r.table("contact")) s.contact = read_contact(*t);
  if (const toml::table* t = r.table("fill")) s.fill = read_fill(*t);
  if (const toml::table* t = r.table("time_step")) s.time_step = read_time_step(*t);
  r.read("integrator", s.integrator);
  r.read("neighbour_skin_m", s.neighbour_skin_m);
  if (const toml::table* t = r.table("output")) s.output = read_output(*t);
  r.finish();
  return s;
}

toml::table parse_scene_table(const std::string& text, const std::string& origin) {
  if (const auto bad = non_ascii_outside_strings(text))  // toml++ 3.3 would meet undefined behaviour
    throw InputError((origin.empty() ? std::string("scene") : origin) + " line " + std::to_string(bad->line) +
                     ", column " + std::to_string(bad->column) + ": not valid TOML: " + bad->code_point +
                     " outside a string or a comment; allowed there: ASCII only (numbers as 1.5e-3)");
  try {
    return toml::parse(std::string_view(text), std::string_view(origin));
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw InputError((origin.empty() ? std::string("scene") : origin) + " line " + std::to_string(at.line) +
                     ", column " + std::to_string(at.column) + ": not valid TOML: " + std::string(e.description()));
  }
}

Scene scene_from_file(const std::string& path) {
  return scene_from_table(
      parse_scene_table(read_input_file(path, "scene file", "a scene file (TOML, docs/scenes.md)"), path));
}

}  // namespace drumdem::drum
