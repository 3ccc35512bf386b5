// Runs gnuplot on generated scripts, when it is installed.
#pragma once

#include <string>
#include <vector>

namespace swarm::report {

/// Full path of `program` found on PATH, or "" when it is not installed.
std::string findOnPath(const std::string& program);

struct GnuplotResult {
  bool ran = false;                  // gnuplot was found and started
  std::vector<std::string> failed;   // scripts that exited non-zero (see gnuplot.log)
};

/// Runs `gnuplot SCRIPT` for each script with `dir` as the working directory,
/// appending its output to dir/gnuplot.log, up to `jobs` (>= 1) at a time:
/// the scripts are independent, and each is one single-threaded process
/// (measured: 4 plots of a 40 s run take ~3.5 s of CPU, most of a report).
GnuplotResult runGnuplot(const std::string& gnuplot, const std::string& dir, const std::vector<std::string>& scripts,
                         int jobs = 1);

/// Processors this process may run on (at least 1).
int usableCpus();

}  // namespace swarm::report
