#include "trial/results.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "trial/record.hpp"

namespace scarab::experiments {
namespace {

std::string name_of(Failure f) { return std::string(kFailureNames[static_cast<std::size_t>(f)]); }

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary);
    out << text;
    out.close();
    if (!out) {
      std::filesystem::remove(temporary);
      throw std::runtime_error(path + ": cannot write");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary);
    throw std::runtime_error(path + ": cannot write: " + ec.message());
  }
}

void write_json_file(const std::string& path, const nlohmann::json& j) { write_file_atomically(path, j.dump(2) + "\n"); }

nlohmann::json result_to_json(const TrialOutcome& o) { return record_to_json(make_record(o, 0.0)); }

namespace {

/// The one list of the time series' columns, in their order: `emit(name,
/// format, value, kind)` for each, `name` a callable giving the column's
/// name (called only for the header), `value` the sample's (s may be null
/// for the header). The CSV writer and timeseries_table() both walk it.
template <class Emit>
void visit_timeseries(const std::vector<LegSpec>& legs, const TrialSample* s, Emit&& emit) {
  const std::size_t n = std::min(legs.size(), kMaxLegs);
  static const TrialSample kHeaderOnly{};  // the header's pass reads no sample
  const TrialSample& x = s ? *s : kHeaderOnly;
  using Kind = TimeSeriesKind;
  const auto plain = [&](const char* name, const char* format, double v, Kind kind = Kind::Number) {
    emit([name] { return std::string(name); }, format, v, kind);
  };
  const auto per_leg = [&](const char* prefix, const char* format, auto&& value, Kind kind = Kind::Number) {
    for (std::size_t l = 0; l < n; ++l) {
      emit([&, l] { return std::string(prefix) + "." + legs[l].name; }, format, value(l), kind);
    }
  };
  plain("time_s", "%.4f", x.time_s);
  plain("ball_x", "%.6f", x.ball.x);
  plain("ball_y", "%.6f", x.ball.y);
  plain("ball_z", "%.6f", x.ball.z);
  const std::array<const char*, 4> quat = {"ball_qw", "ball_qx", "ball_qy", "ball_qz"};
  for (std::size_t k = 0; k < 4; ++k) plain(quat[k], "%.6f", x.ball_quat[k]);
  plain("body_x", "%.6f", x.body.x);
  plain("body_y", "%.6f", x.body.y);
  plain("body_z", "%.6f", x.body.z);
  plain("roll_deg", "%.4f", x.roll_deg);
  plain("pitch_deg", "%.4f", x.pitch_deg);
  plain("yaw_deg", "%.4f", x.yaw_deg);
  plain("ball_distance_m", "%.6f", x.ball_distance_m);
  for (const char* kind : {"q", "target"}) {
    const JointArray& v = std::string_view(kind) == "q" ? x.joint_angles : x.targets;
    for (std::size_t l = 0; l < n; ++l) {
      for (Joint j : kAllJoints) {
        emit([&, kind, l, j] { return std::string(kind) + "." + legs[l].name + "." + std::string(name(j)); }, "%.5f",
             v[joint_index(l, j)], Kind::Number);
      }
    }
  }
  per_leg("contact", "", [&](std::size_t l) { return static_cast<double>(x.contacts[l]); }, Kind::Contact);
  per_leg("force_n", "%.3f", [&](std::size_t l) { return x.foot_normal_force_n[l]; });
  per_leg("ball_load_n", "%.3f", [&](std::size_t l) { return x.ball_load_n[l]; });
  per_leg("ground_load_n", "%.3f", [&](std::size_t l) { return x.ground_load_n[l]; });
  for (std::size_t l = 0; l < n; ++l) {
    const std::array<double, 3> p = {x.feet[l].x, x.feet[l].y, x.feet[l].z};
    const std::array<const char*, 3> axes = {"foot_x.", "foot_y.", "foot_z."};
    for (std::size_t a = 0; a < 3; ++a) {
      emit([&, l, a] { return std::string(axes[a]) + legs[l].name; }, "%.5f", p[a], Kind::Number);
    }
  }
  plain("body_on_ball", "%.0f", x.body_on_ball ? 1.0 : 0.0, Kind::Flag);
  plain("m_L", "%.4f", x.m_left);
  plain("m_R", "%.4f", x.m_right);
  plain("sf_F", "%.4f", x.sf_front);
  plain("sf_B", "%.4f", x.sf_back);
  plain("roll_inhibition", "%.0f", x.roll_inhibition ? 1.0 : 0.0, Kind::Flag);
  plain("roll_active", "%.0f", x.roll_active ? 1.0 : 0.0, Kind::Flag);
  plain("pitch_active", "%.0f", x.pitch_active ? 1.0 : 0.0, Kind::Flag);
  const std::array<const char*, 4> neural = {"cpg0", "cpg1", "P11", "P12"};
  for (std::size_t l = 0; l < n; ++l) {
    for (std::size_t k = 0; k < 4; ++k) {
      emit([&, l, k] { return legs[l].name + "." + neural[k]; }, "%.5f", x.neural[l][k], Kind::Number);
    }
  }
  per_leg("swing", "%.0f", [&](std::size_t l) { return x.commanded_swing[l] ? 1.0 : 0.0; }, Kind::Flag);
  plain("body_distance_m", "%.6f", x.body_distance_m);
}

}  // namespace

