// Judging chi against step, integrator and seed (verification/chi_convergence.hpp).
#include "verification/chi_convergence.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "verification/gate.hpp"

namespace drumdem::verification {

namespace {

bool judged(const ChiRun& r) { return r.status == "finished" && r.mean && r.standard_error; }

std::string why_not_judged(const ChiRun& r) {
  if (r.status != "finished") return "run " + r.status;
  return r.mean ? "no standard error (fewer than 2 samples in its window)" : "no chi (no samples in its window)";
}

SeedSpread seed_spread(const std::vector<ChiRun>& runs, const ConvergenceSpec& spec) {
  SeedSpread s;
  s.integrator = spec.reference_integrator;
  s.dt_over_tc = spec.seed_dt_over_tc;
  std::vector<double> chi, se;
  for (const ChiRun& r : runs) {
    if (r.integrator != spec.reference_integrator || r.dt_over_tc != spec.seed_dt_over_tc) continue;
    s.runs.push_back(r);
    if (!judged(r)) continue;
    chi.push_back(*r.mean);
    se.push_back(*r.standard_error);
  }
  std::sort(s.runs.begin(), s.runs.end(), [](const ChiRun& a, const ChiRun& b) { return a.seed < b.seed; });
  const double n = static_cast<double>(chi.size());
  if (chi.empty()) return s;
  double mean = 0, ss = 0, mean_se = 0;
  for (std::size_t i = 0; i < chi.size(); ++i) {
    mean += chi[i] / n;
    mean_se += se[i] / n;
  }
  for (const double c : chi) ss += (c - mean) * (c - mean);
  s.mean = mean;
  s.mean_run_se = mean_se;
  if (chi.size() >= 2) {
    s.sd = std::sqrt(ss / (n - 1));
    s.mean_error = *s.sd / std::sqrt(n);
  }
  return s;
}

// The reference seed's runs: by integrator (the reference first), then coarse to fine.
std::vector<ChiRun> ladder_runs(const std::vector<ChiRun>& runs, const ConvergenceSpec& spec) {
  std::vector<ChiRun> out;
  for (const ChiRun& r : runs)
    if (r.seed == spec.reference_seed) out.push_back(r);
  std::sort(out.begin(), out.end(), [&](const ChiRun& a, const ChiRun& b) {
    const bool ra = a.integrator == spec.reference_integrator, rb = b.integrator == spec.reference_integrator;
    if (ra != rb) return ra;
    if (a.integrator != b.integrator) return a.integrator < b.integrator;
    return a.dt_over_tc > b.dt_over_tc;
  });
  return out;
}

ChiRow judge_row(const ChiRun& r, const ChiRun* ref, const SeedSpread& seeds) {
  ChiRow row;
  row.run = r;
  row.reference = &r == ref;
  if (!judged(r)) {
    row.reason = why_not_judged(r);
    return row;
  }
  if (!ref || !judged(*ref)) {
    row.reason = "the reference run has no chi to compare with";
    return row;
  }
  row.difference = *r.mean - *ref->mean;
  const double floor = seeds.sd.value_or(0);
  row.combined_run_error = std::hypot(*r.standard_error, *ref->standard_error);
  row.combined_error = std::hypot(std::max(*r.standard_error, floor), std::max(*ref->standard_error, floor));
  if (floor > 0) row.difference_over_seed_sd = *row.difference / floor;
  if (row.reference) {  // agrees with itself; its own error bar is in the table
    row.agrees = row.agrees_within_run_errors = true;
    row.combined_error.reset();
    row.combined_run_error.reset();
    return row;
  }
  row.agrees = std::abs(*row.difference) <= kAgreementSigmas * *row.combined_error;
  row.agrees_within_run_errors = std::abs(*row.difference) <= kAgreementSigmas * *row.combined_run_error;
  if (!row.agrees) {
    std::ostringstream os;
    os << "|chi - chi_ref| = " << std::abs(*row.difference) << " > " << kAgreementSigmas << " x "
       << *row.combined_error;
    row.reason = os.str();
  }
  return row;
}

}  // namespace

ChiConvergence judge_chi_convergence(const std::vector<ChiRun>& runs, const ConvergenceSpec& spec) {
  ChiConvergence c;
  c.seeds = seed_spread(runs, spec);
  const std::vector<ChiRun> ladder = ladder_runs(runs, spec);
  const ChiRun* ref = nullptr;
  for (const ChiRun& r : ladder)
    if (r.integrator == spec.reference_integrator && (!ref || r.dt_over_tc < ref->dt_over_tc)) ref = &r;
  if (ref) c.reference = *ref;
  std::set<std::string> integrators;
  std::set<double> ref_steps;
  for (const ChiRun& r : ladder) {
    c.rows.push_back(judge_row(r, ref, c.seeds));
    integrators.insert(r.integrator);
    if (r.integrator == spec.reference_integrator) ref_steps.insert(r.dt_over_tc);
  }
  for (const std::string& name : integrators) {
    std::vector<double> coarse_to_fine;
    for (const ChiRow& row : c.rows)
      if (row.run.integrator == name) coarse_to_fine.push_back(row.run.dt_over_tc);
    c.recommended[name] = coarsest_passing(coarse_to_fine, [&](double f) {
      for (const ChiRow& row : c.rows)
        if (row.run.integrator == name && row.run.dt_over_tc == f) return row.agrees;
      return false;
    });
  }
  if (auto it = c.recommended.find(spec.reference_integrator); it != c.recommended.end())
    c.recommended_dt_over_tc = it->second;

  if (!ref) c.problems.push_back("no run of the reference integrator " + spec.reference_integrator);
  for (const ChiRow& row : c.rows)
    if (!row.agrees) {
      std::ostringstream os;
      os << row.run.integrator << " at dt/t_c = " << row.run.dt_over_tc << ": " << row.reason;
      c.problems.push_back(os.str());
    }
  if (ref_steps.size() < spec.min_steps)
    c.problems.push_back(std::to_string(ref_steps.size()) + " steps of " + spec.reference_integrator + ", fewer than " +
                         std::to_string(spec.min_steps));
  if (integrators.size() < spec.min_integrators)
    c.problems.push_back(std::to_string(integrators.size()) + " integrators, fewer than " +
                         std::to_string(spec.min_integrators));
  std::size_t finished_seeds = 0;
  for (const ChiRun& r : c.seeds.runs) finished_seeds += judged(r) ? 1 : 0;
  if (finished_seeds < spec.min_seeds)
    c.problems.push_back(std::to_string(finished_seeds) + " seeds with chi at the seed step, fewer than " +
                         std::to_string(spec.min_seeds));
  c.passed = c.problems.empty();
  return c;
}

namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json run_json(const ChiRun& r) {
  return {{"integrator", r.integrator},
          {"dt_over_tc", r.dt_over_tc},
          {"dt_s", r.dt_s},
          {"seed", r.seed},
          {"folder", r.folder},
          {"status", r.status},
          {"chi_mean", opt(r.mean)},
          {"chi_standard_error", opt(r.standard_error)},
          {"samples", r.samples},
          {"block_average_plateau", r.plateau}};
}

}  // namespace

