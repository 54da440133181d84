// Refusing or clearing an output folder that holds an earlier run's results (output_folder.hpp).
#include "src/drum/output_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "src/drum/checkpoint.hpp"
#include "src/error.hpp"

namespace drumdem::drum {

namespace fs = std::filesystem;

namespace {

// "snapshot_rot*.png": a prefix and a suffix around one '*'; other names match exactly.
bool matches(const std::string& pattern, const std::string& name) {
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return name == pattern;
  const std::string prefix = pattern.substr(0, star), suffix = pattern.substr(star + 1);
  return name.size() >= prefix.size() + suffix.size() && name.starts_with(prefix) && name.ends_with(suffix);
}

// A result of a run, not merely something of that name: a regular file, or a vtk/ folder with a
// frame or the .pvd index in it (a folder where checkpoint.bin should be, or a vtk/ holding only a
// killed run's temporaries, is no result to keep; the run reports the first with status 4 and
// sweeps the second, src/output/atomic_output.hpp).
bool is_result(const fs::directory_entry& e) {
  std::error_code ec;
  if (e.path().filename() != "vtk") return e.is_regular_file(ec);
  if (!e.is_directory(ec)) return false;
  for (const fs::directory_entry& f : fs::directory_iterator(e.path(), ec)) {
    const std::string ext = f.path().extension().string();
    if (ext == ".vtu" || ext == ".pvd") return true;
  }
  return false;
}

}  // namespace

const std::vector<std::string>& run_output_names() {
  // As written by checkpoint.cpp, drum_samples.cpp (timeseries.csv, the snapshots, final.png, vtk/)
  // and drum_summary.cpp (summary.json, timeseries.png and its .gp script). Not scene.toml: every run
  // writes it first (alone it is no result to lose) and replaces it whole.
  static const std::vector<std::string> names = {
      checkpoint_file_name, "timeseries.csv", "timeseries.png",    "timeseries.gp",
      "summary.json",       "final.png",      "snapshot_rot*.png", "vtk"};
  return names;
}

std::vector<std::string> run_outputs_in(const std::string& folder) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return found;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    for (const std::string& p : run_output_names())
      if (matches(p, name) && is_result(e)) found.push_back(e.path().string());
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::vector<std::string> refuse_or_clear_output_folder(const std::string& folder, bool overwrite) {
  const std::vector<std::string> found = run_outputs_in(folder);
  if (found.empty()) return found;
  if (!overwrite) {
    const bool has_checkpoint = std::any_of(found.begin(), found.end(), [](const std::string& f) {
      return fs::path(f).filename() == checkpoint_file_name;
    });
    std::string list;
    for (std::size_t i = 0; i < found.size() && i < 4; ++i)
      list += (i ? ", " : "") + fs::path(found[i]).filename().string();
    if (found.size() > 4) list += ", ... (" + std::to_string(found.size()) + " in all)";
    throw InputError("--out " + folder + ": the folder already holds an earlier run's results (" + list + ")" +
                     (has_checkpoint ? ", including the checkpoint of a run that can be continued" : "") +
                     "; allowed: " + (has_checkpoint ? "--resume " + folder + " to continue it, " : std::string()) +
                     "--overwrite to delete those results and start afresh, or another --out folder");
  }
  std::vector<std::string> removed;
  for (const std::string& f : found) {
    std::error_code ec;
    fs::remove_all(f, ec);
    if (ec) throw OutputError("--overwrite: cannot remove " + f + " (" + ec.message() + ")");
    removed.push_back(f);
  }
  return removed;
}

}  // namespace drumdem::drum
