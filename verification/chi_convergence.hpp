#pragma once
// The convergence of chi (issue #10 item 5, docs/verification.md "Convergence of chi"): the
// time-averaged chi of one scene run at a ladder of steps, with several integrators and several
// fill seeds, judged against the run at the finest step of the reference integrator. A run
// agrees when |chi - chi_ref| <= kAgreementSigmas * sqrt(e^2 + e_ref^2), where a run's error bar
// e = max(se, sd_seeds): se the standard error of its summary window (block averaging, or the lag-1 widening)
// (src/drum/block_average.hpp), sd_seeds the spread of chi over independent fills at one step,
// the noise floor of a single run. The floor matters: the drum's chi is chaotic, so runs at two
// steps are two realisations, and a window's se (correlations within one run) can be far below
// the spread between runs while segregation is still developing (issue #10 item 4). The verdict
// on se alone is reported beside it (agrees_within_run_errors).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace drumdem::verification {

// Two combined standard errors: a converged run misses by chance about 1 time in 20 per row (a
// normal difference), a 1-sigma bar would fail a converged run 1 time in 3.
constexpr double kAgreementSigmas = 2.0;

// One drum run of the ladder, as its summary.json reports it.
struct ChiRun {
  std::string integrator;
  double dt_over_tc = 0;
  std::uint64_t seed = 1;
  std::string folder;  // where its results are
  std::string status;  // "finished", or the sweep's word for why not
  std::optional<double> mean, standard_error;
  std::size_t samples = 0;
  bool plateau = false;  // the block average reached its plateau (else its error bar may be low)
  double dt_s = 0;
};

struct ChiRow {
  ChiRun run;
  bool reference = false;
  std::optional<double> difference, combined_error;  // chi - chi_ref and sqrt(e^2 + e_ref^2), e with the floor
  std::optional<double> combined_run_error;          // sqrt(se^2 + se_ref^2), the runs' own errors alone
  std::optional<double> difference_over_seed_sd;     // the difference in units of the seeds' spread
  bool agrees = false;                               // within kAgreementSigmas combined_error
  bool agrees_within_run_errors = false;             // within kAgreementSigmas combined_run_error
  std::string reason;                                // why it does not agree, or why it could not be judged
};

struct SeedSpread {
  std::string integrator;
  double dt_over_tc = 0;
  std::vector<ChiRun> runs;           // every seed at that step
  std::optional<double> mean, sd;     // over the finished runs' chi (sd with n - 1)
  std::optional<double> mean_error;   // sd / sqrt(n)
  std::optional<double> mean_run_se;  // the runs' own standard errors, averaged: against sd
};

struct ChiConvergence {
  std::vector<ChiRow> rows;  // the reference seed's runs, by integrator, then coarse to fine
  SeedSpread seeds;
  std::optional<ChiRun> reference;
  std::map<std::string, std::optional<double>> recommended;  // integrator -> dt/t_c
  std::optional<double> recommended_dt_over_tc;              // the reference integrator's
  bool passed = false;
  std::vector<std::string> problems;  // why it did not pass
};

struct ConvergenceSpec {
  std::string reference_integrator;
  std::uint64_t reference_seed = 1;
  double seed_dt_over_tc = 0;  // the step of the seed runs (reference integrator)
  std::size_t min_seeds = 4, min_steps = 3, min_integrators = 2;
};

// Judges the runs: every run of the reference seed against the finest step of the reference
// integrator; the seed runs (the reference integrator at spec.seed_dt_over_tc) give the spread.
// Per integrator, the recommended step is the coarsest at which it and every finer step agree.
// It passes when every row agrees and the ladder has the spec's steps, integrators and seeds.
ChiConvergence judge_chi_convergence(const std::vector<ChiRun>& runs, const ConvergenceSpec& spec);

nlohmann::json to_json(const ChiConvergence& c);
std::string chi_table(const ChiConvergence& c);  // the rows, the seeds and the verdict, for stdout

}  // namespace drumdem::verification
