#pragma once
// Running gnuplot (Debian: gnuplot-nox) on a script file. The scripts the plots write set their
// output with `if (!exists("out")) out = '<final.png>'; set output out`, so a person can rerun
// the kept script by hand, while run_gnuplot_to() renders into a temporary file and renames it
// over the final PNG (atomic).
#include <string>

namespace drumdem::output {

// `text` as a gnuplot single-quoted string literal ('' stands for a quote inside).
std::string gnuplot_quoted(const std::string& text);

// The two lines that choose the output file, for the top of a script.
std::string gnuplot_output_lines(const std::string& final_png_path);

// Runs `gnuplot -e "out='<tmp>'" script_path` (no shell; gnuplot dies with drumdem), then renames
// the result to final_png_path.
// Throws std::runtime_error if gnuplot is not installed, exits with an error (its messages are in
// the exception), or leaves no output file.
void run_gnuplot_to(const std::string& script_path, const std::string& final_png_path);

}  // namespace drumdem::output
