// Scene validation (scene_validate.hpp): one validate_* per section, then the cross-checks.
#include "src/drum/scene_validate.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/fill_memory.hpp"
#include "src/drum/scene_text.hpp"
#include "src/error.hpp"

namespace drumdem::drum {

using namespace scene_text;

namespace {

// Validation helpers: each rejects with "key = value: allowed".

void finite_positive(const std::string& key, double v, const std::string& unit) {
  if (!(v > 0) || !std::isfinite(v)) reject(key, v, "must be a finite number > 0 [" + unit + "]");
}
void finite_non_negative(const std::string& key, double v, const std::string& unit) {
  if (!(v >= 0) || !std::isfinite(v)) reject(key, v, "must be a finite number >= 0 [" + unit + "]");
}
// A finite interval of at least `floor` (or 0 where zero_allowed: off).
void at_least_or_zero(const std::string& key, double v, double floor, const std::string& unit, bool zero_allowed) {
  if ((zero_allowed && v == 0) || (v >= floor && std::isfinite(v))) return;
  reject(key, v,
         "must be a finite number >= " + number_text(floor) + (zero_allowed ? " (or 0: off)" : "") + " [" + unit + "]");
}
constexpr double kMinIntervalRotations = 1e-6, kMinFineSampleS = 1e-9;
void open_interval(const std::string& key, double v, double lo, double hi) {
  if (!(v > lo && v < hi)) reject(key, v, "must lie in (" + number_text(lo) + ", " + number_text(hi) + ")");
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

// Names go into logs, plots' labels and (a species') the column names of timeseries.csv: one line
// of text, and for a column no comma or double quote (the CSV has no quoting).
void plain_name(const std::string& key, const std::string& name, const std::string& also_refused) {
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f || also_refused.find(static_cast<char>(c)) != std::string::npos)
      reject(key, quoted(name),
             "must be a name without control characters (line breaks, tabs)" +
                 (also_refused.empty() ? std::string()
                                       : ", commas or double quotes (it names columns of timeseries.csv)"));
}

void valid_name(const std::string& key, const std::string& name, std::vector<std::string>& seen,
                const std::string& also_refused = "") {
  if (name.empty()) reject(key, quoted(name), "must be a non-empty name");
  plain_name(key, name, also_refused);
  if (std::find(seen.begin(), seen.end(), name) != seen.end())
    reject(key, quoted(name), "must be unique; an earlier entry has the same name");
  seen.push_back(name);
}

bool is_colour(const std::string& c) {
  return c.size() == 7 && c[0] == '#' &&
         std::all_of(c.begin() + 1, c.end(), [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)); });
}

void validate_drum(const Scene& s) {
  const DrumSpec& d = s.drum;
  finite_positive("drum.diameter_m", d.diameter_m, "m");
  finite_positive("drum.thickness_m", d.thickness_m, "m");
  finite_non_negative("drum.rotation_rpm", d.rotation_rpm, "rpm");
  finite_non_negative("drum.spin_up_s", d.spin_up_s, "s");
  known_material(s, "drum.wall_material", d.wall_material);
  if (d.wall_friction_mu && !(*d.wall_friction_mu >= 0 && std::isfinite(*d.wall_friction_mu)))
    reject("drum.wall_friction_mu", *d.wall_friction_mu,
           "must be a finite number >= 0 (or left out: the wall has contact.friction_mu)");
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
    valid_name(p + "name", sp.name, seen, ",\"");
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
             "the disc diameter must be smaller than the drum radius D/2 = " + number_text(radius) +
                 " m (drum.diameter_m = " + number_text(s.drum.diameter_m) + ")");
    largest = std::max(largest, r);
  }
  if (height < 2 * largest)
    reject("fill.height_fraction", s.fill.height_fraction,
           "the fill height " + number_text(height) + " m must be at least one diameter of the largest disc (" +
               number_text(2 * largest) + " m)");
  for (std::size_t i = 0; i < s.species.size(); ++i) {
    const double count = fill_disc_count(s, i);
    if (count < 1)
      reject("species[" + std::to_string(i) + "].volume_fraction", s.species[i].volume_fraction,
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
  // Floors far below any step (150 rpm at t_c/100: 3e-6 rotations, 1.3e-6 s a step) that keep
  // each schedule moving: an interval below the round-off of the count it is added to would
  // never advance it (a checkpoint written forever, a sample every step).
  at_least_or_zero("output.sample_every_rotations", o.sample_every_rotations, kMinIntervalRotations, "rotations",
                   false);
  at_least_or_zero("output.fine_sample_s", o.fine_sample_s, kMinFineSampleS, "s", true);
  for (std::size_t i = 0; i < o.snapshot_rotations.size(); ++i) {
    const double r = o.snapshot_rotations[i];
    if (!(r >= 0 && r <= o.rotations))
      reject("output.snapshot_rotations[" + std::to_string(i) + "]", r,
             "must lie in [0, output.rotations = " + number_text(o.rotations) + "]");
  }
  at_least_or_zero("output.checkpoint_every_rotations", o.checkpoint_every_rotations, kMinIntervalRotations,
                   "rotations", true);
  if (!(o.summary_last_rotations > 0 && o.summary_last_rotations <= o.rotations))
    reject("output.summary_last_rotations", o.summary_last_rotations,
           "must lie in (0, output.rotations = " + number_text(o.rotations) + "]");
}

}  // namespace

void validate(const Scene& s) {
  if (s.name.empty()) reject("name", quoted(s.name), "must be a non-empty name");
  plain_name("name", s.name, "");
  validate_materials(s);
  validate_drum(s);
  validate_species(s);
  validate(s.contact, "contact.");
  validate_fill(s);
  validate_fill_fits(s);
  check_fill_memory(s);  // before anything is allocated (fill_memory.hpp)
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
