// What a drum run records while the drum turns (drum_samples.hpp).
#include "src/drum/drum_samples.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "src/drum/drum_setup.hpp"
#include "src/drum/timeseries_columns.hpp"
#include "src/error.hpp"
#include "src/output/atomic_output.hpp"
#include "src/output/snapshot_png.hpp"

namespace drumdem::drum {
namespace {

namespace fs = std::filesystem;

output::Frame frame_of(const DrumRun& run, double rotations) {
  const System& sys = run.sys;
  const auto s = sys.state().view();
  const DiscProperties& d = sys.kernel().discs();
  output::Frame f;
  f.t_s = sys.time();
  f.rotations = rotations;
  f.drum_radius_m = run.radius_m;
  f.drum_angle_rad = run.omega_rad_s * (sys.time() - run.rc.t0_s);
  f.x_m = s.x();
  f.y_m = s.y();
  f.vx_m_s = s.vx();
  f.vy_m_s = s.vy();
  f.spin_rad_s = s.spin();
  f.radius_m = d.radius_m;
  f.species = d.species;
  for (const SpeciesSpec& sp : run.scene.species) f.styles.push_back({sp.name, sp.colour});
  return f;
}

// timeseries.csv's header line, with its newline.
std::string csv_header(const std::vector<std::string>& species_names) {
  std::ostringstream os;
  write_csv_header(os, species_names);
  return os.str();
}

bool same_folder(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

}  // namespace

void check_resume_timeseries(const std::string& resume_dir, std::uint64_t bytes, const std::string& checkpoint_path) {
  const std::string source = (fs::path(resume_dir) / "timeseries.csv").string();
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(source, ec);
  if (ec || size < bytes)
    throw InputError("checkpoint " + checkpoint_path + ": " + source +
                     (ec ? " is missing" : " has " + std::to_string(size) + " bytes") + ", the checkpoint records " +
                     std::to_string(bytes) + "; allowed: the output folder the checkpoint was written in");
}

SampleRecorder::SampleRecorder(DrumRun& run)
    : run_(run),
      csv_path_((fs::path(run.options.out_dir) / "timeseries.csv").string()),
      snapshot_rotations_(run.scene.output.snapshot_rotations) {
  std::sort(snapshot_rotations_.begin(), snapshot_rotations_.end());
}

void SampleRecorder::start() {
  RunCounters& rc = run_.rc;
  csv_.open(csv_path_, std::ios::binary | std::ios::trunc);
  if (!csv_) reject("--out", run_.options.out_dir, "the output folder cannot be written");
  const std::string header = csv_header(run_.species_names);
  csv_ << header;
  rc.csv_bytes = header.size();
  rc.pvd.clear();
  rc.samples.clear();
  open_pvd();
}

void SampleRecorder::reopen(const std::string& checkpoint_path) {
  const RunOptions& opt = run_.options;
  const std::uint64_t bytes = run_.rc.csv_bytes;
  check_resume_timeseries(opt.resume_dir, bytes, checkpoint_path);
  const std::string source = (fs::path(opt.resume_dir) / "timeseries.csv").string();
  std::ifstream in(source, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(bytes));
  if (!in) throw std::runtime_error("cannot read " + source);
  in.close();
  // Rows of an older drumdem (a checkpoint of an earlier format) are rewritten under today's
  // header, so that the rows appended below match the file's header.
  std::string now = csv_header(run_.species_names);
  now.pop_back();  // the newline
  const std::string kept = in_todays_columns(head, now, source);
  if (kept != head || !same_folder(opt.resume_dir, opt.out_dir)) {
    output::write_text_atomically(csv_path_, kept);
    run_.rc.csv_bytes = kept.size();
  } else {
    fs::resize_file(csv_path_, bytes);
  }
  csv_.open(csv_path_, std::ios::binary | std::ios::app);
  if (!csv_) reject("--out", opt.out_dir, "the output folder cannot be written");
  // A resume into another folder takes the VTK frames written so far along.
  if (run_.scene.output.vtk && !same_folder(opt.resume_dir, opt.out_dir)) {
    fs::create_directories(fs::path(opt.out_dir) / "vtk");
    for (const PvdEntry& e : run_.rc.pvd) {
      const fs::path from = fs::path(opt.resume_dir) / "vtk" / e.file;
      std::error_code ec;
      fs::copy_file(from, fs::path(opt.out_dir) / "vtk" / e.file, fs::copy_options::overwrite_existing, ec);
      if (ec)
        throw InputError("--resume " + opt.resume_dir + ": cannot copy VTK frame " + from.string() + ": " +
                         ec.message());
    }
  }
  open_pvd();
}

void SampleRecorder::open_pvd() {
  if (!run_.scene.output.vtk) return;
  const fs::path dir = fs::path(run_.options.out_dir) / "vtk";
  fs::create_directories(dir);
  pvd_ = std::make_unique<output::PvdIndex>((dir / "frames.pvd").string());
  for (const PvdEntry& e : run_.rc.pvd) pvd_->add(e.t_s, e.file);
}

void SampleRecorder::write(const Observables& sample) {
  RunCounters& rc = run_.rc;
  Observables o = sample;
  if (!rc.samples.empty()) {  // the budget since the first sample, where the drum starts turning
    const EnergySample& first = rc.samples.front().energy;
    o.energy_residual_J = o.energy.budget_J() - first.budget_J();
    o.wall_work_since_start_J = o.energy.wall_work_J - first.wall_work_J;
  }
  std::ostringstream row;
  write_csv_row(row, o);
  const std::string text = row.str();
  csv_.write(text.data(), static_cast<std::streamsize>(text.size()));
  csv_.flush();
  if (!csv_)  // exit 4; a resume cuts the file back to the rows its checkpoint records
    throw OutputError("cannot write " + csv_path_ + " (appending a row failed); the last checkpoint and its rows stay");
  rc.csv_bytes += text.size();
  rc.samples.push_back(o);
  if (!pvd_) return;
  const double t = run_.sys.time();
  const std::string name = output::vtu_frame_name(pvd_->size());
  output::write_vtu((fs::path(run_.options.out_dir) / "vtk" / name).string(), frame_of(run_, o.rotations));
  pvd_->add(t, name);
  rc.pvd.push_back({t, name});
}

void SampleRecorder::snapshots_up_to(double rotations) {
  RunCounters& rc = run_.rc;
  while (rc.next_snapshot < snapshot_rotations_.size() && rotations >= snapshot_rotations_[rc.next_snapshot]) {
    std::ostringstream name;
    name << "snapshot_rot" << std::fixed << std::setprecision(2) << snapshot_rotations_[rc.next_snapshot] << ".png";
    output::write_snapshot_png((fs::path(run_.options.out_dir) / name.str()).string(), frame_of(run_, rotations));
    ++rc.next_snapshot;
  }
}

void SampleRecorder::finish(double rotations) {
  output::write_snapshot_png((fs::path(run_.options.out_dir) / "final.png").string(), frame_of(run_, rotations));
  csv_.close();
  if (!csv_)
    throw OutputError("cannot write " + csv_path_ + " (closing it failed); the last checkpoint and its rows stay");
}

}  // namespace drumdem::drum
