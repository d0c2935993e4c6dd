#include "analysis/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>

namespace scarab::experiments {
namespace {

constexpr double kLowerPercentile = 0.025;  // a two-sided 95 % interval
constexpr double kUpperPercentile = 0.975;

Interval percentile_interval(double estimate, std::vector<double> replicates) {
  return {estimate, quantile(replicates, kLowerPercentile), quantile(replicates, kUpperPercentile)};
}

/// The sum and count of one group's values within one seed.
struct GroupSum {
  double sum = 0.0;
  int count = 0;
};

/// Per seed (in increasing seed order), the sum and count of each group's
/// values.
std::vector<std::vector<GroupSum>> sums_by_seed(const std::vector<const std::vector<SeededValue>*>& groups) {
  std::map<long, std::vector<GroupSum>> by_seed;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const SeededValue& v : *groups[g]) {
      std::vector<GroupSum>& sums = by_seed[v.seed];
      sums.resize(groups.size());
      sums[g].sum += v.value;
      ++sums[g].count;
    }
  }
  std::vector<std::vector<GroupSum>> out;
  for (auto& [seed, sums] : by_seed) out.push_back(std::move(sums));
  return out;
}

/// One resample of the seeds: each group's mean over every value of the
/// seeds drawn (NaN for a group left empty).
std::vector<double> resampled_group_means(const std::vector<std::vector<GroupSum>>& seeds, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::size_t> pick(0, seeds.size() - 1);
  std::vector<GroupSum> total(seeds.front().size());
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const std::vector<GroupSum>& drawn = seeds[pick(rng)];
    for (std::size_t g = 0; g < total.size(); ++g) {
      total[g].sum += drawn[g].sum;
      total[g].count += drawn[g].count;
    }
  }
  std::vector<double> means;
  for (const GroupSum& t : total) means.push_back(t.count > 0 ? t.sum / t.count : kNaN);
  return means;
}

double mean_of(const std::vector<SeededValue>& values) {
  double sum = 0.0;
  for (const SeededValue& v : values) sum += v.value;
  return sum / static_cast<double>(values.size());
}

/// A resample that leaves a group empty is drawn again, at most this many
/// times in a row (then the interval is NaN: too few seeds hold the group).
constexpr int kMaxRedraws = 1000;

/// log C(n, k).
double log_choose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

/// Tables whose probability lies within this relative distance of the
/// observed table's count as equally likely (floating-point ties).
constexpr double kFisherTieTolerance = 1e-7;

}  // namespace

double fisher_exact_p(int ka, int na, int kb, int nb) {
  const int successes = ka + kb, trials = na + nb;
  const double log_total = log_choose(trials, successes);
  const auto log_p = [&](int x) { return log_choose(na, x) + log_choose(nb, successes - x) - log_total; };
  const double observed = log_p(ka);
  double p = 0.0;
  for (int x = std::max(0, successes - nb); x <= std::min(na, successes); ++x) {
    const double lp = log_p(x);
    if (lp <= observed + std::log1p(kFisherTieTolerance)) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

Interval wilson_interval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // Clamp the rounding at k = 0 and k = n, where a bound is exactly 0 or 1.
  return {p, successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

Interval rate_difference_interval(int successes_a, int trials_a, int successes_b, int trials_b, double z) {
  const Interval a = wilson_interval(successes_a, trials_a, z);
  const Interval b = wilson_interval(successes_b, trials_b, z);
  const double d = b.estimate - a.estimate;
  return {d, d - std::hypot(b.estimate - b.lower, a.upper - a.estimate),
          d + std::hypot(b.upper - b.estimate, a.estimate - a.lower)};
}

Interval seed_bootstrap_mean_interval(const std::vector<SeededValue>& values, std::uint64_t seed, int resamples) {
  if (values.empty()) return {kNaN, kNaN, kNaN};
  const auto seeds = sums_by_seed({&values});
  std::mt19937_64 rng(seed);
  std::vector<double> replicates(static_cast<std::size_t>(resamples));
  for (double& r : replicates) r = resampled_group_means(seeds, rng)[0];
  return percentile_interval(mean_of(values), std::move(replicates));
}

Interval seed_bootstrap_difference_interval(const std::vector<SeededValue>& a, const std::vector<SeededValue>& b,
                                            std::uint64_t seed, int resamples) {
  if (a.empty() || b.empty()) return {kNaN, kNaN, kNaN};
  const auto seeds = sums_by_seed({&a, &b});
  std::mt19937_64 rng(seed);
  std::vector<double> replicates(static_cast<std::size_t>(resamples));
  for (double& r : replicates) {
    r = kNaN;
    for (int attempt = 0; attempt < kMaxRedraws && std::isnan(r); ++attempt) {
      const std::vector<double> means = resampled_group_means(seeds, rng);
      r = means[1] - means[0];
    }
    if (std::isnan(r)) return {mean_of(b) - mean_of(a), kNaN, kNaN};
  }
  return percentile_interval(mean_of(b) - mean_of(a), std::move(replicates));
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double h = p * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(h));
  const std::size_t above = std::min(values.size() - 1, below + 1);
  return values[below] + (h - static_cast<double>(below)) * (values[above] - values[below]);
}

}  // namespace scarab::experiments