TimeSeriesTable timeseries_table(const TrialOutcome& o) {
  TimeSeriesTable t;
  const std::vector<LegSpec>& legs = o.resolved.robot.legs;
  visit_timeseries(legs, nullptr, [&](auto&& name, const char*, double, TimeSeriesKind kind) {
    t.columns.push_back(name());
    t.kinds.push_back(kind);
  });
  t.values.reserve(t.columns.size() * o.samples.size());
  for (const TrialSample& s : o.samples) {
    visit_timeseries(legs, &s, [&](auto&&, const char*, double v, TimeSeriesKind) { t.values.push_back(v); });
  }
  return t;
}

void write_timeseries_csv(const std::string& path, const TrialOutcome& o) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot open for writing");
  std::FILE* f = file.get();
  const std::vector<LegSpec>& legs = o.resolved.robot.legs;
  bool first = true;
  visit_timeseries(legs, nullptr, [&](auto&& name, const char*, double, TimeSeriesKind) {
    std::fprintf(f, "%s%s", first ? "" : ",", name().c_str());
    first = false;
  });
  std::fputc('\n', f);
  for (const TrialSample& s : o.samples) {
    first = true;
    visit_timeseries(legs, &s, [&](auto&&, const char* format, double v, TimeSeriesKind kind) {
      if (!first) std::fputc(',', f);
      first = false;
      if (kind == TimeSeriesKind::Contact) {
        std::fputs(std::string(sim::kFootContactNames[static_cast<std::size_t>(v)]).c_str(), f);
      } else {
        std::fprintf(f, format, v);
      }
    });
    std::fputc('\n', f);
  }
  if (std::fflush(f) != 0 || std::ferror(f)) throw std::runtime_error(path + ": write failed");
}

void write_trial_outputs(const std::string& dir, const TrialOutcome& o, double wall_time_s) {
  write_trial_outputs(dir, o, wall_time_s, nlohmann::json::object());
}

void write_trial_outputs(const std::string& dir, const TrialOutcome& o, double wall_time_s,
                         const nlohmann::json& extra) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the output directory: " + ec.message());
  nlohmann::json j = record_to_json(make_record(o, wall_time_s));
  for (const auto& [key, value] : extra.items()) j[key] = value;
  write_text(dir + "/result.json", j.dump(2) + "\n");
  write_text(dir + "/config.yaml", scenario_to_yaml(o.resolved));
  write_timeseries_csv(dir + "/timeseries.csv", o);
}

