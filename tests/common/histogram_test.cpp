// Histogram::percentile against the sorted samples. The reference for q is
// the smallest sample x with at least q * n samples <= x (sorted[ceil(q n) - 1]).
// Buckets keep two significant digits (mantissa m = 10..99 per decade), so a
// percentile is the upper edge of the reference's bucket, capped at max():
// ref <= p <= ref * (m + 1) / m <= 1.1 ref for values in [1, 1e9). (The
// header's "relative error <= 1%" holds only near m = 99: 10% at m = 10.)
// Values below 1 share one bucket [0, 1): there the error is absolute, < 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "common/histogram.hpp"

namespace swarm {
namespace {

double reference(const std::vector<double>& sorted, double q) {
  const auto n = static_cast<double>(sorted.size());
  const auto rank = static_cast<size_t>(std::max(1.0, std::ceil(q * n)));
  return sorted[std::min(rank, sorted.size()) - 1];
}

std::vector<double> draw(size_t n, uint64_t seed, const std::function<double(std::mt19937_64&)>& sample) {
  std::mt19937_64 rng(seed);
  std::vector<double> v(n);
  for (double& x : v) x = sample(rng);
  std::sort(v.begin(), v.end());
  return v;
}

/// Every percentile q = 0.001..1 of `sorted` lies in [ref, ref * max_ratio].
void expectAboveBy(const std::vector<double>& sorted, double max_ratio) {
  Histogram h;
  for (double x : sorted) h.add(x);
  double worst_above = 0, worst_below = 1e9;
  for (int i = 1; i <= 1000; ++i) {
    const double q = i / 1000.0, ref = reference(sorted, q), p = h.percentile(q);
    EXPECT_LE(p, h.max());
    worst_above = std::max(worst_above, p / ref);
    worst_below = std::min(worst_below, p / ref);
  }
  EXPECT_GE(worst_below, 1.0) << "a percentile never lies below the sample it stands for";
  EXPECT_LE(worst_above, max_ratio);
}

TEST(HistogramPercentile, LogUniformSamplesAreWithinTenPercentAbove) {
  std::uniform_real_distribution<double> exponent(0.0, 8.9);  // 1 .. ~8e8
  expectAboveBy(draw(20000, 7, [&](std::mt19937_64& r) { return std::pow(10.0, exponent(r)); }), 1.1);
}

TEST(HistogramPercentile, LatencyLikeSamplesAreWithinTenPercentAbove) {
  // Microsecond latencies: a few hundred us with a long tail.
  std::lognormal_distribution<double> d(std::log(300.0), 0.6);
  expectAboveBy(draw(50000, 11, [&](std::mt19937_64& r) { return 1.0 + d(r); }), 1.1);
}

TEST(HistogramPercentile, HighMantissasAreWithinOnePercent) {
  // 99.xx x 10^k: the bucket is 1% of the value wide.
  std::uniform_real_distribution<double> m(99.0, 99.99);
  std::uniform_int_distribution<int> k(0, 6);
  expectAboveBy(draw(5000, 3, [&](std::mt19937_64& r) { return m(r) * std::pow(10.0, k(r)); }), 1.0102);
}

TEST(HistogramPercentile, BelowOneTheErrorIsLessThanOneUnit) {
  std::uniform_real_distribution<double> u(0.0, 3.0);
  const std::vector<double> v = draw(2000, 5, [&](std::mt19937_64& r) { return u(r); });
  Histogram h;
  for (double x : v) h.add(x);
  for (double q : {0.1, 0.25, 0.5}) {
    const double ref = reference(v, q), p = h.percentile(q);
    EXPECT_GE(p, ref);
    EXPECT_LT(p - ref, 1.0);
  }
}

TEST(HistogramPercentile, EmptyIsZero) {
  const Histogram h;
  EXPECT_EQ(h.count(), 0);
  EXPECT_EQ(h.percentile(0.0), 0.0);
  EXPECT_EQ(h.percentile(0.5), 0.0);
  EXPECT_EQ(h.percentile(1.0), 0.0);
  EXPECT_EQ(h.min(), 0.0);
  EXPECT_EQ(h.mean(), 0.0);
}

TEST(HistogramPercentile, OneSampleIsThatSampleAtEveryQ) {
  for (double x : {0.3, 1.0, 17.25, 4321.0}) {
    Histogram h;
    h.add(x);
    for (double q : {0.0, 0.01, 0.5, 0.99, 1.0}) EXPECT_DOUBLE_EQ(h.percentile(q), x) << x << " q " << q;
  }
}

TEST(HistogramPercentile, QZeroIsTheMinimumsBucketAndQOneIsTheMaximum) {
  Histogram h;
  for (double x : {250.0, 12.0, 980.0, 47.0, 3100.0}) h.add(x);
  EXPECT_GE(h.percentile(0.0), 12.0);
  EXPECT_LE(h.percentile(0.0), 13.0);  // upper edge of 12's bucket [12, 13)
  EXPECT_DOUBLE_EQ(h.percentile(1.0), 3100.0);
  // Out-of-range q is clamped.
  EXPECT_DOUBLE_EQ(h.percentile(-1.0), h.percentile(0.0));
  EXPECT_DOUBLE_EQ(h.percentile(7.0), 3100.0);
}

TEST(HistogramPercentile, NegativeAndNaNCountAsZero) {
  Histogram h;
  h.add(-5.0);
  h.add(std::nan(""));
  EXPECT_EQ(h.count(), 2);
  EXPECT_EQ(h.max(), 0.0);
  EXPECT_EQ(h.percentile(1.0), 0.0);
}

TEST(HistogramPercentile, ResetEmptiesIt) {
  Histogram h;
  h.add(5.0);
  h.reset();
  EXPECT_EQ(h.count(), 0);
  EXPECT_EQ(h.percentile(0.5), 0.0);
}

}  // namespace
}  // namespace swarm
