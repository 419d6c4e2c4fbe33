// The plotting tool: gnuplot, run as a child process (no shell).
#pragma once

#include <string>

namespace crossdyn::report {

// $CROSSDYN_GNUPLOT if set, else the first executable "gnuplot" on $PATH.
// Throws std::runtime_error saying how to get one if there is none.
std::string find_gnuplot();

// `gnuplot --version`, e.g. "gnuplot 5.4 patchlevel 4".
std::string gnuplot_version(const std::string& exe);

// Runs `exe script` with `dir` as the working directory. Throws
// std::runtime_error with gnuplot's messages if it fails.
void run_gnuplot(const std::string& exe, const std::string& dir, const std::string& script);

}  // namespace crossdyn::report
