// The prepared states of drumdem bench (prepared_state.hpp).
#include "src/bench/prepared_state.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>

#include "src/bench/entry_lock.hpp"
#include "src/drum/drum_run.hpp"
#include "src/drum/drum_setup.hpp"
#include "src/drum/scene_validate.hpp"
#include "src/drum/scene_writer.hpp"
#include "src/error.hpp"

namespace drumdem::bench {
namespace {

namespace fs = std::filesystem;
using drum::Checkpoint;
using drum::RunPhase;

constexpr const char* kPreparedFile = "prepared.bin";

// A finished run of this scene: the phase says so and the drum has turned the rotations asked.
bool finished(const Checkpoint& c, const std::string& scene_toml) {
  return c.scene_toml == scene_toml && c.run.phase == RunPhase::finished && c.run.rotations >= c.run.rotations_target;
}

// The checkpoint at path if it is readable and of this scene, else nullopt (a note on stderr for
// an unreadable one or one of another scene: a checkpoint of an older format, a hash collision).
std::optional<Checkpoint> checkpoint_of_scene(const std::string& path, const std::string& scene_toml) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  try {
    Checkpoint c = drum::read_checkpoint(path);
    if (c.scene_toml == scene_toml) return c;
    std::cerr << "drumdem bench: ignoring " << path << ": it holds another scene\n";
  } catch (const std::exception& e) {
    std::cerr << "drumdem bench: ignoring an unusable cached state: " << e.what() << "\n";
  }
  return std::nullopt;
}

// The preparation run in dir, resumed from its checkpoint or from the start; it leaves its final
// checkpoint in dir. A stop signal propagates as RunInterrupted, saying that the next call resumes.
void run_preparation(const drum::Scene& prep, const fs::path& dir, bool resume, bool quiet) {
  drum::RunOptions ro;
  ro.out_dir = dir.string();
  ro.quiet = quiet;
  if (resume) ro.resume_dir = ro.out_dir;
  try {
    drum::run_drum(prep, ro);
  } catch (const drum::RunInterrupted& e) {  // "interrupted by SIGTERM at t = ... steps; checkpoint ..."
    const std::string what = e.what();
    throw drum::RunInterrupted(e.signal_number(), what.substr(0, what.find(';')) +
                                                      "; the preparation's checkpoint is in " + dir.string() +
                                                      ": the next drumdem bench of this scene resumes it");
  }
}

// Empties the cache entry dir for a preparation from the start: a killed or older drumdem may have
// left results there (an unreadable checkpoint, a time series without its checkpoint) that a fresh
// drum run would refuse to overwrite. Everything in dir is the cache's own.
void clear_entry(const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (ec) throw OutputError("drumdem bench: cannot clear the cache entry " + dir.string() + " (" + ec.message() + ")");
}

}  // namespace

const char* to_string(Preparation p) {
  switch (p) {
    case Preparation::cached:
      return "cached";
    case Preparation::resumed:
      return "resumed";
    case Preparation::fresh:
      return "new";
  }
  return "?";
}

std::string default_cache_folder() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/drumdem";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/drumdem";
  return "/tmp/drumdem-cache";
}

drum::Scene preparation_scene(const drum::Scene& scene) {
  drum::Scene prep = scene;
  // Every integrator is timed from the same established flow, prepared with velocity Verlet: the
  // flow is the scene's, not the integrator's, and an integrator that is slow (or, adaptive, at
  // its tightest in a dense bed) would otherwise spend most of a benchmark preparing it.
  prep.integrator = "verlet";
  // turns during the linear spin-up of duration T to omega: omega T / (2 (2 pi))
  const double spin_rotations = std::abs(drum::drum_omega_rad_s(scene)) * scene.drum.spin_up_s / (4 * std::numbers::pi);
  prep.output.rotations = spin_rotations + 1.0;
  prep.output.summary_last_rotations = prep.output.rotations;
  prep.output.sample_every_rotations = prep.output.rotations;
  prep.output.snapshot_rotations.clear();
  prep.output.vtk = false;
  prep.output.checkpoint_every_rotations = 0;
  return prep;
}

PreparedState prepared_state(const drum::Scene& scene, const std::string& cache_dir, bool quiet) {
  const drum::Scene prep = preparation_scene(scene);
  drum::validate(prep);  // first: an InputError below is then the cache's, not the scene's
  const std::string key = drum::to_toml(prep);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(drum::fnv1a64(key.data(), key.size())));
  const fs::path dir = fs::path(cache_dir.empty() ? default_cache_folder() : cache_dir) / ("bench-" + std::string(hex));
  const EntryLock lock(dir.string(), quiet);  // one preparation of an entry at a time
  PreparedState out;
  out.file = (dir / kPreparedFile).string();
  std::optional<Checkpoint> entry = checkpoint_of_scene(out.file, key);
  if (entry && finished(*entry, key)) {
    out.checkpoint = std::move(*entry);
    out.how = Preparation::cached;
    return out;
  }
  std::error_code ec;
  fs::remove(out.file, ec);  // not a finished preparation of this scene: the cache holds no other

  // The preparation run in dir: resumed (or, already finished, taken over) from its checkpoint when
  // one of this scene is there, else from the start in an emptied folder.
  const std::string work = (dir / drum::checkpoint_file_name).string();
  std::optional<Checkpoint> last = checkpoint_of_scene(work, key);
  if (last && !finished(*last, key)) {
    if (!quiet)
      std::cerr << "drumdem bench: resuming the interrupted preparation in " << dir.string()
                << " at t = " << last->system.t_s << " s\n";
    try {
      run_preparation(prep, dir, true, quiet);
    } catch (const InputError& e) {  // e.g. its timeseries.csv is gone or cut short: prepared afresh
      std::cerr << "drumdem bench: the preparation in " << dir.string() << " cannot be resumed (" << e.what()
                << "); preparing it from the start\n";
      last.reset();
    }
  }
  if (last) {
    out.how = Preparation::resumed;
  } else {
    if (!quiet) std::cerr << "drumdem bench: preparing established flow (cached in " << dir.string() << ")\n";
    clear_entry(dir);
    run_preparation(prep, dir, false, quiet);
  }
  last = drum::read_checkpoint(work);
  if (!finished(*last, key))
    throw std::runtime_error("drumdem bench: the preparation in " + dir.string() + " did not finish");
  drum::write_checkpoint(out.file, *last);  // atomic: a prepared.bin is always a whole, finished one
  out.checkpoint = std::move(*last);
  return out;
}

}  // namespace drumdem::bench
