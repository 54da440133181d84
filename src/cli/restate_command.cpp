// drumdem restate-errors: a finished run's summary.json error bars by this build's estimator
// (src/drum/restate_errors.hpp; docs/verification.md "Error bars of time averages").
#include <iomanip>
#include <optional>
#include <sstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "src/cli/commands.hpp"
#include "src/drum/restate_errors.hpp"

namespace drumdem::cli {
namespace {

struct RestateArgs {
  std::vector<std::string> dirs;
  bool write = false;
};

std::string se_text(const std::optional<double>& se) {
  if (!se) return "none";
  std::ostringstream os;
  os << std::setprecision(3) << *se;
  return os.str();
}

void run_restate(const RestateArgs& a) {
  // Every folder is read, checked and restated before any is written: a bad one leaves all as they were.
  std::vector<drum::RestatedSummary> restated;
  for (const std::string& d : a.dirs) restated.push_back(drum::restate_errors(d));
  if (a.write)
    for (const drum::RestatedSummary& r : restated)
      if (r.changed) drum::write_restated(r);
  for (const drum::RestatedSummary& r : restated) {
    const drum::RestatedField& chi = r.fields.front();
    std::cout << r.dir << ": chi s.e. " << se_text(chi.old_standard_error) << " -> " << se_text(chi.new_standard_error)
              << " (" << chi.new_method;
    if (chi.lag1_autocorrelation) std::cout << ", lag-1 r " << std::setprecision(2) << *chi.lag1_autocorrelation;
    std::cout << "); " << r.fields.size() << " time averages, "
              << (!r.changed ? "unchanged"
                  : a.write  ? "summary.json rewritten"
                             : "would change (--write writes)")
              << "\n";
  }
}

}  // namespace

void add_restate(CLI::App& app) {
  auto a = std::make_shared<RestateArgs>();
  CLI::App* sub = app.add_subcommand(
      "restate-errors",
      "state a finished run's summary.json error bars again by this build's estimator, from its timeseries.csv");
  sub->add_option("dirs", a->dirs, "finished run folders (summary.json and timeseries.csv)")
      ->check(a_path())
      ->required();
  sub->add_flag("--write", a->write, "rewrite summary.json where an error changes (else only print)");
  sub->callback([a] { run_restate(*a); });
}

}  // namespace drumdem::cli
