#include "src/drum/scene_io.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

#include "integrators/integrator.hpp"
#include "src/drum/toml_guard.hpp"
#include "src/error.hpp"

namespace drumdem::drum {

namespace {

// The source name given to values parsed from --set, so messages can say where they came from.
constexpr std::string_view kOverrideOrigin = "--set";

// ---------------------------------------------------------------------------------------------
// Text of values, for TOML output and for messages.

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;  // shortest exact form
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";      // stays a TOML float
  return s;
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// A node as the user wrote it, for "key = value" in messages.
std::string describe(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return number_text(f->get());
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* s = n.as_string()) return quoted(s->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (n.is_table()) return "(a table)";
  if (const auto* a = n.as_array()) {  // element by element: toml++ 3.3's array printer has undefined
    std::string out = "[";             // behaviour for floats below 0.1 (docs/reliability.md)
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + describe(*a->get(k));
    return out + "]";
  }
  std::ostringstream os;
  n.visit([&os](const auto& x) { os << x; });
  return os.str();
}

// " (scene.toml line 12)" where toml++ knows the source, "" for nodes the program made.
std::string location(const toml::node& n) {
  const toml::source_region& s = n.source();
  if (!s.path || s.path->empty()) return "";
  if (*s.path == kOverrideOrigin) return " (from --set)";
  return " (" + *s.path + " line " + std::to_string(s.begin.line) + ")";
}

[[noreturn]] void wrong_type(const toml::node& n, const std::string& key, const std::string& expected) {
  reject(key, describe(n), "must be " + expected + location(n));
}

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

DrumSpec read_drum(const toml::table& t) {
  DrumSpec d;
  TableReader r(t, "drum");
  r.read("diameter_m", d.diameter_m);
  r.read("thickness_m", d.thickness_m);
  r.read("rotation_rpm", d.rotation_rpm);
  r.read("clockwise", d.clockwise);
  r.read("spin_up_s", d.spin_up_s);
  r.read("wall_material", d.wall_material);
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
  std::string end = to_string(c.end);
  r.read("end_criterion", end);
  try {
    c.end = parse_end_criterion(r.key_path("end_criterion"), end);
  } catch (const InputError& err) {
    throw InputError(err.what() + location(*t.get("end_criterion")));
  }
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

// The scene a table describes, defaults for what it leaves out; no range checks.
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

toml::table parse_table(const std::string& text, const std::string& origin) {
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

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) reject("scene file", quoted(path), "cannot be opened for reading");
  std::ostringstream os;
  os << in.rdbuf();
  if (in.bad()) reject("scene file", quoted(path), "could not be read");
  return os.str();
}

Scene scene_from_file(const std::string& path) { return scene_from_table(parse_table(read_file(path), path)); }

// ---------------------------------------------------------------------------------------------
// --set overrides.

struct PathStep {
  std::string key;                   // a table key, or
  std::optional<std::size_t> index;  // an array index
};

[[noreturn]] void bad_assignment(const std::string& assignment) {
  reject("--set", quoted(assignment),
         "must be key=value with a dotted key, e.g. drum.rotation_rpm=100 or species[0].radius_m=2e-3");
}

std::optional<std::size_t> parse_index(std::string_view digits) {
  std::size_t i = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), i);
  if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size()) return std::nullopt;
  return i;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return "";
  return std::string(s.substr(b, s.find_last_not_of(" \t") - b + 1));
}

// "species[0].radius_m" or "species.0.radius_m" -> species, [0], radius_m.
std::vector<PathStep> split_key(const std::string& key, const std::string& assignment) {
  std::vector<PathStep> steps;
  std::string_view rest = key;
  while (true) {
    const std::string_view segment = rest.substr(0, rest.find('.'));
    const std::string_view name = segment.substr(0, segment.find('['));
    if (auto i = parse_index(name)) {
      steps.push_back({"", i});
    } else if (!name.empty()) {
      steps.push_back({std::string(name), std::nullopt});
    } else {
      bad_assignment(assignment);
    }
    for (std::string_view idx = segment.substr(name.size()); !idx.empty();) {
      const auto close = idx.find(']');
      const auto i = close == std::string_view::npos ? std::nullopt : parse_index(idx.substr(1, close - 1));
      if (!i) bad_assignment(assignment);
      steps.push_back({"", i});
      idx = idx.substr(close + 1);
    }
    if (segment.size() == rest.size()) return steps;
    rest = rest.substr(segment.size() + 1);
  }
}

std::string step_text(const std::string& path, const PathStep& s) {
  if (s.index) return path + "[" + std::to_string(*s.index) + "]";
  return path.empty() ? s.key : path + "." + s.key;
}

