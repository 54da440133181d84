#pragma once
// The output folder of a fresh `drumdem run` (README "Usage", docs/checkpoint.md): a folder that
// already holds a run's results (a checkpoint, the time series, the summary, snapshots, VTK frames)
// is refused, so an interrupted run's checkpoint is never overwritten by accident and old results
// are never mixed with new ones; `--overwrite` clears those results first. A folder holding only
// other files (notes, a scene file, a sweep's run.log) is used as it is: the run creates or replaces
// only its own named files (run_output_names), so nothing of the user's is touched or mixed in.
#include <string>
#include <vector>

namespace drumdem::drum {

// The files and folders a run writes into its output folder, by name ("snapshot_rot*.png" is a
// pattern): what refuse_or_clear_output_folder looks for and what --overwrite removes.
const std::vector<std::string>& run_output_names();

// The entries of `folder` that are a run's results (empty if the folder does not exist).
std::vector<std::string> run_outputs_in(const std::string& folder);

// For a fresh run into `folder`: without overwrite, an InputError naming the folder and the first
// results found if it holds any; with overwrite, removes them (an OutputError if one cannot be
// removed) and returns their paths.
std::vector<std::string> refuse_or_clear_output_folder(const std::string& folder, bool overwrite);

}  // namespace drumdem::drum
