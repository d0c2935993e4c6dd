#pragma once
// The hardware loop's clock: CLOCK_MONOTONIC, absolute deadlines with
// clock_nanosleep (no drift from the loop's own work). The only clock read
// in scarab; everything else runs on simulated time.
#include <string>
#include <vector>

#include "core/clock.hpp"

namespace scarab::hw {

class RealTimeClock {
 public:
  /// Seconds since an arbitrary start (monotonic).
  static double now_s();
  /// Sleeps until now_s() >= deadline_s (returns at once if it has passed).
  static void sleep_until(double deadline_s);
};

/// RealTimeClock as a Clock, for the hardware loop and the bus.
class WallClock final : public Clock {
 public:
  double now_s() override { return RealTimeClock::now_s(); }
  void sleep_until(double deadline_s) override { RealTimeClock::sleep_until(deadline_s); }
};

/// Periods of a periodic loop: the time between the starts of consecutive
/// steps, and the steps whose work ran past the next deadline.
class LoopTiming {
 public:
  explicit LoopTiming(double period_s) : period_s_(period_s) {}
  /// Records one step that started at `start_s` and finished at `end_s`
  /// (no allocation within the steps reserved).
  void record(double start_s, double end_s);
  void reserve(std::size_t steps) { periods_.reserve(steps); }
  long steps() const { return static_cast<long>(starts_); }
  double mean_period_s() const;
  double p99_period_s() const;
  double max_period_s() const;
  long overruns() const { return overruns_; }
  double period_s() const { return period_s_; }
  /// "period mean 16.67 ms, p99 16.9 ms, max 17.2 ms, 0 overruns of 600 steps"
  std::string summary() const;

 private:
  double period_s_;
  std::vector<double> periods_;
  double last_start_s_ = 0.0;
  long starts_ = 0;
  long overruns_ = 0;
};

}  // namespace scarab::hw
