#pragma once
// The gate in front of a drum run (issue #10 item 7, docs/verification.md "The gate"): for a
// scene's materials, sizes, step and integrator, binary collisions of every species pair and of
// every species with the turning drum wall at the scene's impact speeds, each simulated through
// the force kernel (verification/collision_run.hpp) and held against the 2-D reference with the
// suite's tolerances (verification/collision_tolerances.hpp); the step against the integrator's
// stability bound; and a short momentum budget of a colliding cloud (verification/momentum_cloud.hpp).
// It also derives, per integrator, the largest step at which the collision checks pass.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "src/drum/scene.hpp"
#include "verification/collision_run.hpp"
#include "verification/collision_tolerances.hpp"

namespace drumdem::verification {

// One collision of the scene: a species pair or a species on the drum wall turning at the
// scene's full rate, at one impact speed and angle, with its reference solution solved once.
struct SceneCollision {
  std::string label;  // "big-small 1.98 m/s free fall, 30 deg"
  std::string pair;   // "big-small", "small-wall"
  std::string speed_name;
  CollisionCase collision;
  CollisionOutcome reference;  // reference and fixed_normal filled (attach_reference), no simulation
};

// The impact speeds of a scene: free fall across the drum sqrt(2 g D) and twice the wall speed
// 2 Omega R (a disc flung off the wall meeting one carried by it), in m/s.
double free_fall_speed_m_s(const drum::Scene& s);
double wall_speed_twice_m_s(const drum::Scene& s);
// The scene's unit of dt: the smallest contact time at time_step.tc_impact_speed_m_s (what
// fraction_of_tc multiplies), and the same at 1 m/s (the unit of the stability bounds).
double scene_contact_time_s(const drum::Scene& s);
double contact_time_at_1m_s(const drum::Scene& s);
// The scene's collisions (every species pair, every species on the wall; both speeds; head-on
// and 30 degrees), references solved.
std::vector<SceneCollision> scene_collisions(const drum::Scene& s);

// One simulated collision against its reference.
struct CollisionVerdict {
  const SceneCollision* collision = nullptr;
  std::vector<ToleranceCheck> checks;
  std::string failure;         // non-empty: the run broke down (InstabilityError), every check fails
  double dt_over_case_tc = 0;  // dt over this collision's own elastic t_c
  double worst_ratio = 0;      // max error / tolerance (infinity on a failure)
  std::string worst_quantity;
  bool passed() const { return failure.empty() && worst_ratio < 1; }
};
std::vector<CollisionVerdict> judge_collisions(const std::vector<SceneCollision>& set, const std::string& integrator,
                                               double dt_s, const IntegratorOptions& options = {});
bool all_passed(const std::vector<CollisionVerdict>& v);

// The largest stable dt / t_c(1 m/s) measured in the drum for a fixed-step integrator
// (docs/verification.md "Stability in the drum"), on the small test scene and on the study-size
// S-type scene; measured_stable_dt_over_tc is the smaller of the two, and the bound the gate applies
// is that over kStabilityMargin, never above the hard bound 0.2 of scene validation. Empty for
// adaptive integrators: their step follows their tolerance, dt is only their output interval.
constexpr double kStabilityMargin = 2.0;
constexpr double kHardBoundDtOverTc = 0.2;
struct DrumStability {
  double small_test_dt_over_tc;
  double s_type_dt_over_tc;
};
std::optional<DrumStability> drum_stability(const std::string& integrator);
std::optional<double> measured_stable_dt_over_tc(const std::string& integrator);
std::optional<double> stability_bound_dt_over_tc(const std::string& integrator);

// The steps tried for recommended_dt_over_tc, as fractions of the scene's t_c, coarse to fine.
const std::vector<double>& tried_fractions();
// The ladder rule of the gate and the advisor: walking `coarse_to_fine` from its fine end, the
// coarsest control value at which `passes` holds for it and every finer one (a single coarse rung
// can pass by the phase of the onset in the step, docs/integrators.md). Empty if the finest fails.
std::optional<double> coarsest_passing(const std::vector<double>& coarse_to_fine,
                                       const std::function<bool(double)>& passes);

struct GateOptions {
  bool quick = true;                       // quick: the momentum cloud with 100 discs over 40 t_c (else 300 over 150)
  bool recommend = true;                   // also derive recommended_dt_over_tc ...
  std::vector<std::string> recommend_for;  // ... for these integrators (empty: every one)
};

struct GateCheck {
  std::string name, kind;           // kind: collision, stability, momentum
  double value = 0, tolerance = 0;  // the headline number and its bound (value < tolerance passes)
  std::string value_label;          // what value is
  bool passed = false;
  nlohmann::json numbers;  // every number of the check
};

struct GateResult {
  std::string scene, integrator;
  double dt_s = 0, scene_tc_s = 0, dt_over_tc = 0;
  std::vector<GateCheck> checks;
  nlohmann::json recommended;  // integrator -> {dt_over_tc, dt_s, limited_by, ...}
  bool passed = false;
  double seconds = 0;  // wall time of the gate
  std::string note;    // what the checks do not cover of the scene's model (empty: nothing)
};

GateResult run_gate(const drum::Scene& scene, const GateOptions& options = {});
nlohmann::json to_json(const GateResult& r);
std::string gate_table(const GateResult& r);     // one line per check
std::string gate_failures(const GateResult& r);  // the failing checks with their numbers, one a line

}  // namespace drumdem::verification
