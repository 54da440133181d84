#pragma once
// The prepared states of drumdem bench: a scene run through settling, spin-up and one rotation of
// flow, so that the benchmark times established flow. Cached per resolved preparation scene in
// CACHE/bench-<hash>/, where the preparation runs as an ordinary drum run (checkpoint.bin,
// timeseries.csv, ...) and, once it has finished, leaves prepared.bin, the cache entry: its final
// checkpoint, written atomically (temporary file, fsync, rename). Only a prepared.bin of the same
// scene whose run is finished (phase and rotations) is a cache hit; any other prepared.bin is
// removed. An interrupted preparation (SIGINT, SIGTERM, SIGHUP, a time limit, a kill) leaves no
// prepared.bin; the next call resumes it from its last checkpoint. A preparation that cannot be
// resumed (an unreadable checkpoint, one of an older format, its time series gone) is run again
// from the start in the emptied folder.
#include <string>

#include "src/drum/checkpoint.hpp"
#include "src/drum/scene.hpp"

namespace drumdem::bench {

// cached: prepared.bin was there; resumed: an earlier call's preparation was continued (or, found
// finished, taken over); fresh ("new"): prepared from the start by this call.
enum class Preparation { cached, resumed, fresh };
const char* to_string(Preparation p);

struct PreparedState {
  drum::Checkpoint checkpoint;  // a finished preparation
  std::string file;             // its prepared.bin
  Preparation how = Preparation::fresh;
};

// The preparation scene of a benchmark scene: integrator = verlet (whatever the benchmark times),
// output.rotations = spin-up rotations + 1, one sample, no snapshots, VTK or periodic checkpoints.
drum::Scene preparation_scene(const drum::Scene& scene);

// The prepared state of `scene` from the cache folder (cached, resumed or prepared afresh). A stop
// signal during the preparation propagates as drum::RunInterrupted, its checkpoint written.
PreparedState prepared_state(const drum::Scene& scene, const std::string& cache_dir, bool quiet);

// Default cache folder: $XDG_CACHE_HOME/drumdem, else ~/.cache/drumdem, else /tmp/drumdem-cache.
std::string default_cache_folder();

}  // namespace drumdem::bench