nlohmann::json to_json(const ChiConvergence& c) {
  nlohmann::json j;
  j["passed"] = c.passed;
  j["rule"] =
      "a run agrees when |chi - chi_ref| <= 2 sqrt(e^2 + e_ref^2), chi_ref the finest step of the "
      "reference integrator, e = max(se, sd_seeds), se the standard error of the run's "
      "summary window (summary.json: block averaging or the lag-1 widening, the larger), sd_seeds the "
      "spread over the seed runs (the noise floor of one run); the "
      "recommended step is the coarsest at which it and every finer step agree";
  j["agreement_sigmas"] = kAgreementSigmas;
  j["reference"] = c.reference ? run_json(*c.reference) : nlohmann::json(nullptr);
  j["table"] = nlohmann::json::array();
  for (const ChiRow& row : c.rows) {
    nlohmann::json e = run_json(row.run);
    e["reference"] = row.reference;
    e["difference"] = opt(row.difference);
    e["combined_error"] = opt(row.combined_error);
    e["combined_run_error"] = opt(row.combined_run_error);
    e["agrees_within_run_errors"] = row.agrees_within_run_errors;
    e["difference_over_seed_sd"] = opt(row.difference_over_seed_sd);
    e["agrees"] = row.agrees;
    if (!row.reason.empty()) e["reason"] = row.reason;
    j["table"].push_back(e);
  }
  nlohmann::json s{{"integrator", c.seeds.integrator},
                   {"dt_over_tc", c.seeds.dt_over_tc},
                   {"chi_mean", opt(c.seeds.mean)},
                   {"chi_sd", opt(c.seeds.sd)},
                   {"chi_mean_error", opt(c.seeds.mean_error)},
                   {"mean_run_standard_error", opt(c.seeds.mean_run_se)},
                   {"runs", nlohmann::json::array()}};
  for (const ChiRun& r : c.seeds.runs) s["runs"].push_back(run_json(r));
  j["seeds"] = s;
  j["recommended"] = nlohmann::json::object();
  for (const auto& [name, f] : c.recommended) j["recommended"][name] = opt(f);
  j["recommended_dt_over_tc"] = opt(c.recommended_dt_over_tc);
  j["problems"] = c.problems;
  return j;
}

