// Reading and validating a sweep plan, and numbering its points (docs/sweep.md "Plans").
#include "src/sweep/plan.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "src/error.hpp"
#include "src/input_file.hpp"

namespace drumdem::sweep {

namespace fs = std::filesystem;

namespace {

// A plan this big is a typing error, not a study (and would overflow nothing, but fill a disk).
constexpr std::size_t kMaxPoints = 100000;

std::string shortest_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// A node's TOML text, as `--set` reads it back (toml++ writes strings and arrays).
std::string toml_text(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) {
    std::string s = shortest_number(f->get());
    if (s.find_first_of(".ein") == std::string::npos) s += ".0";  // stays a TOML float
    return s;
  }
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + toml_text(*a->get(k));
    return out + "]";
  }
  std::ostringstream os;
  n.visit([&os](const auto& x) { os << x; });
  return os.str();
}

std::string location(const toml::node& n, const std::string& path) {
  return " (" + path + " line " + std::to_string(n.source().begin.line) + ")";
}

bool is_scalar(const toml::node& n) {
  return n.is_integer() || n.is_floating_point() || n.is_boolean() || n.is_string();
}

AxisValue axis_value(const toml::node& n) {
  AxisValue v;
  v.set_text = toml_text(n);
  if (const auto* s = n.as_string()) {
    v.label = s->get();
  } else if (const auto* f = n.as_floating_point()) {
    v.label = shortest_number(f->get());
    v.number = f->get();
  } else if (const auto* i = n.as_integer()) {
    v.label = std::to_string(i->get());
    v.number = static_cast<double>(i->get());
    v.is_integer = true;
  } else {
    v.label = v.set_text;
  }
  return v;
}

// The leaves of a table as dotted keys: [set] drum.rotation_rpm = 100 (a nested table in TOML)
// and [set] "drum.rotation_rpm" = 100 (one quoted key) mean the same.
void flatten(const toml::table& t, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table())
      flatten(*sub, key, out);
    else
      out.emplace_back(key, &node);
  }
}

std::string quoted_key(const std::string& table, const std::string& key) { return table + ".\"" + key + "\""; }

// The leaves of `t` (named `table` in messages), each key once: TOML itself refuses a key given
// twice in one spelling, but "fill.seed" = 1 beside fill.seed = 2 (or fill = { seed = 2 }) is two
// TOML keys for one override, of which the last would silently win.
std::vector<std::pair<std::string, const toml::node*>> unique_leaves(const toml::table& t, const std::string& table,
                                                                     const std::string& path) {
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  flatten(t, "", leaves);
  std::set<std::string> seen;
  for (const auto& [key, node] : leaves)
    if (!seen.insert(key).second)
      reject(quoted_key(table, key), toml_text(*node),
             "given twice (a quoted \"a.b\" key and a dotted or nested a.b are the same key); allowed: each key "
             "once" +
                 location(*node, path));
  return leaves;
}

// What kind of scalar a value is, for an axis's values being of one kind.
const char* scalar_kind(const toml::node& n) {
  return n.is_string() ? "string" : n.is_boolean() ? "true/false" : "number";
}

// A scene file named relative to the plan, as an absolute path; an InputError if it is missing.
std::string base_file(const toml::node& n, const std::string& key, const std::string& path) {
  if (!n.is_string() || n.as_string()->get().empty())
    reject(key, toml_text(n), "must be a scene file name in quotes, relative to the plan" + location(n, path));
  const fs::path base = fs::absolute(fs::path(path).parent_path() / n.as_string()->get()).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(base, ec))
    reject(key, toml_text(n),
           std::string(fs::is_directory(base, ec) ? "is a folder, not a scene file" : "no such file") + " (" +
               base.string() +
               "); allowed: a scene file relative to the plan, or no base for the built-in S-type scene" +
               location(n, path));
  return base.string();
}

std::vector<std::string> read_order(const toml::node& n, const std::string& path) {
  const auto* a = n.as_array();
  if (!a) reject("order", toml_text(n), "must be an array of the [axes] keys as strings" + location(n, path));
  std::vector<std::string> order;
  for (const toml::node& e : *a) {
    if (!e.is_string())
      reject("order", toml_text(n), "every entry must be an [axes] key in quotes" + location(n, path));
    order.push_back(e.as_string()->get());
  }
  return order;
}

