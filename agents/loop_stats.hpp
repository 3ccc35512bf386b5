// Timing statistics of a periodic loop, in bounded memory: period, wake-up
// lateness against the absolute deadline, compute time, and deadline misses
// counted strictly. Pure: times are passed in, no clock is read.
//
// Strict counting: period j starts at its deadline D_j and its tick's output
// is due by D_j + period (the next deadline). A tick whose output comes later
// is a miss, and so is every period the loop skips to catch up after an
// overrun: a stall of five periods is five misses, not one miss and four
// ticks that silently never happened.
#pragma once

#include <cstdint>

#include "common/histogram.hpp"

namespace swarm::agent {

struct LoopStats {
  Histogram period_us, lateness_us, compute_us;
  int64_t ticks = 0;             // ticks executed
  int64_t deadline_misses = 0;   // deadlines passed without their tick's output (late ticks + skipped periods)
  int64_t deadlines_skipped = 0; // periods skipped without a tick (each also a miss)
  int64_t last_wake_ns = -1;
  int64_t first_wake_ns = -1;

  /// Records one tick of a periodic loop: it was due at deadline_ns, woke at
  /// wake_ns and had published its output at done_ns. Returns the next
  /// deadline to sleep until: deadline_ns + period_ns, or after an overrun
  /// the first later period whose own deadline (its end) has not yet passed
  /// at done_ns; the periods jumped over are counted as skipped and missed.
  int64_t recordPeriodic(int64_t deadline_ns, int64_t wake_ns, int64_t done_ns, int64_t period_ns) {
    record(deadline_ns, wake_ns, done_ns);
    int64_t next = deadline_ns + period_ns;
    if (done_ns > next) ++deadline_misses;  // this tick's output came after its deadline
    // Periods whose end passed before this tick was done: no tick can serve them.
    if (period_ns > 0 && done_ns >= next + period_ns) {
      const int64_t skipped = (done_ns - next) / period_ns;
      deadlines_skipped += skipped;
      deadline_misses += skipped;
      next += skipped * period_ns;
    }
    return next;
  }

  /// Records one tick of a loop without deadlines (lockstep: the tick starts
  /// when its inputs are there): timing only, never a miss.
  void recordUnpaced(int64_t wake_ns, int64_t done_ns) { record(wake_ns, wake_ns, done_ns); }

  /// Deadlines that came due: ticks executed plus periods skipped.
  int64_t deadlines() const { return ticks + deadlines_skipped; }

  /// Achieved tick rate: ticks per second between the first and the last
  /// wake-up (a skipped period lowers it); 0 before two ticks.
  double tickRateHz() const {
    if (ticks < 2 || last_wake_ns <= first_wake_ns) return 0.0;
    return static_cast<double>(ticks - 1) * 1e9 / static_cast<double>(last_wake_ns - first_wake_ns);
  }

 private:
  void record(int64_t deadline_ns, int64_t wake_ns, int64_t done_ns) {
    if (last_wake_ns >= 0) period_us.add((wake_ns - last_wake_ns) * 1e-3);
    last_wake_ns = wake_ns;
    if (first_wake_ns < 0) first_wake_ns = wake_ns;
    lateness_us.add(static_cast<double>(wake_ns > deadline_ns ? wake_ns - deadline_ns : 0) * 1e-3);
    compute_us.add((done_ns - wake_ns) * 1e-3);
    ++ticks;
  }
};

}  // namespace swarm::agent
