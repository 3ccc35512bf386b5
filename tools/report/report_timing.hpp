// Where swarm-report's wall time goes, per phase: the one pass over the log
// (decoding, metrics, CSV rows), the other outputs, the plots. Written to
// DIR/report_timing.json (never into metrics.json, which must be the same for
// the same log) for swarm-launch's whole-command figure.
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace swarm::report {

/// Seconds since the last lap (or construction), on the steady clock.
class PhaseClock {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

struct ReportTiming {
  double read_s = 0.0;     // [s] the pass over the log: decode, metrics, CSV rows
  double outputs_s = 0.0;  // [s] closing the CSV files, events.csv, metrics.json
  double plots_s = 0.0;    // [s] obstacle footprint, plot scripts and gnuplot (0 with --no-plots)
  int plot_jobs = 0;       // gnuplot processes at a time (0: no plots)
  int64_t log_bytes = 0;

  nlohmann::json toJson() const {
    return {{"read_s", read_s}, {"outputs_s", outputs_s}, {"plots_s", plots_s}, {"plot_jobs", plot_jobs},
            {"log_bytes", log_bytes}};
  }
  /// "report: read 0.31 s (35.4 MB, 114 MB/s), outputs 0.02 s, plots 1.9 s (2 at a time)".
  std::string line() const {
    char buf[192];
    const double mb = static_cast<double>(log_bytes) * 1e-6;
    std::snprintf(buf, sizeof buf, "report: read %.2f s (%.1f MB, %.0f MB/s), outputs %.2f s", read_s, mb,
                  read_s > 0 ? mb / read_s : 0.0, outputs_s);
    std::string s = buf;
    if (plot_jobs > 0) {
      std::snprintf(buf, sizeof buf, ", plots %.2f s (%d at a time)", plots_s, plot_jobs);
      s += buf;
    } else {
      s += ", no plots";
    }
    return s;
  }
};

}  // namespace swarm::report