void read_axes(const toml::table& t, const std::string& path, Plan& plan) {
  for (const auto& [key, node] : unique_leaves(t, "axes", path)) {
    const std::string name = quoted_key("axes", key);
    const auto* a = node->as_array();
    if (!a) reject(name, toml_text(*node), "must be an array of values, e.g. [1, 2, 3]" + location(*node, path));
    if (a->empty()) reject(name, "[]", "empty axis; allowed: at least one value" + location(*node, path));
    Axis axis{key, {}};
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string at = name + "[" + std::to_string(i) + "]";
      if (!is_scalar(e))
        reject(at, toml_text(e), "not a scalar; allowed: a number, true/false or a string" + location(*node, path));
      if (std::string(scalar_kind(e)) != scalar_kind(*a->get(0)))
        reject(at, toml_text(e),
               std::string("a ") + scalar_kind(e) + " on an axis of " + scalar_kind(*a->get(0)) +
                   " values; allowed: values of one kind (numbers, true/false or strings)" + location(*node, path));
      AxisValue v = axis_value(e);
      if (key == "base") {  // scene files: the point starts from one of them
        v.set_text = base_file(e, at, path);
        v.label = fs::path(v.set_text).stem().string();
      }
      // equal numbers however written (500 and 500.0, 0.0 and -0.0) are one value: two points of one
      // scene; two integers by their text, exact beyond a double's 2^53 (seeds are 64-bit)
      const bool repeated = std::any_of(axis.values.begin(), axis.values.end(), [&](const AxisValue& w) {
        if (v.is_integer && w.is_integer) return v.set_text == w.set_text;
        return v.number && w.number ? *v.number == *w.number : v.set_text == w.set_text;
      });
      if (repeated) reject(at, v.set_text, "repeated value; allowed: each value once" + location(*node, path));
      axis.values.push_back(std::move(v));
    }
    plan.axes.push_back(std::move(axis));
  }
}

// One [set] value ([set] or a variant's set): a scalar or an array of scalars, as "key=value".
std::string override_text(const std::string& table, const std::string& key, const toml::node& node,
                          const std::string& path) {
  const auto* a = node.as_array();
  const bool ok =
      is_scalar(node) || (a && std::all_of(a->begin(), a->end(), [](const toml::node& e) { return is_scalar(e); }));
  if (!ok)
    reject(quoted_key(table, key), toml_text(node), "allowed: a scalar or an array of scalars" + location(node, path));
  return key + "=" + toml_text(node);
}

// [[variant]] tables, in the file's order (an array of tables keeps it): each a name and a set
// of overrides; together they make the axis "variant". A variant without `set` is the base.
void read_variants(const toml::node& n, const std::string& path, Plan& plan) {
  const auto* a = n.as_array();
  if (a && a->empty()) reject("variant", "[]", "allowed: at least one [[variant]]" + location(n, path));
  if (!a || !a->is_array_of_tables())
    reject("variant", toml_text(n),
           "must be [[variant]] tables, each with a name and a set table of overrides" + location(n, path));
  Axis axis{"variant", {}};
  std::set<std::string> names;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table& t = *a->get(i)->as_table();
    const std::string at = "variant[" + std::to_string(i) + "]";
    AxisValue v;
    for (const auto& [k, node] : t) {
      if (k == "name") {
        if (!node.is_string() || node.as_string()->get().empty())
          reject(at + ".name", toml_text(node), "must be a non-empty string" + location(node, path));
        v.label = v.set_text = node.as_string()->get();
      } else if (k == "set") {
        if (!node.is_table())
          reject(at + ".set", toml_text(node), "must be a table of overrides" + location(node, path));
        for (const auto& [key, leaf] : unique_leaves(*node.as_table(), at + ".set", path))
          v.overrides.push_back(override_text(at + ".set", key, *leaf, path));
      } else {
        reject(at + "." + std::string(k.str()), toml_text(node),
               "unknown key; allowed in a [[variant]]: name, set" + location(node, path));
      }
    }
    if (v.label.empty()) reject(at + ".name", "(missing)", "every [[variant]] needs a name" + location(t, path));
    if (!names.insert(v.label).second)
      reject(at + ".name", "\"" + v.label + "\"", "repeated name; allowed: each name once" + location(t, path));
    axis.values.push_back(std::move(v));
  }
  plan.axes.push_back(std::move(axis));
}

bool sets_key(const std::string& override_text, const std::string& key) {
  return override_text.compare(0, key.size() + 1, key + "=") == 0;
}

// A variant may not change a key that [set] fixes or an axis sweeps (the first `swept` axes).
void check_variant_keys(const Plan& plan, std::size_t swept, const std::string& path) {
  for (const AxisValue& v : plan.axes.back().values)
    for (const std::string& o : v.overrides) {
      const std::string key = o.substr(0, o.find('='));
      const bool fixed =
          std::any_of(plan.fixed.begin(), plan.fixed.end(), [&](const std::string& f) { return sets_key(f, key); });
      const bool axis = std::any_of(plan.axes.begin(), plan.axes.begin() + static_cast<std::ptrdiff_t>(swept),
                                    [&](const Axis& a) { return a.key == key; });
      if (fixed || axis)
        reject("variant \"" + v.label + "\" set." + key,
               "(also " + std::string(fixed ? "in [set]" : "an [axes] key") + ")",
               "a key is fixed in [set], swept in [axes] or changed by variants, one of these only (" + path + ")");
    }
}

