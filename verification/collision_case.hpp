#pragma once
// One binary-collision case in the schema of tests/data/public_cases.json and
// tests/data/public_cases_2d.json (SI units; README "Case files").
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "src/model.hpp"

namespace drumdem::verification {

enum class Partner { disc, flat_wall, concave_wall };
const char* to_string(Partner);

// The tangential law of a case (src/model.hpp): the Cundall–Strack spring truncated at the Coulomb
// cap, or the study's literal reading, a spring never truncated with only its force capped.
using drumdem::TangentialLaw;
// The drum wall's effective radius (src/model.hpp): concave, or the wall as a particle of radius R.
using drumdem::WallGeometry;

struct CollisionCase {
  std::string id, description;
  Partner partner = Partner::disc;
  double youngs_i_pa = 0, poisson_i = 0, youngs_j_pa = 0, poisson_j = 0;
  double density_i_kg_m3 = 0, density_j_kg_m3 = 0;
  double radius_i_m = 0, radius_j_m = 0;
  double thickness_m = 0;
  double dissipation_a_s = 0;  // given as "A", or solved from "restitution" at "restitution_speed"
  std::optional<double> restitution_target, restitution_speed_m_s;  // when A was solved for
  double impact_speed_m_s = 0;
  double impact_angle_deg = 0;  // from the normal
  double omega0_rad_s = 0;      // initial spin of disc i, counter-clockwise positive
  double omega0_j_rad_s = 0;    // initial spin of a disc partner
  double drum_omega_rad_s = 0;  // concave wall: constant angular velocity, counter-clockwise positive
  TangentialLaw tangential_law = TangentialLaw::truncated;
  WallGeometry wall_geometry = WallGeometry::concave;  // concave wall only
  LeverArm lever_arm = LeverArm::radius;               // disc partner only (src/model.hpp)
  double mu = 0;
  double c_tn = 3.21;
  double drum_radius_m = 0.1;
  EndCriterion end = EndCriterion::overlap;
  std::map<std::string, double> published;  // the case's "outputs", when the file has them
};

// Reads and validates every case; throws InputError naming the case, key and value.
// The case file's text (an InputError "case file PATH: ..." that names --cases in what it allows, if it is a folder or
// unreadable), and its cases.
std::string read_case_file(const std::string& path);
std::vector<CollisionCase> load_cases(const std::string& path);
std::vector<CollisionCase> parse_cases(const std::string& json_text, const std::string& origin);

}  // namespace drumdem::verification
