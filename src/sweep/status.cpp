// A sweep's progress, point by point (status.hpp).
#include "src/sweep/status.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "src/drum/scene_io.hpp"
#include "src/sweep/point_record.hpp"

namespace drumdem::sweep {

namespace {
// "31.0 of 100": rotations reached (to a tenth) of rotations wanted
std::string of(double reached, double wanted) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << reached << " of " << std::defaultfloat << std::setprecision(6) << wanted;
  return os.str();
}

// A number of the record's last attempt, or 0 if it has none (an older record) or another type.
double last_number(const nlohmann::json& record, const char* key) {
  const nlohmann::json& last = record["last"];
  return last.contains(key) && last[key].is_number() ? last[key].get<double>() : 0.0;
}

// ", 4.1 rotations/min, 12 min to go" for a running point whose record says when its attempt began
// and from how many rotations (records before 7e95451 do not): the rate over the attempt so far, a
// fresh start's settling included, so it is low at first.
std::string pace(const nlohmann::json& record, double reached, double wanted) {
  const double started = last_number(record, "started_unix_s");
  const double minutes = (unix_time_s() - started) / 60;
  const double rate = (reached - last_number(record, "start_rotations")) / minutes;
  if (started <= 0 || minutes <= 0 || !(rate > 0)) return "";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << ", " << rate << " rotations/min, " << std::setprecision(0)
     << (wanted - reached) / rate << " min to go";
  return os.str();
}

}  // namespace

void print_status(const Plan& plan, const std::string& out_dir, const std::vector<std::string>& scenes,
                  std::ostream& out) {
  const std::size_t n = point_count(plan);
  std::vector<std::string> order;  // status words in the order they first appear
  std::map<std::string, std::size_t> count;
  double reached_total = 0, wanted_total = 0;
  std::ostringstream rows;
  rows << "index\tstatus\trotations\tvalues\n";
  for (std::size_t k = 0; k < n; ++k) {
    const std::string folder = point_folder(plan, out_dir, k);
    const PointStatus st = point_status(folder, scenes.at(k));
    const std::string& status = st.word;
    const double wanted = drum::parse_scene(scenes[k], "point " + std::to_string(k)).output.rotations;
    // a finished run has reached its total; its last row is the end's sample, within a step of it
    const double reached = status == "finished" ? wanted : std::min(rotations_reached(folder), wanted);
    if (count[status]++ == 0) order.push_back(status);
    reached_total += reached;
    wanted_total += wanted;
    const std::string running = st.pid ? " (pid " + std::to_string(st.pid) + pace(st.record, reached, wanted) + ")"
                                : !st.remote_host.empty() ? " (on " + st.remote_host + ", not checked from here)"
                                                          : "";
    rows << k << "\t" << status << running << "\t" << of(reached, wanted) << "\t" << point_description(plan, k) << "\n";
  }
  out << "plan " << plan.path << ", --out " << out_dir << ": " << n << " point" << (n == 1 ? "" : "s");
  for (std::size_t i = 0; i < order.size(); ++i) out << (i ? ", " : ": ") << count[order[i]] << " " << order[i];
  out << "\n"
      << rows.str() << "rotations: " << of(reached_total, wanted_total) << " ("
      << std::lround(100 * reached_total / wanted_total) << " %)\n";
}

}  // namespace drumdem::sweep