void order_axes(Plan& plan, const std::optional<std::vector<std::string>>& order, const std::string& path) {
  if (!order) {  // lexicographic by key (byte order), the same whatever order the file lists them in
    std::sort(plan.axes.begin(), plan.axes.end(), [](const Axis& a, const Axis& b) { return a.key < b.key; });
    return;
  }
  std::map<std::string, Axis> by_key;
  for (Axis& a : plan.axes) by_key.emplace(a.key, std::move(a));
  std::string all;
  for (const auto& [k, a] : by_key) all += (all.empty() ? "" : ", ") + k;
  std::vector<Axis> sorted;
  for (const std::string& k : *order) {
    auto it = by_key.find(k);
    if (it == by_key.end())
      reject("order", "\"" + k + "\"",
             (std::count(order->begin(), order->end(), k) > 1 ? "listed twice" : "not an [axes] key") +
                 std::string("; allowed: each [axes] key once: ") + all + " (" + path + ")");
    sorted.push_back(std::move(it->second));
    by_key.erase(it);
  }
  if (!by_key.empty())
    reject("order", "(missing \"" + by_key.begin()->first + "\")",
           "must list every [axes] key once: " + all + " (" + path + ")");
  plan.axes = std::move(sorted);
}

void read_report(const toml::table& t, const std::string& path, Plan& plan) {
  for (const auto& [k, node] : t) {
    const std::string key = "report." + std::string(k.str());
    std::string* target = k == "x" ? &plan.report_x : k == "curves" ? &plan.report_curves : nullptr;
    if (!target) reject(key, toml_text(node), "unknown key; allowed in report: x, curves" + location(node, path));
    if (!node.is_string()) reject(key, toml_text(node), "must be an [axes] key in quotes" + location(node, path));
    *target = node.as_string()->get();
    const auto axis = std::find_if(plan.axes.begin(), plan.axes.end(), [&](const Axis& a) { return a.key == *target; });
    if (axis == plan.axes.end()) reject(key, "\"" + *target + "\"", "not an [axes] key" + location(node, path));
    if (k == "x" &&
        !std::all_of(axis->values.begin(), axis->values.end(), [](const AxisValue& v) { return v.number.has_value(); }))
      reject(key, "\"" + *target + "\"",
             "its values are not all numbers; allowed: an axis of numbers, the plot's "
             "abscissa" +
                 location(node, path));
  }
  if (!plan.report_x.empty() && plan.report_x == plan.report_curves)
    reject("report.curves", "\"" + plan.report_curves + "\"",
           "the same axis as report.x; allowed: another [axes] key (" + path + ")");
}

}  // namespace

Plan load_plan(const std::string& path) {
  return parse_plan(read_input_file(path, "plan file", "a sweep plan file (TOML, docs/sweep.md)"), path);
}

