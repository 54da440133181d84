#pragma once
// What a drum run records while the drum turns (the sampling step): timeseries.csv, one row a
// sample; VTK frames with their .pvd index when output.vtk; the PNG snapshots of
// output.snapshot_rotations and final.png. The record's extent (csv_bytes, samples, pvd entries)
// is kept in the run's counters, so a checkpoint knows exactly how far it goes and a resumed run
// continues it.
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "src/drum/drum_context.hpp"
#include "src/drum/observables.hpp"
#include "src/output/vtk_writer.hpp"

namespace drumdem::drum {

// The resume folder's timeseries.csv must hold at least the `bytes` the checkpoint records (the
// rows written up to it); more is fine (rows written after it, dropped on resume). InputError else.
void check_resume_timeseries(const std::string& resume_dir, std::uint64_t bytes, const std::string& checkpoint_path);

class SampleRecorder {
 public:
  explicit SampleRecorder(DrumRun& run);

  // A fresh record: timeseries.csv with its header only, no VTK frames yet.
  void start();
  // A resumed run: OUT/timeseries.csv with exactly the rows up to the checkpoint (truncated in
  // place, or copied from the resume folder when --out is another one), and the VTK frames so far.
  void reopen(const std::string& resume_checkpoint_path);

  // One sample: a CSV row, and a VTK frame when asked. The energy residual and the wall's work
  // since the first sample are filled in here.
  void write(const Observables& sample);
  // A PNG snapshot for each of output.snapshot_rotations reached by `rotations`.
  void snapshots_up_to(double rotations);
  // final.png, and timeseries.csv closed.
  void finish(double rotations);

  const std::string& csv_path() const { return csv_path_; }

 private:
  void open_pvd();
  DrumRun& run_;
  std::string csv_path_;
  std::ofstream csv_;
  std::unique_ptr<output::PvdIndex> pvd_;
  std::vector<double> snapshot_rotations_;  // sorted
};

}  // namespace drumdem::drum