// The value of an assignment as a one-key table {value = ...}: a TOML value, or else the text
// as a string (bare words like gear5 or #ff0000).
toml::table parse_value(const std::string& text) {
  try {
    const std::string line = "value = " + text;
    if (!non_ascii_outside_strings(line)) {  // else not a TOML value (and toml++ 3.3 would meet undefined behaviour)
      toml::table t = toml::parse(line, std::string_view(kOverrideOrigin));
      if (t.size() == 1 && t.contains("value")) return t;
    }
  } catch (const toml::parse_error&) {
  }
  toml::table t;
  t.insert("value", trim(text));
  return t;
}

// The child of node at step, created (as a table, or an array if the next step is an index)
// if absent; an array may grow by one entry at its end.
toml::node& child(toml::node& node, const PathStep& step, const PathStep& next, const std::string& path) {
  const std::string here = step_text(path, step);
  if (step.index) {
    toml::array* a = node.as_array();
    if (!a) reject(path, describe(node), "is not an array; cannot take entry [" + std::to_string(*step.index) + "]");
    if (*step.index == a->size()) a->push_back(toml::table{});
    if (*step.index > a->size())
      reject(here, "(absent)", "no such entry; " + path + " has " + std::to_string(a->size()) +
                                   " entries (an index equal to that count appends one)");
    return *a->get(*step.index);
  }
  toml::table* t = node.as_table();
  if (!t) reject(path, describe(node), "is not a table; cannot set " + here + " under it");
  if (!t->contains(step.key)) {
    if (next.index) t->insert(step.key, toml::array{});
    else t->insert(step.key, toml::table{});
  }
  return *t->get(step.key);
}

// The partner of a key of which a material may give only one.
std::optional<std::string> exclusive_partner(const std::string& key) {
  if (key == "dissipation_a_s") return "restitution";
  if (key == "restitution") return "dissipation_a_s";
  return std::nullopt;
}

void assign(toml::node& parent, const PathStep& last, toml::node&& value, const std::string& path) {
  const std::string here = step_text(path, last);
  if (last.index) {
    toml::array* a = parent.as_array();
    if (!a) reject(path, describe(parent), "is not an array; cannot set " + here);
    if (*last.index > a->size())
      reject(here, "(absent)", "no such entry; " + path + " has " + std::to_string(a->size()) + " entries");
    value.visit([&](auto&& v) {
      if (*last.index == a->size()) a->push_back(std::move(v));
      else a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(*last.index), std::move(v));
    });
    return;
  }
  toml::table* t = parent.as_table();
  if (!t) reject(path, describe(parent), "is not a table; cannot set " + here + " under it");
  if (auto partner = exclusive_partner(last.key)) t->erase(*partner);
  value.visit([&](auto&& v) { t->insert_or_assign(last.key, std::move(v)); });
}

// ---------------------------------------------------------------------------------------------
// Writing.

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

// ---------------------------------------------------------------------------------------------
// Validation helpers: each rejects with "key = value: allowed".

void finite_positive(const std::string& key, double v, const std::string& unit) {
  if (!(v > 0) || !std::isfinite(v)) reject(key, v, "must be a finite number > 0 [" + unit + "]");
}
void finite_non_negative(const std::string& key, double v, const std::string& unit) {
  if (!(v >= 0) || !std::isfinite(v)) reject(key, v, "must be a finite number >= 0 [" + unit + "]");
}
void open_interval(const std::string& key, double v, double lo, double hi) {
  if (!(v > lo && v < hi))
    reject(key, v, "must lie in (" + number_text(lo) + ", " + number_text(hi) + ")");
}

std::vector<std::string> material_names(const Scene& s) {
  std::vector<std::string> names;
  for (const MaterialSpec& m : s.materials) names.push_back(m.name);
  return names;
}

void known_material(const Scene& s, const std::string& key, const std::string& name) {
  const std::vector<std::string> names = material_names(s);
  if (std::find(names.begin(), names.end(), name) == names.end())
    reject(key, quoted(name), "must name one of the [[materials]]: " + join(names));
}

void valid_name(const std::string& key, const std::string& name, std::vector<std::string>& seen) {
  if (name.empty()) reject(key, quoted(name), "must be a non-empty name");
  if (std::find(seen.begin(), seen.end(), name) != seen.end())
    reject(key, quoted(name), "must be unique; an earlier entry has the same name");
  seen.push_back(name);
}

bool is_colour(const std::string& c) {
  return c.size() == 7 && c[0] == '#' &&
         std::all_of(c.begin() + 1, c.end(), [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)); });
}

// Area of the circular segment of height h in a circle of radius r: the fill at rest.
double segment_area_m2(double r, double h) {
  return r * r * std::acos((r - h) / r) - (r - h) * std::sqrt(2 * r * h - h * h);
}

