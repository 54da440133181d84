#include "src/output/gnuplot_runner.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "src/output/atomic_output.hpp"

namespace drumdem::output {
namespace {

// `text` as one word for /bin/sh.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct Finished {
  int exit_status;  // -1 if it did not exit normally
  std::string output;
};

Finished run_shell(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot start a shell to run: " + command);
  std::string output;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) output.append(buf, n);
  const int status = ::pclose(pipe);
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
  AtomicTarget target(final_png_path);
  const std::string command = "gnuplot -e " + shell_quoted("out = " + gnuplot_quoted(target.temporary_path())) +
                              " " + shell_quoted(script_path) + " 2>&1";
  const Finished run = run_shell(command);
  if (run.exit_status == 127)
    throw std::runtime_error("gnuplot is not installed (no 'gnuplot' on PATH; Debian package gnuplot-nox), needed for " +
                             final_png_path);
  if (run.exit_status != 0)
    throw std::runtime_error("gnuplot failed (exit status " + std::to_string(run.exit_status) + ") on " +
                             script_path + ":\n" + run.output);
  std::error_code ec;
  if (std::filesystem::file_size(target.temporary_path(), ec) == 0 || ec)
    throw std::runtime_error("gnuplot wrote no image for " + final_png_path + " (script " + script_path + "):\n" +
                             run.output);
  target.commit();
}

}  // namespace drumdem::output
