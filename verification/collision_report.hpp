#pragma once
// How collision outcomes are shown: a comparison table for people, one JSON object for programs.
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "verification/collision_run.hpp"

namespace drumdem::verification {

void print_collision_table(std::ostream& os, const CollisionCase& c, const CollisionOutcome& o);
// {"P1": {"t_c": ..., "e_n": ..., "reference": {...}, "published": {...}, "energy": {...},
//         "momentum_error": {...}, "run": {...}}, ...}
nlohmann::json collision_json(const std::vector<CollisionOutcome>& outcomes);
// Relative error |a - b| / |b|, or absolute when b == 0.
double relative_error(double measured, double reference);

}  // namespace drumdem::verification
