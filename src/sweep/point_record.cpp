// Point folders: their state and their sweep-point.json (docs/sweep.md "Point folders").
#include "src/sweep/point_record.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "src/build_info.hpp"
#include "src/drum/scene_io.hpp"
#include "src/drum/scene_writer.hpp"
#include "src/error.hpp"
#include "src/output/atomic_output.hpp"
#include "src/output/csv_columns.hpp"

namespace drumdem::sweep {

namespace fs = std::filesystem;

namespace {
constexpr const char* kRecordName = "sweep-point.json";

nlohmann::json attempt_json(const Attempt& a) {
  return {{"action", a.action},
          {"pid", a.pid},
          {"status", a.status},
          {"exit_code", a.exit_code},
          {"signal", a.signal},
          {"wall_seconds", a.wall_seconds},
          {"started_unix_s", a.started_unix_s},
          {"start_rotations", a.start_rotations},
          {"host", a.host},
          {"drumdem", build_json()}};  // the child is this process's own executable (pool.cpp)
}

// The pid of the record's last attempt if it is "running" and that process lives on this machine
// as the point's run: its command line has --out or --resume followed by the point's folder,
// however --out was spelt (a pid reused by another program, or a `tail -f` of the folder's log, or
// the run of point "...seed=10" for "...seed=1", or of the same point in another sweep's folder,
// does not count); else 0.
long live_pid(const nlohmann::json& r, const std::string& folder) {
  if (!r.is_object() || !r.contains("last") || !r["last"].is_object()) return 0;
  const nlohmann::json& last = r["last"];
  if (!last.contains("status") || last["status"] != "running" || !last.contains("pid") ||
      !last["pid"].is_number_integer())
    return 0;
  const long pid = last["pid"].get<long>();
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  const std::string cmdline{std::istreambuf_iterator<char>(in), {}};
  const std::string tail = "points/" + fs::path(folder).filename().string();
  std::vector<std::string> args;
  for (std::size_t at = 0; at < cmdline.size();) {  // NUL-separated arguments
    const std::size_t end = std::min(cmdline.find('\0', at), cmdline.size());
    args.push_back(cmdline.substr(at, end - at));
    at = end + 1;
  }
  // The process's own working directory resolves a relative folder it was given; where it cannot
  // be read (another user's process) the folder's last two names must match.
  std::error_code ec;
  const fs::path cwd = fs::read_symlink("/proc/" + std::to_string(pid) + "/cwd", ec);
  const fs::path here = ec ? fs::path() : fs::weakly_canonical(folder, ec);
  const auto is_folder = [&](std::string a) {
    while (a.size() > 1 && a.back() == '/') a.pop_back();
    const bool tail_matches =
        a == tail || (a.size() > tail.size() && a.compare(a.size() - tail.size(), tail.size(), tail) == 0 &&
                      a[a.size() - tail.size() - 1] == '/');
    if (!tail_matches || here.empty()) return tail_matches;
    std::error_code e;
    return fs::weakly_canonical(cwd / a, e) == here && !e;
  };
  for (std::size_t i = 1; i < args.size(); ++i)
    if ((args[i - 1] == "--out" || args[i - 1] == "--resume") && is_folder(args[i])) return pid > 0 ? pid : 0;
  return 0;
}
// The host of a record whose last attempt says "running" on a machine other than this one, else "".
std::string remote_host(const nlohmann::json& r) {
  if (!r.contains("last")) return "";
  const nlohmann::json& last = r["last"];  // an object (read_point_record)
  if (!last.contains("status") || last["status"] != "running" || !last.contains("host") || !last["host"].is_string())
    return "";
  const std::string host = last["host"].get<std::string>();
  return host.empty() || host == this_host() ? "" : host;
}
}  // namespace

FolderState folder_state(const std::string& folder, const std::string& scene_toml) {
  if (fs::is_regular_file(fs::path(folder) / "summary.json")) {
    std::ifstream in(fs::path(folder) / "scene.toml", std::ios::binary);
    const std::string echo{std::istreambuf_iterator<char>(in), {}};
    if (same_scene(echo, scene_toml) || !fs::is_regular_file(fs::path(folder) / "checkpoint.bin"))
      return FolderState::finished;
    return FolderState::resumable;
  }
  if (fs::is_regular_file(fs::path(folder) / "checkpoint.bin")) return FolderState::resumable;
  return FolderState::fresh;
}

bool same_scene(const std::string& echo_text, const std::string& resolved) {
  if (echo_text == resolved) return true;
  try {
    return drum::to_toml(drum::parse_scene(echo_text, "scene.toml")) == resolved;
  } catch (const InputError&) {  // not a scene this build reads: not this point's run
    return false;
  }
}

std::string point_folder(const Plan& plan, const std::string& out_dir, std::size_t k) {
  return (fs::path(out_dir) / "points" / point_folder_name(plan, k)).string();
}

nlohmann::json value_json(const AxisValue& v) {
  if (v.number) return v.is_integer ? nlohmann::json(static_cast<long long>(*v.number)) : nlohmann::json(*v.number);
  if (v.set_text == "true" || v.set_text == "false") return v.set_text == "true";
  return v.label;
}

nlohmann::json point_values_json(const Plan& plan, std::size_t k) {
  nlohmann::json values = nlohmann::json::object();
  const std::vector<std::size_t> choice = point_choice(plan, k);
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    values[plan.axes[a].key] = value_json(plan.axes[a].values[choice[a]]);
  return values;
}

std::string status_of(int exit_code, int signal, bool summary_written) {
  if (signal != 0) return "killed";
  switch (exit_code) {
    case 0:
      return summary_written ? "finished" : "failed";
    case 2:
      return "bad-input";
    case 3:
      return "unstable";
    case 129:  // SIGHUP: the run checkpointed and stopped, as for SIGINT and SIGTERM (docs/reliability.md)
    case 130:
    case 143:
      return "interrupted";
    default:
      return "failed";
  }
}

nlohmann::json read_point_record(const std::string& folder) {
  std::ifstream in(fs::path(folder) / kRecordName);
  if (!in) return nullptr;
  nlohmann::json r = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!r.is_object()) return nullptr;  // damaged or not JSON: as if there were none
  // Parts of the wrong shape are dropped, so that a reader may take `last` for an object and
  // `attempts` for an array of objects wherever they are there.
  if (r.contains("last") && !r["last"].is_object()) r.erase("last");
  if (r.contains("attempts")) {
    nlohmann::json kept = nlohmann::json::array();
    if (r["attempts"].is_array())
      for (const nlohmann::json& a : r["attempts"])
        if (a.is_object()) kept.push_back(a);
    r["attempts"] = kept;
  }
  return r;
}

