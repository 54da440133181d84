#pragma once
// `drumdem sweep PLAN --out DIR --status`: where every point of a sweep stands, read from its folder
// and changing nothing (docs/sweep.md "Status"): its status word (point_status), the rotations its
// run has reached of the plan's output.rotations, and the totals.
#include <ostream>
#include <string>
#include <vector>

#include "src/sweep/plan.hpp"

namespace drumdem::sweep {

// `scenes` are the points' resolved scenes (check_points in sweep.cpp).
void print_status(const Plan& plan, const std::string& out_dir, const std::vector<std::string>& scenes,
                  std::ostream& out);

}  // namespace drumdem::sweep
