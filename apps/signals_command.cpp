// `scarab signals`: the controller alone on a synthetic IMU, one CSV row per
// control step (joint targets and every internal signal), so that traces
// like the paper's Fig. 5C can be drawn without a simulator.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "config/controller_yaml.hpp"
#include "config/robot_yaml.hpp"
#include "core/controller.hpp"
#include "core/gait.hpp"
#include "core/units.hpp"

namespace scarab::app {
namespace {

struct SignalsOptions {
  long steps = 600;
  std::string out;
  std::string controller_config;
  std::string robot_file;
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  std::string profile = "constant";
  double profile_period_s = 4.0;
};

/// The synthetic IMU: the given angles, shaped by the profile over time t (s).
Observation synthetic_imu(const SignalsOptions& o, double t, double duration) {
  double shape = 1.0;
  if (o.profile == "ramp") {
    shape = duration > 0.0 ? t / duration : 1.0;
  } else if (o.profile == "sine") {
    shape = std::sin(2.0 * kPi * t / o.profile_period_s);
  } else if (o.profile == "step") {
    shape = t >= 0.5 * duration ? 1.0 : 0.0;
  }
  return {o.roll_deg * shape, o.pitch_deg * shape};
}

/// The leg whose CPG times a phase group: its first front leg, else its
/// first leg (ALPHA: R1 for the first tripod, L1 for the second).
std::size_t timing_leg(const LegLayout& legs, int group) {
  std::size_t first = legs.count;
  for (std::size_t l = 0; l < legs.count; ++l) {
    if (legs.phase_group[l] != group) continue;
    if (legs.role[l] == LegGroup::Front) return l;
    if (first == legs.count) first = l;
  }
  return first;
}

/// What a user wants to know of a signals run: gait period, the phase
/// between the first two phase groups (the tripods), duty factors, BC
/// excursions and how often ROC acted. The first two periods are start-up
/// and not counted.
class GaitSummary {
 public:
  GaitSummary(const ControllerParams& p, const LegLayout& legs)
      : legs_(legs),
        gait_(legs),
        lead_(timing_leg(legs, 0)),
        lag_(legs.phase_group_count() > 1 ? timing_leg(legs, 1) : timing_leg(legs, 0)),
        skip_(p.tripod_delay_steps + 2 * static_cast<long>(cpg_period_steps(p.cpg))) {
    bc_min_.fill(std::numeric_limits<double>::infinity());
    bc_max_.fill(-std::numeric_limits<double>::infinity());
  }

  void add(const BallRollingController& c) {
    const long k = c.step_count() - 1;
    const auto& s = c.state();
    if (k < skip_) {
      prev_lead_ = s.cpg[lead_].output[0];
      prev_lag_ = s.cpg[lag_].output[0];
      return;
    }
    StanceFlags stance{};
    for (std::size_t l = 0; l < legs_.count; ++l) {
      stance[l] = c.signal_by_index(leg_signal_index(l, kSwingLegSignal)) == 0.0;
      const double bc = c.targets()[joint_index(l, Joint::BC)];
      bc_min_[l] = std::min(bc_min_[l], bc);
      bc_max_[l] = std::max(bc_max_[l], bc);
    }
    const double lead = s.cpg[lead_].output[0];
    const double lag = s.cpg[lag_].output[0];
    if (prev_lead_ < 0.0 && lead >= 0.0) {
      if (last_lead_cross_ >= 0) {
        period_sum_ += static_cast<double>(k - last_lead_cross_);
        ++periods_;
      }
      last_lead_cross_ = k;
    }
    if (prev_lag_ < 0.0 && lag >= 0.0 && last_lead_cross_ >= 0) {
      lag_sum_ += static_cast<double>(k - last_lead_cross_);
      ++lags_;
    }
    prev_lead_ = lead;
    prev_lag_ = lag;
    gait_.add(stance, c.signal_by_index(kRollActiveSignal) > 0.0,
              c.signal_by_index(kPitchActiveSignal) > 0.0);
  }

  void print(const ControllerParams& p) const {
    if (gait_.steps() == 0 || periods_ == 0) {
      std::printf("too few steps for a gait summary (need more than %ld)\n", skip_);
      return;
    }
    const double period = period_sum_ / periods_;
    const double phase = lags_ > 0 ? 2.0 * kPi * (lag_sum_ / lags_) / period : 0.0;
    std::printf("controller %s: CPG period %.1f steps (%.2f s), tripod phase %s-%s %.2f rad (pi = 3.14)\n",
                std::string(kControllerVariantNames[static_cast<std::size_t>(p.variant)]).c_str(), period,
                period / p.control_rate_hz, legs_.name[lag_].c_str(), legs_.name[lead_].c_str(), phase);
    std::printf("leg  duty  BC range (deg)   (duty: commanded stance, i.e. not swing)\n");
    for (std::size_t l = 0; l < legs_.count; ++l) {
      std::printf("%s   %.2f  %6.1f .. %5.1f\n", legs_.name[l].c_str(), gait_.duty_factor(l), rad_to_deg(bc_min_[l]),
                  rad_to_deg(bc_max_[l]));
    }
    std::printf("support: tripod %.0f %%, atypical tripod %.0f %%, other %.0f %%\n",
                100.0 * gait_.share(SupportPattern::Tripod),
                100.0 * gait_.share(SupportPattern::AtypicalTripod), 100.0 * gait_.share(SupportPattern::Other));
    std::printf("ROC active: roll %.0f %% of steps, pitch %.0f %%\n", 100.0 * gait_.roll_activity(),
                100.0 * gait_.pitch_activity());
  }

