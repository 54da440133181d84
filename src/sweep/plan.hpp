#pragma once
// A sweep plan (TOML, docs/sweep.md): a base scene, fixed `--set` overrides and axes of values;
// its points are every combination of the axes' values. One axis may be `base` itself, a list of
// scene files (the study's four systems in one sweep); another may be `variant`, named sets of
// overrides from the plan's [[variant]] tables (one change at a time, a sensitivity study).
// Reading it validates it strictly: an
// unknown key, an empty axis, a value that is not a scalar, a key both fixed and swept or a
// missing base file is an InputError naming the key (exit status 2).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace drumdem::sweep {

// One value of an axis: how `--set` is given it and how a person reads it.
struct AxisValue {
  std::string set_text;  // TOML text after "key=" (500.0, 3, true, "gear5"); the absolute path on a base axis
  std::string label;     // shortest readable form (500, 3, true, gear5; a base file's stem), for folders and tables
  std::optional<double> number;  // the value if it is a number (integer or float), for plots
  bool is_integer = false;
  std::vector<std::string> overrides;  // a variant axis: the variant's "key=value" overrides
};

struct Axis {
  std::string key;                // in --set syntax: species[0].density_kg_m3; "base" (scene files) or
                                  // "variant" (named override sets)
  std::vector<AxisValue> values;  // in the order the plan lists them
};

struct Plan {
  std::string path;                     // the plan file as given
  std::string text;                     // its text as read (the sweep writes it to OUT/plan.toml)
  std::string name;                     // `name`, else the file's stem
  std::string base_scene;               // the base scene file (absolute), or "" for the built-in S-type
                                        // (or for a base axis)
  std::vector<std::string> fixed;       // the [set] overrides, "key=value", by key
  std::vector<Axis> axes;               // in point order: axes[0] varies slowest, the last fastest
  std::string report_x, report_curves;  // [report] x / curves: "" = the default rule (report.hpp)
  bool verify = true;                   // false: the points run with --no-verify (a step ladder past the gate)
};

// Reads and validates the plan file at `path` (relative base paths are taken from its folder).
Plan load_plan(const std::string& path);
// The same from TOML text; `path` names it in messages and locates a relative base.
Plan parse_plan(const std::string& toml_text, const std::string& path);

// Number of points: the product of the axes' lengths (1 for a plan without axes).
std::size_t point_count(const Plan& plan);

// Point k (0 <= k < point_count): the value index on each axis, axes[0] slowest.
std::vector<std::size_t> point_choice(const Plan& plan, std::size_t k);

// The overrides of point k: the fixed ones, then one per axis (none for a base axis, the variant's
// own for a variant axis), in that order.
std::vector<std::string> point_overrides(const Plan& plan, std::size_t k);

// The scene file point k starts from (absolute), or "" for the built-in S-type scene.
std::string point_base(const Plan& plan, std::size_t k);

// The folder of point k under OUT/points: "<index>-<key=value>_...", the index zero-padded to
// the width of the last index so that the folders list in point order; only [A-Za-z0-9._+=-].
std::string point_folder_name(const Plan& plan, std::size_t k);

// "key=label key=label" for point k (for --list and progress lines).
std::string point_description(const Plan& plan, std::size_t k);

}  // namespace drumdem::sweep