std::string chi_table(const ChiConvergence& c) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(4);
  os << "chi convergence (agreement: |chi - chi_ref| <= " << kAgreementSigmas
     << " x the combined error, each run's error max(s.e., seed sd); run s.e. alone in the 'by s.e.' column)\n"
     << "integrator  dt/t_c    chi      s.e.    chi-ref   comb.err  comb.s.e. /seed sd  by s.e.  verdict\n";
  auto num = [&os](const std::optional<double>& v, int width) {
    os.width(width);
    if (v)
      os << *v;
    else
      os << "-";
    os << " ";
  };
  for (const ChiRow& row : c.rows) {
    os.width(10);
    os << std::left << row.run.integrator << std::right << "  ";
    os.precision(4);
    num(row.run.dt_over_tc, 7);
    num(row.run.mean, 8);
    num(row.run.standard_error, 7);
    num(row.difference, 8);
    num(row.combined_error, 8);
    num(row.combined_run_error, 9);
    os.precision(2);
    num(row.difference_over_seed_sd, 8);
    os.precision(4);
    os << (row.reference || !row.difference ? "   -    " : row.agrees_within_run_errors ? "  agrees " : "  misses ");
    os << "  " << (row.reference ? "reference" : row.agrees ? "agrees" : "DISAGREES: " + row.reason) << "\n";
  }
  os << "seeds (" << c.seeds.integrator << " at dt/t_c = " << c.seeds.dt_over_tc << "):";
  for (const ChiRun& r : c.seeds.runs) {
    os << " " << r.seed << ": ";
    if (r.mean)
      os << *r.mean;
    else
      os << r.status;
  }
  os << "\n  mean ";
  num(c.seeds.mean, 0);
  os << "sd ";
  num(c.seeds.sd, 0);
  os << "(the noise floor of one run), s.e. of the mean ";
  num(c.seeds.mean_error, 0);
  os << "runs' own s.e. ";
  num(c.seeds.mean_run_se, 0);
  os << "\nrecommended dt/t_c:";
  for (const auto& [name, f] : c.recommended) {
    os << " " << name << " ";
    num(f, 0);
  }
  os << "\nchi convergence: " << (c.passed ? "passed" : "FAILED") << "\n";
  for (const std::string& p : c.problems) os << "  " << p << "\n";
  return os.str();
}

}  // namespace drumdem::verification
