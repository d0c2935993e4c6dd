#include "analysis/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace scarab::experiments {
namespace {

TEST(Statistics, WilsonIntervalMatchesPublishedValues) {
  // 0/20 and 20/20: the bounds z^2/(n+z^2) and n/(n+z^2).
  EXPECT_NEAR(wilson_interval(0, 20).upper, 0.16113, 1e-5);
  EXPECT_EQ(wilson_interval(0, 20).lower, 0.0);
  EXPECT_NEAR(wilson_interval(20, 20).lower, 0.83887, 1e-5);
  EXPECT_EQ(wilson_interval(20, 20).upper, 1.0);
  EXPECT_NEAR(wilson_interval(5, 5).lower, 0.56551, 1e-5);
  // 3/5 (the paper's 60 %) and 10/20.
  EXPECT_NEAR(wilson_interval(3, 5).lower, 0.23072, 1e-4);
  EXPECT_NEAR(wilson_interval(3, 5).upper, 0.88237, 1e-4);
  EXPECT_NEAR(wilson_interval(10, 20).lower, 0.29930, 1e-4);
  EXPECT_NEAR(wilson_interval(10, 20).upper, 0.70070, 1e-4);
  EXPECT_DOUBLE_EQ(wilson_interval(10, 20).estimate, 0.5);
}

TEST(Statistics, WilsonIntervalOfNoTrialsIsUninformative) {
  const Interval none = wilson_interval(0, 0);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_EQ(none.upper, 1.0);
}

TEST(Statistics, RateDifferenceMatchesNewcombesWorkedExample) {
  // Newcombe (1998), Stat. Med. 17:873, example (a): 56/70 - 48/80 = 0.2000,
  // method 10 interval 0.0524 to 0.3339.
  const Interval d = rate_difference_interval(48, 80, 56, 70);
  EXPECT_NEAR(d.estimate, 0.2, 1e-12);
  EXPECT_NEAR(d.lower, 0.0524, 1e-4);
  EXPECT_NEAR(d.upper, 0.3339, 1e-4);
}

TEST(Statistics, RateDifferenceOfEqualZeroRatesStraddlesZero) {
  const Interval d = rate_difference_interval(0, 20, 0, 20);
  EXPECT_EQ(d.estimate, 0.0);
  EXPECT_NEAR(d.lower, -0.16113, 1e-5);
  EXPECT_NEAR(d.upper, 0.16113, 1e-5);
}

/// Independent values: each gets a seed of its own.
std::vector<SeededValue> independent(const std::vector<double>& values, long first_seed = 1) {
  std::vector<SeededValue> out;
  for (double v : values) out.push_back({first_seed++, v});
  return out;
}

TEST(Statistics, BootstrapOfAConstantIsThatConstant) {
  const Interval m = seed_bootstrap_mean_interval(independent({3.5, 3.5, 3.5, 3.5}), 7);
  EXPECT_EQ(m.estimate, 3.5);
  EXPECT_EQ(m.lower, 3.5);
  EXPECT_EQ(m.upper, 3.5);
}

TEST(Statistics, BootstrapMeanIntervalIsCloseToTheNormalOne) {
  std::vector<double> v;
  for (int k = 1; k <= 20; ++k) v.push_back(k);
  // mean 10.5, standard error sqrt(sum (x - 10.5)^2 / n) / sqrt(n) = 1.2895
  // (the bootstrap's plug-in variance): normal interval 10.5 +- 2.527.
  const Interval m = seed_bootstrap_mean_interval(independent(v), 1);
  EXPECT_DOUBLE_EQ(m.estimate, 10.5);
  EXPECT_NEAR(m.lower, 10.5 - 2.527, 0.3);
  EXPECT_NEAR(m.upper, 10.5 + 2.527, 0.3);
}

TEST(Statistics, BootstrapReplaysFromItsSeed) {
  // 40 values with distinct sums: the resampled means take so many values
  // that the 2.5 % and 97.5 % quantiles of 4,000 resamples differ between
  // any two streams of draws, and equal seeds give equal bits.
  std::vector<double> v;
  for (int k = 0; k < 40; ++k) v.push_back(std::sqrt(2.0 + k));
  const Interval a = seed_bootstrap_mean_interval(independent(v), 42);
  const Interval b = seed_bootstrap_mean_interval(independent(v), 42);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  std::vector<double> lowers;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    lowers.push_back(seed_bootstrap_mean_interval(independent(v), seed).lower);
  }
  std::sort(lowers.begin(), lowers.end());
  EXPECT_EQ(std::adjacent_find(lowers.begin(), lowers.end()), lowers.end()) << "two seeds drew the same resamples";
}

