#pragma once
// A drum scene: everything a run needs, in SI units, validated once (DESIGN.md data flow:
// scene file -> Scene -> State + ForceKernel -> Integrator -> Observers -> writers).
// Defaults are the study's S-type system with drumdem's choices where the study is silent
// (docs/model.md §9); docs/scenes.md lists every key with unit, default and allowed range.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/model.hpp"

namespace drumdem::drum {

struct MaterialSpec {
  std::string name = "disc";
  double youngs_modulus_pa = 1.0e7;
  double poisson_ratio = 0.3;
  // Exactly one of: the dissipative constant A [s], or a restitution at an impact speed
  // (two equal discs of the smallest species meeting head-on), from which A is solved.
  std::optional<double> dissipation_a_s;
  std::optional<double> restitution = 0.9;
  double restitution_speed_m_s = 1.0;
};

struct SpeciesSpec {
  std::string name;
  double radius_m = 1.0e-3;
  double density_kg_m3 = 1000.0;
  std::string material = "disc";
  std::string colour = "#1f77b4";  // snapshots: "#rrggbb"
  double volume_fraction = 0.5;    // share of the disc area of the fill (sums to 1 over species)
};

struct DrumSpec {
  double diameter_m = 0.2;
  double thickness_m = 1.0e-3;  // disc thickness delta (quasi-2D)
  double rotation_rpm = 150.0;
  bool clockwise = true;   // the study turns the drum clockwise
  double spin_up_s = 0.5;  // linear ramp of the wall speed from rest
  std::string wall_material = "disc";
  // concave (R_eff = r R/(R - r)) or convex_particle, the study's wall "of diameter D" (docs/model.md "Bodies")
  WallGeometry wall_geometry = WallGeometry::concave;
  // Coulomb μ of a disc on the wall; none: contact.friction_mu (docs/scenes.md)
  std::optional<double> wall_friction_mu;
};

struct FillSpec {
  double height_fraction = 0.6;    // fill height at rest / D
  double packing_fraction = 0.80;  // 2D area fraction used to count discs (3,620 for S-type)
  std::uint64_t seed = 1;
  double settle_max_s = 1.5;       // longest settling time before the drum starts
  double settle_speed_m_s = 5e-3;  // settled when the rms disc speed falls below this
};

struct TimeStepSpec {
  std::optional<double> dt_s;  // explicit step, or:
  double fraction_of_tc =
      0.01;  // dt = fraction * smallest t_c at impact speed below (t_c/100: the gate, docs/verification.md)
  double tc_impact_speed_m_s = 1.0;
};

struct OutputSpec {
  double rotations = 3;  // after spin-up starts; the study ran 500
  double sample_every_rotations = 1.0;
  double fine_sample_s = 0.0;                   // 0: off; else also sample every this many seconds
  std::vector<double> snapshot_rotations = {};  // extra PNG snapshots (the end always has one)
  bool vtk = false;                             // VTK .vtu frames at samples, with a .pvd index
  double checkpoint_every_rotations = 1.0;
  double summary_last_rotations = 1.0;  // summary.json averages over the last this many rotations
};

struct Scene {
  std::string name = "S-type";
  DrumSpec drum;
  double gravity_m_s2 = 9.8;  // in the drum plane, along -y
  std::vector<MaterialSpec> materials = {MaterialSpec{}};
  // chi = 2 (h_b - h_s)/(h_b + h_s) with species[0] as b and species[1] as s.
  std::vector<SpeciesSpec> species = {SpeciesSpec{"big", 1.5e-3, 1000.0, "disc", "#d62728", 0.5},
                                      SpeciesSpec{"small", 1.0e-3, 1000.0, "disc", "#1f77b4", 0.5}};
  ContactSettings contact;  // mu 0.5, C_tn 3.21, overlap criterion, truncated spring, v_ref 0.1 m/s
  FillSpec fill;
  TimeStepSpec time_step;
  std::string integrator = "verlet";
  double neighbour_skin_m = 1.0e-3;
  OutputSpec output;
};

}  // namespace drumdem::drum
