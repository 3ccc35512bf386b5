// RunAccumulator: computes a run's metrics from its typed swarm messages, in
// whatever order and from whatever source they come (a log file, live LCM,
// lcm-logplayer). Messages are grouped by control tick (logio::TickGrouper); a
// tick is evaluated once messages more than `frame_lag_ticks` later have arrived (so an affine_t published
// after the states of its tick still counts), and held back until run_info_t
// is known (up to `max_pending_ticks`, so a tool joining late still has the
// formation). Evaluated ticks go to FrameObservers in tick order.
//
// Feed it through attach(RunDecoder&) or the on*() methods; call finish() once.
//
// A damaged log can hold a payload whose fingerprint survived and whose other
// bytes are garbage; for fixed-size types it still decodes exactly. Such
// messages are recognised by impossible values and dropped (implausible_messages).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "common/sequence_tracker.hpp"
#include "run_decoder.hpp"
#include "run_metrics.hpp"
#include "series_analysis.hpp"
#include "status_totals.hpp"
#include "tick_frame.hpp"
#include "tick_grouper.hpp"

namespace swarm::report {

struct AccumulatorOptions {
  std::optional<double> hold_s;          // [s] convergence hold; else run_info's metrics_hold_s, else 2 s
  std::optional<double> tolerance_m;     // [m] overrides run_info.tolerance_m
  double avoidance_merge_gap_s = 1.0;    // [s] a flag off for at most this long does not end an episode
  int64_t collision_merge_ticks = 1;     // reports this many ticks apart are one collision episode
  int64_t frame_lag_ticks = 50;          // ticks to wait for late messages of a tick
  int64_t max_pending_ticks = 1000;      // ticks held back while run_info is unknown
  int64_t max_tick_jump = 3000;          // a tick this far past the newest one is garbage
};

constexpr double kDefaultHoldS = 2.0;

class RunAccumulator {
 public:
  explicit RunAccumulator(AccumulatorOptions options = {});

  /// Observers are called in the order added; they must outlive the accumulator's use.
  void addObserver(FrameObserver* observer) { observers_.push_back(observer); }
  /// Points the callbacks (a RunTimeline's `on`, or a RunDecoder) at this accumulator.
  void attach(logio::RunHandlers& handlers);

  void onRunInfo(const swarmmsg::run_info_t& m);
  void onState(const swarmmsg::drone_state_t& m);
  void onPose(const swarmmsg::agent_pose_t& m);
  void onRange(const swarmmsg::range_scan_t& m);
  void onAffine(const swarmmsg::affine_t& m);
  void onTick(const swarmmsg::sim_tick_t& m);
  void onStatus(const swarmmsg::agent_status_t& m);
  void onEvent(const swarmmsg::sim_event_t& m);
  void onSimStatus(const swarmmsg::sim_status_t& m);

  /// Evaluates every pending tick and returns the run's metrics. Call once.
  RunMetrics finish();

  /// The run description once a run_info_t has been read.
  const std::optional<RunDescription>& run() const { return run_; }

 private:
  struct AgentTrack {  // running per-agent extremes
    DroneMetrics m;
    std::optional<Eigen::Vector3d> last_p_W;
    SequenceTracker state_ticks, pose_seqs;  // holes, late and duplicates in what was read
  };

  /// A tick's frame, or null when the message is late (counted).
  TickFrame* frameFor(int64_t tick, int64_t utime);
  /// Puts a sample into its tick's frame (frame.*slot)[id]; a second one for the
  /// same agent and tick replaces the first and is counted.
  template <class Sample>
  void store(int64_t tick, int64_t utime, std::map<int, Sample> TickFrame::*slot, int id, const Sample& sample) {
    if (TickFrame* f = frameFor(tick, utime)) {
      auto [it, inserted] = (f->*slot).try_emplace(id, sample);
      if (!inserted) {
        ++m_.ingest.duplicate_messages;
        it->second = sample;
      }
    }
    flush(false);
  }
  /// False for values no real message has: tick or utime < 0, utime not
  /// tick * dt_control (within three ticks: drone_state_t documents
  /// t_k = tick * dt, and a real-time agent stamps a step without new
  /// simulator data up to two periods past its tick), or a tick more than
  /// max_tick_jump past the newest.
  bool plausible(int64_t tick, int64_t utime) const;
  /// plausible() plus an id >= 1 and finite values; counts what it refuses.
  bool accept(int id, bool finite, int64_t tick, int64_t utime);
  void flush(bool all);
  void evaluate(TickFrame& frame);
  void track(const TickFrame& frame);
  std::optional<AffineMap> affineFor(int64_t tick);
  AgentTrack& agent(int id);
  double holdS() const;
  double toleranceM() const;
  void analyseSeries(RunMetrics& out) const;
  void wingSpans(RunMetrics& out) const;
  void fillPerDrone(RunMetrics& out);

  AccumulatorOptions opt_;
  std::vector<FrameObserver*> observers_;
  bool observers_begun_ = false;
  std::optional<RunDescription> run_;
  logio::TickGrouper<TickFrame> frames_;          // ticks not yet evaluated
  std::optional<int64_t> newest_tick_;            // newest tick accepted so far
  double dt_from_ticks_s_ = 0.0;                  // [s] sim_tick_t.dt_control_us, until run_info says
  std::map<int64_t, AffineMap> affines_;          // tick -> parameters (pruned as ticks are evaluated)
  std::map<int, AgentTrack> tracks_;
  StatusTotals status_;
  std::vector<ContactEvent> contacts_;

  RunMetrics m_;                                  // run-level values filled while streaming
  std::vector<ErrorSample> error_series_;
  std::vector<int64_t> avoiding_utimes_;
  std::vector<std::pair<int64_t, double>> wing_span_series_;  // (utime, span [m]) of ticks with one
  std::map<int64_t, std::set<int>> avoiding_agents_;  // utime -> agents flagged then
};

}  // namespace swarm::report
