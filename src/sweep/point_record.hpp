#pragma once
// What the sweep knows about one point's folder (OUT/points/<index>-<slug>): whether its run
// finished (summary.json, which `drumdem run` writes atomically at its end), can be resumed
// (checkpoint.bin) or must start, and the record of the sweep's attempts, sweep-point.json,
// rewritten atomically at the start and at the end of every attempt.
#include <nlohmann/json.hpp>
#include <string>

#include "src/sweep/plan.hpp"

namespace drumdem::sweep {

enum class FolderState { fresh, resumable, finished };

// `scene_toml` is the point's resolved scene by the plan. A folder with summary.json is finished
// if its scene.toml is that scene; if not, the plan has raised output.rotations since (the only
// change check_points lets through) and the run is resumable: `run --resume` extends it.
FolderState folder_state(const std::string& folder, const std::string& scene_toml);

// Whether a point folder's scene.toml text holds the scene `resolved` (to_toml of the plan's):
// the same text, or the same once read and written again by this build (a build that writes a new
// key with its default, or a number in another form, still knows its earlier points' runs).
bool same_scene(const std::string& echo_text, const std::string& resolved);

// The point's folder: OUT/points/<point_folder_name>.
std::string point_folder(const Plan& plan, const std::string& out_dir, std::size_t k);

// An axis value as JSON: a number (integer or float), true/false or a string.
nlohmann::json value_json(const AxisValue& v);
// {"key": value, ...} of point k, in axis order.
nlohmann::json point_values_json(const Plan& plan, std::size_t k);

// One attempt at a point: what the sweep did and how the child ended.
struct Attempt {
  std::string action;  // "start" or "resume"
  long pid = 0;
  std::string status;  // "running", then finished / interrupted / bad-input / unstable / failed / killed
  int exit_code = -1;  // the child's exit status, -1 if a signal ended it or it still runs
  int signal = 0;      // the signal that ended the child, 0 if none
  double wall_seconds = 0;
  double started_unix_s = 0;   // when the attempt began (unix_time_s)
  double start_rotations = 0;  // where its run began: 0, or its checkpoint's rotations on a resume
  std::string host;            // the machine it runs on (this_host): a pid means something there only
};

// Seconds since 1970 (UTC), now.
double unix_time_s();
// This machine's host name ("" if it cannot be read).
std::string this_host();

// The status word of a child's end (the exit codes of drumdem run: 0, 2, 3, 130, 143).
std::string status_of(int exit_code, int signal, bool summary_written);

// Writes OUT/points/<...>/sweep-point.json: the point (index, values, overrides), this attempt as
// its "last" entry, and the attempts before it (kept from the file already there) in "attempts".
void write_point_record(const Plan& plan, std::size_t k, const std::string& folder, const Attempt& attempt);

// Who, by the folder's record (one read of it), may be running the point now.
struct RecordedRun {
  // The pid of a `drumdem run` still working in this folder by the record's last attempt (a sweep
  // killed with -9 leaves its children running), or 0: the record says "running" and that
  // process is alive with the folder on its command line.
  long pid = 0;
  // The host of the last attempt if it says "running" there and that host is not this one (a
  // SLURM task on another node, whose process cannot be checked from here), else "".
  std::string remote_host;
};
RecordedRun recorded_run(const std::string& folder);

// The record's JSON, or null if the folder has none (or it cannot be read).
nlohmann::json read_point_record(const std::string& folder);

// A point's status (sweep.json's and --status's), from one read of its folder.
struct PointStatus {
  // "finished"; "to extend" (a finished run of the scene with a smaller output.rotations,
  // folder_state); else the last attempt's status from its record, where a record's "running" is
  // checked on this machine: said while that process lives, "stopped" if it is gone (the machine
  // stopped; a sweep and its child killed with -9), and taken as it stands for an attempt on
  // another host; "not run" without a record.
  std::string word;
  long pid = 0;             // the live process of a "running" point on this machine
  std::string remote_host;  // the host of a "running" point's attempt elsewhere, unchecked
  nlohmann::json record;    // its sweep-point.json, or null
  nlohmann::json summary;   // its summary.json, or null (discarded if damaged)
};
PointStatus point_status(const std::string& folder, const std::string& scene_toml);

// How far the point's run has got, in drum rotations: the last row of its timeseries.csv (a row
// every output.sample_every_rotations, and one at the end), or 0 if it has none yet (or the
// value is not a finite number).
double rotations_reached(const std::string& folder);

}  // namespace drumdem::sweep