 private:
  LegLayout legs_;
  GaitCounter gait_;
  std::size_t lead_, lag_;  // the legs that time the first and the second phase group
  PerLeg<double> bc_min_{}, bc_max_{};
  long skip_ = 0, last_lead_cross_ = -1, periods_ = 0, lags_ = 0;
  double prev_lead_ = 0.0, prev_lag_ = 0.0, period_sum_ = 0.0, lag_sum_ = 0.0;
};

int run_signals(const SignalsOptions& o) {
  ControllerParams params;
  if (!o.controller_config.empty()) params = config::load_controller_params(o.controller_config);
  const RobotDescription robot = o.robot_file.empty() ? alpha_robot_description() : config::load_robot_file(o.robot_file);
  const LegLayout legs = leg_layout(robot);
  BallRollingController controller(params, legs);

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(o.out.c_str(), "w"), &std::fclose);
  if (!file) throw UsageError(o.out + ": cannot open for writing");
  std::FILE* f = file.get();

  std::fputs("step,time_s,roll_deg,pitch_deg", f);
  for (std::size_t l = 0; l < legs.count; ++l) {
    for (Joint joint : kAllJoints) std::fprintf(f, ",%s.%s", legs.name[l].c_str(), std::string(name(joint)).c_str());
  }
  for (const std::string& n : controller.signal_names()) std::fprintf(f, ",%s", n.c_str());
  std::fputc('\n', f);

  const double dt = 1.0 / params.control_rate_hz;
  const double duration = static_cast<double>(o.steps) * dt;
  GaitSummary summary(params, legs);
  for (long k = 0; k < o.steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Observation imu = synthetic_imu(o, t, duration);
    const JointArray& q = controller.step(imu);
    summary.add(controller);
    std::fprintf(f, "%ld,%.6f,%.9g,%.9g", k, t, imu.roll_deg, imu.pitch_deg);
    for (std::size_t j = 0; j < legs.joint_count(); ++j) std::fprintf(f, ",%.9g", q[j]);
    for (double v : controller.signals()) std::fprintf(f, ",%.9g", v);
    std::fputc('\n', f);
  }
  if (std::fflush(f) != 0 || std::ferror(f)) throw UsageError(o.out + ": write failed");
  std::printf("wrote %ld steps (%.2f s at %.0f Hz) of %zu joint targets and %zu signals to %s\n", o.steps, duration,
              params.control_rate_hz, legs.joint_count(), controller.signals().size(), o.out.c_str());
  summary.print(params);
  return 0;
}

}  // namespace

Command add_signals_command(CLI::App& app) {
  auto options = std::make_shared<SignalsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "signals", "Run the controller alone on a synthetic IMU and write its signals as CSV");
  cmd->add_option("--steps", options->steps, "Control steps to run (at the control rate)")
      ->check(CLI::Range(1L, 10000000L));
  cmd->add_option("--out", options->out, "CSV file to write")->required();
  cmd->add_option("--controller-config", options->controller_config,
                  "Controller YAML (top level 'controller:'); defaults otherwise")
      ->check(CLI::ExistingFile);
  cmd->add_option("--robot", options->robot_file, "Robot file (its legs and joint limits); ALPHA otherwise")
      ->check(CLI::ExistingFile);
  cmd->add_option("--roll", options->roll_deg, "IMU roll, degrees (right side down > 0)")
      ->check(finite_range(-180.0, 180.0));
  cmd->add_option("--pitch", options->pitch_deg, "IMU pitch, degrees (head up > 0)")
      ->check(finite_range(-180.0, 180.0));
  cmd->add_option("--profile", options->profile,
                  "How the angles vary: constant, ramp (0 to the value), step (at half time), "
                  "sine (amplitude = value)")
      ->check(CLI::IsMember({"constant", "ramp", "step", "sine"}));
  cmd->add_option("--profile-period-s", options->profile_period_s, "Period of the sine profile, s")
      ->check(finite_range(0.01, 1e6));
  return {cmd, [options] { return run_signals(*options); }};
}

}  // namespace scarab::app
