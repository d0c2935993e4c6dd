#pragma once
// Interval estimates for judging the paper's claims (claims.hpp): Wilson
// score intervals for success rates, Newcombe's hybrid score interval for a
// difference of two rates, and percentile bootstrap intervals for means and
// differences of means that resample seeds (the trials of one seed share
// its random draws; values that are independent each get a seed of their
// own). Pure functions; the bootstrap's randomness is an explicit seed, so
// every interval replays bit for bit.
#include <cstdint>
#include <limits>
#include <vector>

namespace scarab::experiments {

/// A value that is not there (no trials, no such legs): not 0.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A point estimate and its two-sided interval (lower <= estimate <= upper).
struct Interval {
  double estimate = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

/// The standard normal quantile of a two-sided 95 % interval.
inline constexpr double kZ95 = 1.959963984540054;

/// Wilson score interval of a binomial rate k / n (Wilson 1927; Newcombe
/// 1998, method 3). n = 0 gives the uninformative [0, 1] around 0.
Interval wilson_interval(int successes, int trials, double z = kZ95);

/// Interval of the difference rate_b - rate_a of two independent rates by
/// Newcombe's hybrid score method (Newcombe 1998, method 10), built from the
/// two Wilson intervals.
Interval rate_difference_interval(int successes_a, int trials_a, int successes_b, int trials_b,
                                  double z = kZ95);

/// Fisher's exact test of two independent rates k_a / n_a and k_b / n_b,
/// two-sided: the probability, under equal rates and the table's margins
/// (hypergeometric), of a table no more likely than the one observed
/// (Agresti 2002, section 3.5; the tables within a relative 1e-7 of the
/// observed one's probability count as equally likely).
double fisher_exact_p(int successes_a, int trials_a, int successes_b, int trials_b);

/// Bootstrap resamples used by the claims (enough for the 2.5 % and 97.5 %
/// percentiles to settle to about 0.01 standard errors).
inline constexpr int kBootstrapResamples = 4000;

/// One trial's value and the seed it ran with. The trials of one seed share
/// its random draws (the uneven terrain, the posture noise, the IMU noise)
/// whatever their condition, so values pooled over conditions are not
/// independent, and two conditions compared seed by seed are paired.
struct SeededValue {
  long seed = 0;
  double value = 0.0;
};

/// Percentile bootstrap interval (95 %) of the mean of `values`, resampling
/// seeds rather than values (a cluster bootstrap; Davison and Hinkley 1997,
/// section 3.8): each resample draws as many seeds as there are, with
/// replacement, and takes every value of each seed drawn. With one value
/// per seed it is the ordinary bootstrap of the values. Empty values give
/// NaNs.
Interval seed_bootstrap_mean_interval(const std::vector<SeededValue>& values, std::uint64_t seed,
                                      int resamples = kBootstrapResamples);

/// The same for mean(b) - mean(a): each resample draws seeds from those of
/// a and b together and takes the values of both groups for each seed
/// drawn, so that the groups stay paired by seed. A resample that leaves a
/// group empty is drawn again. Either group empty gives NaNs.
Interval seed_bootstrap_difference_interval(const std::vector<SeededValue>& a, const std::vector<SeededValue>& b,
                                            std::uint64_t seed, int resamples = kBootstrapResamples);

/// The arithmetic mean (NaN for no values).
double mean(const std::vector<double>& values);

/// The p-quantile (0 <= p <= 1) of `values` by linear interpolation between
/// order statistics (Hyndman and Fan type 7, as numpy's default).
double quantile(std::vector<double> values, double p);

}  // namespace scarab::experiments
