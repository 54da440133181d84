// The text of the SLURM job-array script (docs/sweep.md "SLURM").
#include "src/sweep/sbatch.hpp"

#include <cctype>
#include <sstream>

#include "src/error.hpp"

namespace drumdem::sweep {

namespace {

// `text` as one word for the shell (single quotes, a quote inside written '\'').
std::string sh_word(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A job name SLURM accepts: the plan's name with anything but [A-Za-z0-9._-] as '_'.
std::string job_name(const std::string& name) {
  std::string out = "drumdem-";
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return out;
}

// The --out folder inside the #SBATCH --output line's double quotes: '%' doubled (SLURM reads %A,
// %a, %j... there as patterns; %% is a percent sign); a '"', a backslash or a control character,
// which that line cannot hold, refused.
std::string sbatch_path(const std::string& path) {
  std::string out;
  for (const char c : path) {
    if (c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20)
      reject("--out", path,
             "holds a '\"', a backslash or a control character, which an #SBATCH line cannot; "
             "allowed with --sbatch: a folder name without them");
    out += c == '%' ? std::string("%%") : std::string(1, c);
  }
  return out;
}

}  // namespace

std::string sbatch_script(const Plan& plan, const SbatchSettings& s) {
  const std::size_t n = point_count(plan);
  std::ostringstream os;
  os << "#!/bin/bash\n"
     << "# SLURM job array of the drumdem sweep " << plan.name << ": " << n << " points, one per array task.\n"
     << "# Written by `drumdem sweep --sbatch`; submit with `sbatch` (resubmitting resumes unfinished points).\n"
     << "#SBATCH --job-name=" << job_name(plan.name) << "\n"
     << "#SBATCH --array=0-" << n - 1 << "\n"
     << "#SBATCH --ntasks=1\n"
     << "#SBATCH --cpus-per-task=" << s.threads_per_point << "\n"
     << "#SBATCH --output=\"" << sbatch_path(s.out_dir) << "/slurm-%A_%a.log\"\n"  // sbatch reads a quoted path whole
     << "# Add your site's limits, e.g. #SBATCH --time=02:00:00 and #SBATCH --partition=...: at the time\n"
     << "# limit SLURM sends SIGTERM, the point writes its checkpoint and the next submission resumes it.\n"
     << "set -euo pipefail\n"
     << "exec " << sh_word(s.executable) << " sweep " << sh_word(s.plan_path) << " --out " << sh_word(s.out_dir)
     << " --threads-per-point " << s.threads_per_point << " --point \"$SLURM_ARRAY_TASK_ID\"\n";
  return os.str();
}

}  // namespace drumdem::sweep