void validate_drum(const Scene& s) {
  const DrumSpec& d = s.drum;
  finite_positive("drum.diameter_m", d.diameter_m, "m");
  finite_positive("drum.thickness_m", d.thickness_m, "m");
  finite_non_negative("drum.rotation_rpm", d.rotation_rpm, "rpm");
  finite_non_negative("drum.spin_up_s", d.spin_up_s, "s");
  known_material(s, "drum.wall_material", d.wall_material);
  finite_non_negative("gravity_m_s2", s.gravity_m_s2, "m/s^2");
}

void validate_material(const MaterialSpec& m, const std::string& p) {
  finite_positive(p + "youngs_modulus_pa", m.youngs_modulus_pa, "Pa");
  open_interval(p + "poisson_ratio", m.poisson_ratio, -1.0, 0.5);
  if (m.dissipation_a_s && m.restitution)
    reject(p + "dissipation_a_s", *m.dissipation_a_s,
           "give exactly one of dissipation_a_s and restitution; this material also has restitution = " +
               number_text(*m.restitution));
  if (!m.dissipation_a_s && !m.restitution)
    reject(p + "restitution", "(none)", "give exactly one of dissipation_a_s [s] and restitution");
  if (m.dissipation_a_s) finite_non_negative(p + "dissipation_a_s", *m.dissipation_a_s, "s");
  if (m.restitution && !(*m.restitution > 0 && *m.restitution <= 1))
    reject(p + "restitution", *m.restitution, "must lie in (0, 1]");
  finite_positive(p + "restitution_speed_m_s", m.restitution_speed_m_s, "m/s");
}

void validate_materials(const Scene& s) {
  if (s.materials.empty()) reject("materials", "[]", "at least one [[materials]] entry is needed");
  std::vector<std::string> seen;
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    const std::string p = "materials[" + std::to_string(i) + "].";
    valid_name(p + "name", s.materials[i].name, seen);
    validate_material(s.materials[i], p);
  }
}

void validate_species(const Scene& s) {
  if (s.species.size() < 2)
    reject("species", std::to_string(s.species.size()) + (s.species.size() == 1 ? " entry" : " entries"),
           "at least 2 [[species]] are needed: chi uses species[0] as b and species[1] as s");
  std::vector<std::string> seen;
  double sum = 0;
  for (std::size_t i = 0; i < s.species.size(); ++i) {
    const SpeciesSpec& sp = s.species[i];
    const std::string p = "species[" + std::to_string(i) + "].";
    valid_name(p + "name", sp.name, seen);
    finite_positive(p + "radius_m", sp.radius_m, "m");
    finite_positive(p + "density_kg_m3", sp.density_kg_m3, "kg/m^3");
    known_material(s, p + "material", sp.material);
    if (!is_colour(sp.colour)) reject(p + "colour", quoted(sp.colour), "must be \"#rrggbb\" (hex digits)");
    finite_positive(p + "volume_fraction", sp.volume_fraction, "1");
    sum += sp.volume_fraction;
  }
  if (!(std::abs(sum - 1.0) <= 1e-9))
    reject("sum of species[*].volume_fraction", sum, "the volume fractions must sum to 1 (within 1e-9)");
}

void validate_fill(const Scene& s) {
  const FillSpec& f = s.fill;
  open_interval("fill.height_fraction", f.height_fraction, 0.0, 1.0);
  open_interval("fill.packing_fraction", f.packing_fraction, 0.0, 0.9);
  finite_non_negative("fill.settle_max_s", f.settle_max_s, "s");
  finite_positive("fill.settle_speed_m_s", f.settle_speed_m_s, "m/s");
}

// The discs must fit in the drum, the fill must be at least one disc deep, and every species
// must have at least one disc at the stated packing fraction.
void validate_fill_fits(const Scene& s) {
  const double radius = s.drum.diameter_m / 2, height = s.fill.height_fraction * s.drum.diameter_m;
  double largest = 0;
  for (std::size_t i = 0; i < s.species.size(); ++i) {
    const double r = s.species[i].radius_m;
    if (2 * r >= radius)
      reject("species[" + std::to_string(i) + "].radius_m", r,
             "the disc diameter must be smaller than the drum radius D/2 = " + number_text(radius) + " m");
    largest = std::max(largest, r);
  }
  if (height < 2 * largest)
    reject("fill.height_fraction", s.fill.height_fraction,
           "the fill height " + number_text(height) + " m must be at least one diameter of the largest disc (" +
               number_text(2 * largest) + " m)");
  const double disc_area = s.fill.packing_fraction * segment_area_m2(radius, height);
  for (std::size_t i = 0; i < s.species.size(); ++i) {
    const SpeciesSpec& sp = s.species[i];
    const double count = disc_area * sp.volume_fraction / (std::numbers::pi * sp.radius_m * sp.radius_m);
    if (count < 1)
      reject("species[" + std::to_string(i) + "].volume_fraction", sp.volume_fraction,
             "gives " + number_text(count) + " discs in the fill; at least 1 disc per species is needed");
  }
}

