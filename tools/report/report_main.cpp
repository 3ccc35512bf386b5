// swarm-report: computes a run's metrics from an LCM log or from live LCM
// traffic (for example while the stock lcm-logplayer replays a log), and
// writes DIR/metrics.json, CSV time series and gnuplot plots.
//
//   swarm-report LOG [--out DIR]
//   swarm-report --listen [--lcm-url URL] [--until-idle S] [--out DIR]
//
// Reads every SWARM_* channel (lcmtypes/bridge/channels.hpp): RUN_INFO, SENSE_<id>,
// POSE_<id>, AFFINE, STATUS_<id>, EVENT, SIM_STATUS, TICK. Publishes nothing.
// Anything else on the bus or in the log (other programs' channels or types,
// damaged events) is counted in metrics.json and otherwise ignored.
//
// Exit codes: 0 metrics written; 1 usage; 2 nothing usable read (missing, empty,
// foreign or unreadable log; nothing heard) - metrics.json is still written when
// the input could be opened; 3 outputs could not be written; 4 LCM could not start.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "event_sources.hpp"
#include "events_csv.hpp"
#include "formation_snapshots.hpp"
#include "gnuplot_runner.hpp"
#include "plot_scripts.hpp"
#include "metrics_json.hpp"
#include "report_timing.hpp"
#include "plot_tracks.hpp"
#include "report_outputs.hpp"
#include "run_accumulator.hpp"
#include "summary_table.hpp"
#include "time_series_csv.hpp"

namespace fs = std::filesystem;
using namespace swarm::report;

namespace {

constexpr int kExitUsage = 1, kExitNothingUsable = 2, kExitOutput = 3, kExitLcm = 4;

struct Options {
  std::string log;
  bool listen = false;
  ListenOptions live{"udpm://239.255.76.67:7667?ttl=0", 2.0, 60.0};
  std::string out_dir;
  std::optional<double> hold_s, tolerance_m;
  double avoid_merge_s = 1.0;
  int csv_every = 0;
  double snapshot_every_s = 0.0;
  bool no_plots = false, no_pdf = false, quiet = false;
  int plot_jobs = 0;  // 0: usableCpus()
  std::string world;
  double band_m = 0.5;
};

int parse(int argc, char** argv, Options& o) {
  CLI::App app{"swarm-report: metrics.json, CSV time series and plots of a swarm run, from an LCM log or live LCM"};
  auto* log = app.add_option("log", o.log, "LCM log file (as written by lcm-logger or swarm-launch)");
  auto* listen = app.add_flag("--listen", o.listen, "listen to live LCM traffic instead of reading a file");
  log->excludes(listen);
  app.add_option("--lcm-url", o.live.url, "LCM URL for --listen")->capture_default_str();
  app.add_option("--until-idle", o.live.until_idle_s, "[s] --listen stops after this long without any message")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--first-timeout", o.live.first_message_s, "[s] --listen gives up when nothing at all arrives")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--out", o.out_dir, "output directory (default: the log's directory; with --listen: .)");
  app.add_option("--hold", o.hold_s, "[s] convergence hold (default: run_info metrics_hold_s, else 2)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--tolerance", o.tolerance_m, "[m] formation error counted as converged (default: run_info)")
      ->check(CLI::PositiveNumber);
  app.add_option("--avoid-merge", o.avoid_merge_s, "[s] an avoidance flag off for at most this long does not end the episode")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--csv-every", o.csv_every, "write every K-th tick to the CSV files (0: 1 up to 10 agents, else agents/10)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--snapshot-every", o.snapshot_every_s, "[s] formation drawn every S in the trajectory plot (0: duration/6)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--world", o.world, "OctoMap .bt for the trajectory plot (default: run_info.world_path)");
  app.add_option("--obstacle-band", o.band_m, "[m] obstacles within this height of the flown altitudes are drawn")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_flag("--no-plots", o.no_plots, "write no plot scripts or images");
  app.add_flag("--no-pdf", o.no_pdf, "PNG only");
  app.add_option("--plot-jobs", o.plot_jobs, "gnuplot processes at a time (default: the processors usable)")
      ->check(CLI::PositiveNumber);
  app.add_flag("-q,--quiet", o.quiet, "no summary table on stdout");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? -1 : kExitUsage;  // -1: --help was printed
  }
  if (o.log.empty() && !o.listen) {
    std::cerr << app.help() << "\nswarm-report: give a LOG file or --listen\n";
    return kExitUsage;
  }
  return 0;
}

std::string defaultOutDir(const Options& o) {
  if (o.listen) return ".";
  const fs::path dir = fs::path(o.log).parent_path();
  return dir.empty() ? "." : dir.string();
}

std::string nothingUsable(const Options& o, const swarm::logio::RunTimeline& in) {
  const auto& d = in.decodeStats();
  const std::string what = o.listen ? "nothing usable heard on " + o.live.url : o.log + ": nothing usable";
  return what + " (" + std::to_string(in.events()) + " event(s), 0 swarm messages; foreign channels " +
         std::to_string(d.foreign_channel) + ", undecodable " +
         std::to_string(d.undecodable + in.guard().rejected_by_guard + in.guard().decode_exceptions +
                        in.guard().bad_envelopes) + ")";
}