RecordedRun recorded_run(const std::string& folder) {
  const nlohmann::json r = read_point_record(folder);
  return {live_pid(r, folder), remote_host(r)};
}

double unix_time_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string this_host() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string();
}

PointStatus point_status(const std::string& folder, const std::string& scene_toml) {
  PointStatus s;
  std::ifstream in(fs::path(folder) / "summary.json");
  s.summary = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json(nullptr);
  s.record = read_point_record(folder);
  if (s.summary.is_object() && s.summary.contains("chi")) {
    s.word = folder_state(folder, scene_toml) == FolderState::finished ? "finished" : "to extend";
    return s;
  }
  if (!s.record.contains("last")) {  // `last` an object where it is there (read_point_record)
    s.word = "not run";
    return s;
  }
  const nlohmann::json& last = s.record["last"];
  s.word = last.contains("status") && last["status"].is_string() ? last["status"].get<std::string>() : "unknown";
  if (s.word != "running") return s;
  s.remote_host = remote_host(s.record);
  if (!s.remote_host.empty()) return s;
  s.pid = live_pid(s.record, folder);
  if (s.pid == 0) s.word = "stopped";
  return s;
}

double rotations_reached(const std::string& folder) {
  std::ifstream in(fs::path(folder) / "timeseries.csv");
  std::string header, line, last;
  if (!std::getline(in, header)) return 0;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  const std::size_t column = output::find_column(output::split_csv_line(header), "rotations");
  const std::vector<std::string> row = output::split_csv_line(last);
  const double rotations = column < row.size() ? std::strtod(row[column].c_str(), nullptr) : 0;
  return std::isfinite(rotations) ? rotations : 0;
}

void write_point_record(const Plan& plan, std::size_t k, const std::string& folder, const Attempt& attempt) {
  nlohmann::json earlier = nlohmann::json::array();
  const nlohmann::json old = read_point_record(folder);
  if (old.contains("attempts")) earlier = old["attempts"];  // objects only (read_point_record)
  // The attempt being rewritten (its "running" entry) is replaced, not repeated.
  if (!earlier.empty() && earlier.back().contains("pid") && earlier.back()["pid"] == attempt.pid &&
      earlier.back().contains("status") && earlier.back()["status"] == "running")
    earlier.erase(earlier.size() - 1);
  earlier.push_back(attempt_json(attempt));
  nlohmann::json j;
  j["index"] = k;
  j["folder"] = fs::path(folder).filename().string();
  j["values"] = point_values_json(plan, k);
  j["overrides"] = point_overrides(plan, k);
  const std::string base = point_base(plan, k);
  j["base"] = base.empty() ? nlohmann::json(nullptr) : nlohmann::json(base);
  j["last"] = attempt_json(attempt);
  j["attempts"] = earlier;
  output::write_text_atomically((fs::path(folder) / kRecordName).string(), j.dump(2) + "\n");
}

}  // namespace drumdem::sweep
