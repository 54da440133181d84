#include "src/output/gnuplot_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "src/output/atomic_output.hpp"

namespace drumdem::output {
namespace {

namespace fs = std::filesystem;

// The first executable `name` on PATH, or "" if there is none. Looked up before the fork, so the
// child does nothing but async-signal-safe calls.
std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path && *path ? path : "/usr/local/bin:/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

struct Finished {
  int exit_status;  // -1 if it did not exit normally
  std::string output;
};

// Runs argv[0] with its stdout and stderr captured. The child is killed when drumdem dies
// (PR_SET_PDEATHSIG): a drumdem ended by SIGKILL leaves no gnuplot behind that would go on writing
// into a temporary after the next run has swept the stale ones away.
Finished run_child(std::vector<std::string> argv) {
  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(out[0]);
    ::close(out[1]);
    throw std::runtime_error(std::string("cannot start ") + argv[0] + ": " + std::strerror(errno));
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(126);  // drumdem died before the line above took effect
    ::dup2(out[1], 1);
    ::dup2(out[1], 2);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(out[1]);
  std::string output;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(out[0], buf, sizeof buf);
    if (n > 0)
      output.append(buf, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR)
      break;
  }
  ::close(out[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace

std::string gnuplot_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gnuplot_output_lines(const std::string& final_png_path) {
  return "if (!exists(\"out\")) out = " + gnuplot_quoted(final_png_path) + "\nset output out\n";
}

void run_gnuplot_to(const std::string& script_path, const std::string& final_png_path) {
  const std::string gnuplot = on_path("gnuplot");
  if (gnuplot.empty())
    throw std::runtime_error(
        "gnuplot is not installed (no 'gnuplot' on PATH; Debian package gnuplot-nox), needed for " + final_png_path);
  AtomicTarget target(final_png_path);
  const Finished run = run_child({gnuplot, "-e", "out = " + gnuplot_quoted(target.temporary_path()), script_path});
  if (run.exit_status != 0)
    throw std::runtime_error("gnuplot failed (exit status " + std::to_string(run.exit_status) + ") on " + script_path +
                             ":\n" + run.output);
  std::error_code ec;
  if (fs::file_size(target.temporary_path(), ec) == 0 || ec)
    throw std::runtime_error("gnuplot wrote no image for " + final_png_path + " (script " + script_path + "):\n" +
                             run.output);
  target.commit();
}

}  // namespace drumdem::output