Plan parse_plan(const std::string& toml_text_in, const std::string& path) {
  toml::table t;
  try {
    t = toml::parse(std::string_view(toml_text_in), std::string_view(path));
  } catch (const toml::parse_error& e) {
    throw InputError("plan " + path + " line " + std::to_string(e.source().begin.line) + ", column " +
                     std::to_string(e.source().begin.column) + ": not valid TOML: " + std::string(e.description()));
  }
  Plan plan;
  plan.path = path;
  plan.text = toml_text_in;
  plan.name = fs::path(path).stem().string();
  std::optional<std::vector<std::string>> order;
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    if (key == "name") {
      const auto control = [](unsigned char c) { return c < 0x20 || c == 0x7f; };
      // the name goes into the comments of the SLURM script and of the report's gnuplot script
      if (!node.is_string() || node.as_string()->get().empty() ||
          std::any_of(node.as_string()->get().begin(), node.as_string()->get().end(), control))
        reject("name", toml_text(node),
               "must be a non-empty string without control characters (a newline, a tab)" + location(node, path));
      plan.name = node.as_string()->get();
    } else if (key == "base") {
      plan.base_scene = base_file(node, "base", path);
    } else if (key == "verify") {
      if (!node.is_boolean()) reject("verify", toml_text(node), "must be true or false" + location(node, path));
      plan.verify = node.as_boolean()->get();
    } else if (key == "set" || key == "axes" || key == "report") {
      if (!node.is_table()) reject(key, toml_text(node), "must be a table ([" + key + "])" + location(node, path));
    } else if (key == "order") {
      order = read_order(node, path);
    } else if (key == "variant") {
      // read after [axes] below, so that its keys can be checked against theirs
    } else {
      reject(key, toml_text(node),
             "unknown key; allowed at the top of a plan: name, base, order, verify, [set], [axes], [[variant]], "
             "[report]" +
                 location(node, path));
    }
  }
  if (const toml::table* set = t["set"].as_table()) {
    for (const auto& [key, node] : unique_leaves(*set, "set", path))
      plan.fixed.push_back(override_text("set", key, *node, path));
  }
  if (const toml::table* axes = t["axes"].as_table()) read_axes(*axes, path, plan);
  for (const Axis& a : plan.axes) {
    if (a.key == "variant")
      reject("axes.\"variant\"", "[...]",
             "the name of the [[variant]] axis; allowed: [[variant]] tables (" + path + ")");
    for (const std::string& f : plan.fixed)
      if (sets_key(f, a.key))
        reject(quoted_key("axes", a.key), "(also in [set])",
               "a key is either fixed in [set] or swept in [axes], not both (" + path + ")");
    if (a.key == "base" && !plan.base_scene.empty())
      reject("axes.\"base\"", "[...]",
             "the plan gives a base already; allowed: a top-level base or a base axis, not both (" + path + ")");
  }
  if (const toml::node* variants = t.get("variant")) {
    const std::size_t swept = plan.axes.size();
    read_variants(*variants, path, plan);
    check_variant_keys(plan, swept, path);
  }
  if (order && plan.axes.empty() && !order->empty())
    reject("order", "[...]", "the plan has no [axes] or [[variant]] to order (" + path + ")");
  order_axes(plan, order, path);
  if (const toml::table* report = t["report"].as_table()) read_report(*report, path, plan);
  double n = 1;
  for (const Axis& a : plan.axes) n *= static_cast<double>(a.values.size());
  if (n > static_cast<double>(kMaxPoints))
    reject("axes", shortest_number(n) + " points",
           "allowed: at most " + std::to_string(kMaxPoints) + " (" + path + ")");
  return plan;
}

std::size_t point_count(const Plan& plan) {
  std::size_t n = 1;
  for (const Axis& a : plan.axes) n *= a.values.size();
  return n;
}

std::vector<std::size_t> point_choice(const Plan& plan, std::size_t k) {
  std::vector<std::size_t> choice(plan.axes.size());
  for (std::size_t a = plan.axes.size(); a-- > 0;) {  // the last axis fastest
    choice[a] = k % plan.axes[a].values.size();
    k /= plan.axes[a].values.size();
  }
  return choice;
}

std::vector<std::string> point_overrides(const Plan& plan, std::size_t k) {
  std::vector<std::string> out = plan.fixed;
  const std::vector<std::size_t> choice = point_choice(plan, k);
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    const Axis& axis = plan.axes[a];
    const AxisValue& v = axis.values[choice[a]];
    if (axis.key == "variant")
      out.insert(out.end(), v.overrides.begin(), v.overrides.end());
    else if (axis.key != "base")
      out.push_back(axis.key + "=" + v.set_text);
  }
  return out;
}

std::string point_base(const Plan& plan, std::size_t k) {
  const std::vector<std::size_t> choice = point_choice(plan, k);
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    if (plan.axes[a].key == "base") return plan.axes[a].values[choice[a]].set_text;
  return plan.base_scene;
}

std::string point_description(const Plan& plan, std::size_t k) {
  const std::vector<std::size_t> choice = point_choice(plan, k);
  std::string out;
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    out += (a ? " " : "") + plan.axes[a].key + "=" + plan.axes[a].values[choice[a]].label;
  return out.empty() ? "(the base scene)" : out;
}

std::string point_folder_name(const Plan& plan, std::size_t k) {
  const std::size_t width = std::to_string(point_count(plan) - 1).size();
  std::string index = std::to_string(k);
  index.insert(0, width - index.size(), '0');
  // Each axis by the last part of its key (density_kg_m3), or the whole key where two axes share it.
  std::map<std::string, int> uses;
  auto last_part = [](const std::string& key) { return key.substr(key.find_last_of('.') + 1); };
  for (const Axis& a : plan.axes) ++uses[last_part(a.key)];
  const std::vector<std::size_t> choice = point_choice(plan, k);
  std::string slug;
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    const std::string part = uses[last_part(plan.axes[a].key)] > 1 ? plan.axes[a].key : last_part(plan.axes[a].key);
    slug += (a ? "_" : "") + part + "=" + plan.axes[a].values[choice[a]].label;
  }
  std::string safe;
  for (const char c : slug) {
    if (c == '[' || c == ']') continue;
    const bool ok =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '=' || c == '-';
    safe += ok ? c : '_';
  }
  if (safe.size() > 100) safe.resize(100);  // the index alone keeps folders apart
  return safe.empty() ? index : index + "-" + safe;
}

}  // namespace drumdem::sweep
