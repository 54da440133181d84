// The polling loop of the pool: start points into free slots, reap children, pass on signals.
#include "src/sweep/pool.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>

#include "src/drum/checkpoint.hpp"
#include "src/drum/stop_signals.hpp"
#include "src/sweep/child_process.hpp"
#include "src/sweep/point_lock.hpp"
#include "src/sweep/point_record.hpp"

namespace drumdem::sweep {

namespace fs = std::filesystem;

namespace {

struct Running {
  std::size_t index;
  std::string folder;
  PointLock lock;  // held while the point's run lives
  Attempt attempt;
  std::chrono::steady_clock::time_point started;
};

// If run_pool leaves by an exception (a record that cannot be written, a failed spawn), its
// running children would go on unwatched, holding no lock: they are stopped as a signal stops
// them (they checkpoint) and reaped before the error goes on.
struct StopChildrenOnError {
  std::vector<Running>& running;
  const int exceptions = std::uncaught_exceptions();
  ~StopChildrenOnError() {
    if (std::uncaught_exceptions() == exceptions) return;
    for (const Running& r : running)
      if (r.attempt.pid > 0) kill(static_cast<pid_t>(r.attempt.pid), SIGTERM);  // never 0: the whole group
    for (const Running& r : running) {
      if (r.attempt.pid <= 0) continue;
      int status = 0;
      while (waitpid(static_cast<pid_t>(r.attempt.pid), &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
};

// The arguments of `drumdem run` for point k: a fresh start, or a resume from its checkpoint. A
// fresh start passes --overwrite: the folder has no checkpoint and no summary (folder_state), so
// whatever results it holds are an earlier failed attempt's, to be cleared rather than mixed in.
// A resume names the point's scene too, which the run compares with its checkpoint's: the same
// scene resumes, one with a larger output.rotations (the plan raised it) extends the run.
std::vector<std::string> run_arguments(const SweepContext& ctx, std::size_t k, const std::string& folder, bool resume) {
  std::vector<std::string> args{"run"};
  if (const std::string base = point_base(*ctx.plan, k); !base.empty()) args.push_back(base);
  for (const std::string& o : point_overrides(*ctx.plan, k)) args.insert(args.end(), {"--set", o});
  if (resume)
    args.insert(args.end(), {"--resume", folder});
  else
    args.insert(args.end(), {"--out", folder, "--overwrite"});
  args.insert(args.end(), {"--quiet", "--threads", std::to_string(ctx.threads_per_point)});
  if (!ctx.plan->verify) args.push_back("--no-verify");  // each run says so in its summary.json
  return args;
}

// Where a resumed run begins: its checkpoint's rotations (0 if it cannot be read; the run then says why).
double checkpoint_rotations(const std::string& folder) {
  try {
    return drum::read_checkpoint((fs::path(folder) / "checkpoint.bin").string()).run.rotations;
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

PoolResult run_pool(const SweepContext& ctx, PointSource& source, int slots) {
  PoolResult result;
  std::vector<Running> running;
  const StopChildrenOnError guard{running};
  bool stopping = false, exhausted = false;
  int forwarded = 0;
  const Plan& plan = *ctx.plan;
  const std::string total = std::to_string(point_count(plan));
  while (true) {
    source.tick();
    if (const int sig = SignalLatch::pending(); sig != 0 && sig != forwarded) {
      if (!stopping) source.stop();
      stopping = true;
      forwarded = sig;
      for (const Running& r : running) kill(static_cast<pid_t>(r.attempt.pid), sig);
      std::cerr << ctx.log_prefix << ": " << drum::signal_name(sig) << ": passed on to " << running.size()
                << " running point(s), which write their checkpoints; no new point starts\n";
      result.interrupted_by = sig;
    }
    // a signal caught while points start ends the starting at once (it is passed on above next turn)
    while (!stopping && !exhausted && static_cast<int>(running.size()) < slots && SignalLatch::pending() == 0) {
      const std::optional<std::size_t> k = source.next();
      if (!k) {
        exhausted = true;
        break;
      }
      const std::string folder = point_folder(plan, ctx.out_dir, *k);
      const auto finished_earlier = [&] {
        if (folder_state(folder, ctx.scenes.at(*k)) != FolderState::finished) return false;
        ++result.skipped;
        std::cerr << ctx.log_prefix << ": point " << *k << "/" << total << " (" << point_description(plan, *k)
                  << ") finished earlier: skipped\n";
        return true;
      };
      if (finished_earlier()) continue;
      std::optional<PointLock> lock = PointLock::try_take(folder);
      if (!lock) {
        std::cerr << ctx.log_prefix << ": point " << *k << "/" << total
                  << ": being run by another sweep process (its lock is held): not started\n";
        result.failures.push_back("point " + std::to_string(*k) + " (" + folder + "): run by another sweep process");
        continue;
      }
      if (finished_earlier()) continue;  // by the process that held the lock a moment ago
      const FolderState state = folder_state(folder, ctx.scenes.at(*k));
      const RecordedRun recorded = recorded_run(folder);
      if (const long busy = recorded.pid) {
        std::cerr << ctx.log_prefix << ": point " << *k << "/" << total << ": still being run by pid " << busy
                  << " (an earlier sweep's child): not started\n";
        result.failures.push_back("point " + std::to_string(*k) + " (" + folder + "): still running as pid " +
                                  std::to_string(busy));
        continue;
      }
      // Another host's record cannot be checked from here, and is most often a task lost with its
      // node (SIGKILL, preemption): resubmitting must resume it, so it is run, and the log says so.
      if (!recorded.remote_host.empty())
        std::cerr << ctx.log_prefix << ": point " << *k << "/" << total << ": its record says running on "
                  << recorded.remote_host << " (not checked from here; taken as ended): run here\n";
      fs::create_directories(folder);
      Running r{*k, folder, std::move(*lock), {}, std::chrono::steady_clock::now()};
      r.attempt.action = state == FolderState::resumable ? "resume" : "start";
      r.attempt.status = "running";
      r.attempt.started_unix_s = unix_time_s();
      r.attempt.start_rotations = state == FolderState::resumable ? checkpoint_rotations(folder) : 0;
      r.attempt.host = this_host();
      r.attempt.pid = spawn_self(ctx.executable, run_arguments(ctx, *k, folder, state == FolderState::resumable),
                                 (fs::path(folder) / "run.log").string());
      running.push_back(std::move(r));  // from here the guard stops it if the record cannot be written
      Running& started = running.back();
      write_point_record(plan, *k, folder, started.attempt);
      std::cerr << ctx.log_prefix << ": point " << *k << "/" << total << " (" << point_description(plan, *k)
                << "): " << (state == FolderState::resumable ? "resumed from its checkpoint" : "started") << ", pid "
                << started.attempt.pid << "\n";
    }
    for (auto it = running.begin(); it != running.end();) {
      const std::optional<ChildExit> e = try_reap(static_cast<pid_t>(it->attempt.pid));
      if (!e) {
        ++it;
        continue;
      }
      // Out of `running` before anything can throw: the guard must not signal a reaped (and maybe
      // reused) pid. Its lock is held until its record is written, at the end of this block.
      Running done = std::move(*it);
      it = running.erase(it);
      Attempt& a = done.attempt;
      a.exit_code = e->exit_code;
      a.signal = e->signal;
      a.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - done.started).count();
      a.status = status_of(e->exit_code, e->signal,
                           folder_state(done.folder, ctx.scenes.at(done.index)) == FolderState::finished);
      write_point_record(plan, done.index, done.folder, a);
      std::cerr << ctx.log_prefix << ": point " << done.index << "/" << total << ": " << a.status << " after "
                << a.wall_seconds << " s";
      if (a.status != "finished") {
        const std::string how =
            a.signal ? "signal " + std::to_string(a.signal) : "exit status " + std::to_string(a.exit_code);
        std::cerr << " (" << how << "; its log: " << (fs::path(done.folder) / "run.log").string() << ")";
        // An interrupted point is the sweep's own stop only if the sweep was signalled too; a
        // signal sent to the point alone (kill PID) leaves it unfinished, which is no success.
        if (a.status != "interrupted" || (result.interrupted_by == 0 && SignalLatch::pending() == 0))
          result.failures.push_back("point " + std::to_string(done.index) + " (" + done.folder + "): " + a.status +
                                    ", " + how);
      } else {
        ++result.ran;
      }
      std::cerr << "\n";
    }
    if (running.empty() && (stopping || exhausted)) break;
    poll_pause();
  }
  return result;
}

}  // namespace drumdem::sweep
