// The bridge between LCM message types and the report's plain structs: the
// only file of the metric code that knows field names of swarmmsg types.
#pragma once

#include <optional>
#include <type_traits>
#include <utility>

#include "formation_target.hpp"
#include "run_description.hpp"
#include "run_metrics.hpp"
#include "status_totals.hpp"
#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/sim_status_t.hpp"
#include "tick_frame.hpp"

namespace swarm::report {

/// `metrics_hold_s` [s] of a run_info_t-like message when its type has that
/// field (a later version of run_info_t may add it) and it is positive; else nullopt.
template <class RunInfo>
std::optional<double> metricsHoldOf(const RunInfo& m);

/// Roles, nominal shape, radii, edges and scalars of run_info_t. Also reads
/// `metrics_hold_s` when a later version of the type carries that field.
RunDescription describeRun(const swarmmsg::run_info_t& m);

using logio::affineOf;

DroneSample droneSampleOf(const swarmmsg::drone_state_t& m);
PoseSample poseSampleOf(const swarmmsg::agent_pose_t& m);
/// Shortest STATUS_HIT range and the number of hits.
RangeSample rangeSampleOf(const swarmmsg::range_scan_t& m);
using logio::countersOf;
/// The simulator's health counters (seen = true).
SimCounters simCountersOf(const swarmmsg::sim_status_t& m);

namespace detail {
template <class T, class = void>
struct HasMetricsHold : std::false_type {};
template <class T>
struct HasMetricsHold<T, std::void_t<decltype(std::declval<const T&>().metrics_hold_s)>> : std::true_type {};
}  // namespace detail

template <class RunInfo>
std::optional<double> metricsHoldOf(const RunInfo& m) {
  if constexpr (detail::HasMetricsHold<RunInfo>::value) {
    if (m.metrics_hold_s > 0) return static_cast<double>(m.metrics_hold_s);
  }
  return std::nullopt;
}

}  // namespace swarm::report