TEST(Statistics, BootstrapDifferenceSeparatesDistinctGroups) {
  const std::vector<double> low = {1.0, 1.2, 0.9, 1.1, 1.0, 0.8};
  const std::vector<double> high = {2.0, 2.2, 1.9, 2.1, 2.3, 1.8};
  const Interval d = seed_bootstrap_difference_interval(independent(low, 1), independent(high, 101), 5);
  EXPECT_NEAR(d.estimate, 1.05, 1e-12);
  EXPECT_GT(d.lower, 0.8);
  EXPECT_LT(d.upper, 1.3);
  EXPECT_TRUE(std::isnan(seed_bootstrap_difference_interval({}, independent(high), 5).estimate));
}

TEST(Statistics, SeedBootstrapCountsSeedsNotCopies) {
  // Four identical values per seed carry no more information than one: the
  // interval is that of one value per seed (the same draws of seeds).
  std::vector<SeededValue> once, four_times;
  for (int s = 0; s < 15; ++s) {
    const double v = (s * 7) % 11;
    once.push_back({1001L + s, v});
    for (int k = 0; k < 4; ++k) four_times.push_back({1001L + s, v});
  }
  const Interval a = seed_bootstrap_mean_interval(once, 9), b = seed_bootstrap_mean_interval(four_times, 9);
  EXPECT_DOUBLE_EQ(a.estimate, b.estimate);
  EXPECT_DOUBLE_EQ(a.lower, b.lower);
  EXPECT_DOUBLE_EQ(a.upper, b.upper);
  // Taking the 60 values as independent (a seed each) is narrower.
  std::vector<double> flat;
  for (const SeededValue& v : four_times) flat.push_back(v.value);
  const Interval naive = seed_bootstrap_mean_interval(independent(flat), 9);
  EXPECT_LT(naive.upper - naive.lower, 0.7 * (b.upper - b.lower));
  EXPECT_TRUE(std::isnan(seed_bootstrap_mean_interval({}, 9).estimate));
}

TEST(Statistics, SeedBootstrapDifferenceKeepsTheGroupsPaired) {
  // b is a plus 1 seed by seed, with a spread far larger than 1: paired,
  // the difference is exactly 1; taken as independent, it straddles 0.
  std::vector<SeededValue> a, b;
  for (int s = 0; s < 12; ++s) {
    const double v = 10.0 * ((s * 5) % 7);
    a.push_back({2001L + s, v});
    b.push_back({2001L + s, v + 1.0});
  }
  const Interval d = seed_bootstrap_difference_interval(a, b, 4);
  EXPECT_NEAR(d.estimate, 1.0, 1e-12);
  EXPECT_NEAR(d.lower, 1.0, 1e-9);
  EXPECT_NEAR(d.upper, 1.0, 1e-9);
  std::vector<double> va, vb;
  for (const SeededValue& v : a) va.push_back(v.value);
  for (const SeededValue& v : b) vb.push_back(v.value);
  const Interval apart = seed_bootstrap_difference_interval(independent(va, 1), independent(vb, 101), 4);
  EXPECT_LT(apart.lower, 0.0);
  EXPECT_GT(apart.upper, 0.0);
  // Groups on different seeds: each resample must hold both, and does.
  const Interval unpaired = seed_bootstrap_difference_interval({{1, 1.0}, {2, 1.2}, {3, 0.9}},
                                                               {{4, 2.0}, {5, 2.2}, {6, 1.9}}, 4);
  EXPECT_NEAR(unpaired.estimate, 1.0, 1e-12);
  EXPECT_GT(unpaired.lower, 0.5);
  EXPECT_LT(unpaired.upper, 1.5);
  EXPECT_TRUE(std::isnan(seed_bootstrap_difference_interval({}, b, 4).estimate));
}

TEST(Statistics, QuantileInterpolatesLikeNumpy) {
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile({4.0, 1.0, 3.0, 2.0}, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

}  // namespace
}  // namespace scarab::experiments
