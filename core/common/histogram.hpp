// Log-bucketed histogram of non-negative durations (or any magnitudes) for
// percentiles over long runs in bounded memory: two significant digits per
// decade (a percentile is at most 1/m above the sample, m = 10..99 its first
// two digits: 10% at 10.x, 1% at 99.x), from 1 to 1e9 units. Pure; no allocation
// after construction.
#pragma once

#include <array>
#include <cstdint>

namespace swarm {

class Histogram {
 public:
  void add(double value);
  int64_t count() const { return count_; }
  double mean() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  double max() const { return max_; }
  double min() const { return count_ ? min_ : 0.0; }
  /// Value below which a fraction q (0..1) of the samples fall (bucket upper edge, capped at max()).
  double percentile(double q) const;
  void reset();

 private:
  static constexpr int kDecades = 9;
  static constexpr int kPerDecade = 90;  // mantissas 10..99
  static int bucketOf(double v);
  static double upperEdge(int bucket);
  std::array<int64_t, kDecades * kPerDecade + 2> bins_{};
  int64_t count_ = 0;
  double sum_ = 0, max_ = 0, min_ = 0;
};

}  // namespace swarm
