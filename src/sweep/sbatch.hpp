#pragma once
// The SLURM job-array script of a sweep (`--sbatch FILE`): one array task per point, each
// running `drumdem sweep PLAN --out OUT --point $SLURM_ARRAY_TASK_ID` with the same executable
// and plan, so a cluster needs no other code. A task stopped by SLURM's SIGTERM (its time limit)
// leaves its checkpoint; submitting the script again resumes it and skips the finished points.
#include <string>

#include "src/sweep/plan.hpp"

namespace drumdem::sweep {

struct SbatchSettings {
  std::string executable;  // absolute path of drumdem
  std::string plan_path;   // absolute path of the plan
  std::string out_dir;     // absolute path of OUT
  int threads_per_point = 1;
};

// The script text.
std::string sbatch_script(const Plan& plan, const SbatchSettings& s);

}  // namespace drumdem::sweep