namespace {

/// The summary's labels ("result:    ") fill this many characters.
constexpr std::size_t kSummaryLabelWidth = 11;

/// "word:" padded to the labels' column (one space at least).
std::string label(std::string_view word) {
  std::string text = std::string(word) + ":";
  text.append(text.size() < kSummaryLabelWidth ? kSummaryLabelWidth - text.size() : 1, ' ');
  return text;
}

/// The condition, the outcome and the distance.
void summary_outcome(std::ostream& s, const TrialOutcome& o, const TrialCondition& c, bool walking) {
  const TrialResult& r = o.result;
  if (walking) {
    s << label("task") << "walking, terrain " << c.terrain << ", legs " << c.legs << ", controller " << c.controller
      << ", seed " << o.resolved.seed << "\n";
  } else {
    s << label("condition") << c.object << " " << c.ball << ", terrain " << c.terrain << ", legs " << c.legs
      << ", controller " << c.controller << ", seed " << o.resolved.seed << "\n";
  }
  s << label("result") << (r.success ? "SUCCESS" : "FAILED (" + name_of(r.failure) + ")");
  if (!r.failure_detail.empty()) s << " " << r.failure_detail;
  s << " after " << r.duration_s << " s\n";
  // The object by its name (a ball or a cylinder).
  s << (walking ? label("body") + "walked " : label(c.object) + "rolled ")
    << (walking ? r.body_distance_m : r.ball_distance_m) << " m at " << 100.0 * r.mean_speed_mps << " cm/s ("
    << r.mean_speed_leg_lengths_per_s << " leg lengths/s), Froude " << std::setprecision(4) << r.froude
    << std::setprecision(2) << "\n";
}

/// The gait, its energy, ROC, the IMU's holds, the feet's strokes and loads.
void summary_gait(std::ostream& s, const TrialOutcome& o) {
  const TrialResult& r = o.result;
  s.precision(1);
  // One phase group standing: a tripod on ALPHA, a diagonal pair on a quadruped.
  s << label("gait") << "one phase group standing (tripod) " << 100.0 * r.support.tripod << " %, atypical tripod "
    << 100.0 * r.support.atypical_tripod << " %, other " << 100.0 * r.support.other << " %\n";
  s.precision(2);
  s << label("energy") << "cost of transport " << r.cost_of_transport << "\n";
  s.precision(1);
  s << label("ROC") << "roll control active " << 100.0 * r.roll_activation << " % of steps, pitch "
    << 100.0 * r.pitch_activation << " %; theta_r = " << r.pitch_reference_deg << " deg\n";
  if (r.imu_hold_steps > 0) s << label("IMU") << "the gait held for a silent IMU " << r.imu_hold_steps << " control steps\n";
  if (o.resolved.world.object == sim::ObjectKind::Ball) {  // strokes against the ball's surface
    s << label("feet") << "stance stroke / slip, cm/s:";
    for (std::size_t l = 0; l < r.legs.size(); ++l) {
      s << " " << r.legs[l].name << " " << 100.0 * r.stance_speed_mps[l] << "/" << 100.0 * r.slip_speed_mps[l];
    }
    s << "\n";
  }
  s << label("loads") << "on own support in commanded swing / stance, N:";
  for (std::size_t l = 0; l < r.legs.size(); ++l) {
    s << " " << r.legs[l].name << " " << r.loads.support_load_in_swing_n[l] << "/" << r.loads.support_load_in_stance_n[l];
  }
  s << "\n";
}

void summary_wall(std::ostream& s, const WallResult& w) {
  s << label("wall") << "final yaw to the wall " << w.final_yaw_to_wall_deg << " deg; ";
  if (!w.contact_time_s) {
    s << "the ball never met the wall\n";
    return;
  }
  s << "the ball met it at " << *w.contact_time_s << " s; "
    << (w.parallel ? "parallel (heading averaged over " : "not parallel (heading averaged over ") << w.window_s
    << " s within " << w.tolerance_deg << " deg)";
  if (w.last_window_mean_deg) {
    s << ", last window " << *w.last_window_mean_deg << " +- " << *w.last_window_spread_deg << " deg";
  }
  s << "; the old rule (" << w.hold_s << " s within the tolerance): "
    << (w.parallel_by_hold ? "parallel" : "not parallel") << "\n";
}

/// What a failed trial ended on.
void summary_signals(std::ostream& s, const FailureSignals& f, bool walking) {
  if (walking) {
    s << label("signals") << "roll " << f.end_roll_deg << " deg (max " << f.max_abs_roll_deg << "), pitch "
      << f.pitch_change_deg << " deg from the standing pitch" << (f.body_on_ground ? ", body on the ground" : "")
      << "\n";
    return;
  }
  s << label("signals") << "ball ahead " << f.ball_ahead_m << " m, aside " << f.ball_aside_m << " m; roll "
    << f.end_roll_deg << " deg (max " << f.max_abs_roll_deg << "), pitch " << f.pitch_change_deg
    << " deg from theta_r; " << f.time_off_ball_s << " s off the ball; last window: on the ground "
    << share_percent(f.ball_legs_on_ground_share) << " %, on the ball " << share_percent(f.ball_legs_on_ball_share)
    << " %" << (f.body_on_ground ? ", body on the ground" : "") << "\n";
}

}  // namespace

std::string trial_summary(const TrialOutcome& o) {
  const TrialResult& r = o.result;
  const TrialCondition c = make_record(o, 0.0).condition;
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  const bool walking = o.resolved.task == TaskKind::Walking;
  summary_outcome(s, o, c, walking);
  summary_gait(s, o);
  if (r.wall) summary_wall(s, *r.wall);
  if (!r.success) summary_signals(s, r.failure_signals, walking);
  return s.str();
}

}  // namespace scarab::experiments