int doMain(int argc, char** argv) {
  Options o;
  if (const int rc = parse(argc, argv, o)) return rc < 0 ? 0 : rc;
  if (!o.listen) {
    std::error_code ec;
    if (!fs::exists(o.log, ec)) {
      std::cerr << "swarm-report: " << o.log << ": no such file\n";
      return kExitNothingUsable;
    }
  }
  if (o.out_dir.empty()) o.out_dir = defaultOutDir(o);
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) {
    std::cerr << "swarm-report: " << o.out_dir << ": cannot create the output directory: " << ec.message() << "\n";
    return kExitOutput;
  }

  AccumulatorOptions acc_opt;
  acc_opt.hold_s = o.hold_s;
  acc_opt.tolerance_m = o.tolerance_m;
  acc_opt.avoidance_merge_gap_s = o.avoid_merge_s;
  swarm::logio::RunTimeline ingest;
  RunAccumulator acc(acc_opt);
  acc.attach(ingest.on);
  std::optional<TimeSeriesCsv> series;
  FormationSnapshots snapshots(o.out_dir + "/formation_snapshots.csv", o.snapshot_every_s);
  try {
    series.emplace(o.out_dir, o.csv_every);
  } catch (const std::exception& e) {
    std::cerr << "swarm-report: " << e.what() << "\n";
    return kExitOutput;
  }
  PlotTracks tracks(kMaxAgentLines);
  acc.addObserver(&*series);
  acc.addObserver(&snapshots);
  if (!o.no_plots) acc.addObserver(&tracks);

  SourceInfo source{o.listen ? "listen" : "file", o.listen ? o.live.url : o.log};
  std::optional<LogDamage> damage;
  PhaseClock clock;
  try {
    if (o.listen) {
      const ListenResult r = listenLive(o.live, ingest, [&] {
        std::cerr << "swarm-report: listening on " << o.live.url << " (stops after " << o.live.until_idle_s
                  << " s without traffic)" << std::endl;
      });
      if (r.stopped_by_signal) std::cerr << "swarm-report: stopped by signal after " << r.messages << " message(s)\n";
      if (r.nothing_heard) std::cerr << "swarm-report: no message within " << o.live.first_message_s << " s\n";
    } else {
      damage = readLogFile(o.log, ingest);
      if (!damage->report.empty()) std::cerr << "swarm-report: " << o.log << ": damaged log: " << damage->report << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "swarm-report: " << e.what() << "\n";
    return o.listen ? kExitLcm : kExitNothingUsable;
  }

  const RunMetrics m = acc.finish();
  nlohmann::json j = metricsJson(m, source, ingest.decodeStats(), ingest.guard(), damage ? &*damage : nullptr);
  j["log_size"] = logSizeJson(ingest);
  const bool usable = ingest.decodeStats().decoded > 0;
  ReportTiming timing;
  timing.read_s = clock.lap();  // the one pass: decoding, metrics and the CSV rows written as ticks settle
  try {
    series->close();
    snapshots.close();
    writeEventsCsv(o.out_dir + "/events.csv", m);
    timing.outputs_s = clock.lap();
    PlotOutcome plots;
    if (!o.no_plots && usable) {
      PlotOptions po;
      po.out_dir = o.out_dir;
      po.pdf = !o.no_pdf;
      po.world_override = o.world;
      po.search_dirs = {o.listen ? "." : defaultOutDir(o), "."};
      po.band_half_height_m = o.band_m;
      po.has_snapshots = !snapshots.times().empty();
      po.tracks = &tracks;
      po.jobs = o.plot_jobs > 0 ? o.plot_jobs : usableCpus();
      plots = writePlots(m, po);
      timing.plots_s = clock.lap();
      timing.plot_jobs = po.jobs;
    }
    j["outputs"] = {{"dir", o.out_dir},
                    {"csv_every_ticks", series->everyTicks()},
                    {"images", plots.images},
                    {"notes", plots.notes}};
    writeJsonFile(o.out_dir + "/metrics.json", j);
    timing.outputs_s += clock.lap();
    timing.log_bytes = j["log_size"]["total_bytes"].get<int64_t>();
    // Wall times apart from metrics.json, which must be the same for the same log.
    writeJsonFile(o.out_dir + "/report_timing.json", timing.toJson());
    for (const std::string& n : plots.notes) std::cerr << "swarm-report: " << n << "\n";
    std::cerr << "swarm-report: " << timing.line() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "swarm-report: " << e.what() << "\n";
    return kExitOutput;
  }
  for (const std::string& w : m.warnings) std::cerr << "swarm-report: warning: " << w << "\n";
  if (!o.quiet) printSummary(std::cout, j);
  if (!usable) {
    std::cerr << "swarm-report: " << nothingUsable(o, ingest) << "\n";
    return kExitNothingUsable;
  }
  std::cerr << "swarm-report: wrote " << o.out_dir << "/metrics.json\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return doMain(argc, argv); }