void validate_time_step(const Scene& s) {
  const TimeStepSpec& t = s.time_step;
  if (t.dt_s) finite_positive("time_step.dt_s", *t.dt_s, "s");
  if (!(t.fraction_of_tc > 0 && t.fraction_of_tc <= 0.2))
    reject("time_step.fraction_of_tc", t.fraction_of_tc, "must lie in (0, 0.2]");
  finite_positive("time_step.tc_impact_speed_m_s", t.tc_impact_speed_m_s, "m/s");
}

void validate_integrator(const Scene& s) {
  std::vector<std::string> names;
  for (const IntegratorInfo& i : available_integrators()) names.push_back(i.name);
  if (std::find(names.begin(), names.end(), s.integrator) == names.end())
    reject("integrator", quoted(s.integrator), "allowed: " + join(names));
  finite_positive("neighbour_skin_m", s.neighbour_skin_m, "m");
}

void validate_output(const Scene& s) {
  const OutputSpec& o = s.output;
  finite_positive("output.rotations", o.rotations, "rotations");
  finite_positive("output.sample_every_rotations", o.sample_every_rotations, "rotations");
  finite_non_negative("output.fine_sample_s", o.fine_sample_s, "s");
  for (std::size_t i = 0; i < o.snapshot_rotations.size(); ++i) {
    const double r = o.snapshot_rotations[i];
    if (!(r >= 0 && r <= o.rotations))
      reject("output.snapshot_rotations[" + std::to_string(i) + "]", r,
             "must lie in [0, output.rotations = " + number_text(o.rotations) + "]");
  }
  finite_non_negative("output.checkpoint_every_rotations", o.checkpoint_every_rotations, "rotations");  // 0: off
  if (!(o.summary_last_rotations > 0 && o.summary_last_rotations <= o.rotations))
    reject("output.summary_last_rotations", o.summary_last_rotations,
           "must lie in (0, output.rotations = " + number_text(o.rotations) + "]");
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Scene parse_scene(const std::string& toml_text, const std::string& origin) {
  Scene s = scene_from_table(parse_table(toml_text, origin));
  validate(s);
  return s;
}

Scene load_scene(const std::string& path) { return load_scene(path, {}); }

Scene load_scene(const std::string& path_or_empty, const std::vector<std::string>& overrides) {
  Scene s;  // the built-in S-type scene, unless a file is given
  if (!path_or_empty.empty()) s = scene_from_file(path_or_empty);
  return apply_overrides(s, overrides);
}

Scene apply_overrides(const Scene& scene, const std::vector<std::string>& overrides) {
  Scene s = scene;
  if (!overrides.empty()) {
    // Overrides act on the resolved scene, so every default key and entry exists to be set.
    toml::table t = parse_table(to_toml(s), "");
    for (const std::string& o : overrides) apply_override(t, o);
    s = scene_from_table(t);
  }
  validate(s);
  return s;
}

void apply_override(toml::table& scene_table, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) bad_assignment(assignment);
  const std::vector<PathStep> steps = split_key(trim(assignment.substr(0, eq)), assignment);
  if (steps.front().index) bad_assignment(assignment);
  toml::node* node = &scene_table;
  std::string path;
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    node = &child(*node, steps[i], steps[i + 1], path);
    path = step_text(path, steps[i]);
  }
  toml::table value = parse_value(assignment.substr(eq + 1));
  assign(*node, steps.back(), std::move(*value.get("value")), path);
}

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

void validate(const Scene& s) {
  if (s.name.empty()) reject("name", quoted(s.name), "must be a non-empty name");
  validate_materials(s);
  validate_drum(s);
  validate_species(s);
  validate(s.contact, "contact.");
  validate_fill(s);
  validate_fill_fits(s);
  validate_time_step(s);
  validate_integrator(s);
  validate_output(s);
}

void check_time_step(const Scene& s, double dt_s, double smallest_tc_s) {
  const double ratio = dt_s / smallest_tc_s;
  if (ratio <= 0.2) return;
  char tc[32], r[32];
  std::snprintf(tc, sizeof tc, "%.2e", smallest_tc_s);
  std::snprintf(r, sizeof r, "%.2g", ratio);
  const std::string allowed = std::string("the smallest contact time t_c = ") + tc + " s; allowed: at most 0.2 t_c";
  if (s.time_step.dt_s) reject("time_step.dt_s", dt_s, std::string("is ") + r + " × " + allowed);
  reject("time_step.fraction_of_tc", s.time_step.fraction_of_tc,
         "gives dt_s = " + number_text(dt_s) + " s, " + r + " × " + allowed);
}

}  // namespace drumdem::drum
