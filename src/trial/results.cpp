#include "trial/results.hpp"

#include "trial/record.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <iomanip>
#include <sstream>
#include <stdexcept>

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

void write_json_file(const std::string& path, const nlohmann::json& j) {
  {
    std::ofstream out(path + ".tmp");
    out << j.dump(2) << "\n";
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write");
  }
  std::error_code ec;
  std::filesystem::rename(path + ".tmp", path, ec);
  if (ec) throw std::runtime_error(path + ": cannot write: " + ec.message());
}

nlohmann::json result_to_json(const TrialOutcome& o) { return record_to_json(make_record(o, 0.0)); }

void write_timeseries_csv(const std::string& path, const TrialOutcome& o) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot open for writing");
  std::FILE* f = file.get();
  std::fputs("time_s,ball_x,ball_y,ball_z,ball_qw,ball_qx,ball_qy,ball_qz,body_x,body_y,body_z,roll_deg,"
             "pitch_deg,yaw_deg,ball_distance_m", f);
  // Per-leg columns follow the robot file's legs, in its order.
  const std::vector<LegSpec>& legs = o.resolved.robot.legs;
  const std::size_t n = std::min(legs.size(), kMaxLegs);
  const auto per_leg = [&](const char* prefix) {
    for (std::size_t l = 0; l < n; ++l) std::fprintf(f, ",%s.%s", prefix, legs[l].name.c_str());
  };
  for (const char* kind : {"q", "target"}) {
    for (std::size_t l = 0; l < n; ++l) {
      for (Joint j : kAllJoints) std::fprintf(f, ",%s.%s.%s", kind, legs[l].name.c_str(), std::string(name(j)).c_str());
    }
  }
  per_leg("contact");
  per_leg("force_n");
  per_leg("ball_load_n");
  per_leg("ground_load_n");
  for (std::size_t l = 0; l < n; ++l) {
    for (const char* axis : {"x", "y", "z"}) std::fprintf(f, ",foot_%s.%s", axis, legs[l].name.c_str());
  }
  std::fputs(",body_on_ball,m_L,m_R,sf_F,sf_B,roll_inhibition,roll_active,pitch_active", f);
  for (std::size_t l = 0; l < n; ++l) {
    for (const char* sig : {"cpg0", "cpg1", "P11", "P12"}) std::fprintf(f, ",%s.%s", legs[l].name.c_str(), sig);
  }
  per_leg("swing");
  std::fputs(",body_distance_m\n", f);
  for (const TrialSample& s : o.samples) {
    std::fprintf(f, "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%.6f", s.time_s,
                 s.ball.x, s.ball.y, s.ball.z, s.ball_quat[0], s.ball_quat[1], s.ball_quat[2], s.ball_quat[3],
                 s.body.x, s.body.y, s.body.z, s.roll_deg, s.pitch_deg, s.yaw_deg, s.ball_distance_m);
    for (std::size_t k = 0; k < n * kJointsPerLeg; ++k) std::fprintf(f, ",%.5f", s.joint_angles[k]);
    for (std::size_t k = 0; k < n * kJointsPerLeg; ++k) std::fprintf(f, ",%.5f", s.targets[k]);
    for (std::size_t l = 0; l < n; ++l) {
      std::fprintf(f, ",%s", std::string(sim::kFootContactNames[static_cast<int>(s.contacts[l])]).c_str());
    }
    for (std::size_t l = 0; l < n; ++l) std::fprintf(f, ",%.3f", s.foot_normal_force_n[l]);
    for (std::size_t l = 0; l < n; ++l) std::fprintf(f, ",%.3f", s.ball_load_n[l]);
    for (std::size_t l = 0; l < n; ++l) std::fprintf(f, ",%.3f", s.ground_load_n[l]);
    for (std::size_t l = 0; l < n; ++l) std::fprintf(f, ",%.5f,%.5f,%.5f", s.feet[l].x, s.feet[l].y, s.feet[l].z);
    std::fprintf(f, ",%d,%.4f,%.4f,%.4f,%.4f,%d,%d,%d", s.body_on_ball ? 1 : 0, s.m_left, s.m_right,
                 s.sf_front, s.sf_back, s.roll_inhibition ? 1 : 0, s.roll_active ? 1 : 0,
                 s.pitch_active ? 1 : 0);
    for (std::size_t l = 0; l < n; ++l) {
      for (double v : s.neural[l]) std::fprintf(f, ",%.5f", v);
    }
    for (std::size_t l = 0; l < n; ++l) std::fprintf(f, ",%d", s.commanded_swing[l] ? 1 : 0);
    std::fprintf(f, ",%.6f\n", s.body_distance_m);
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

std::string trial_summary(const TrialOutcome& o) {
  const TrialResult& r = o.result;
  const TrialCondition c = make_record(o, 0.0).condition;
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  const bool walking = o.resolved.task == TaskKind::Walking;
  if (walking) {
    s << "task:      walking, terrain " << c.terrain << ", legs " << c.legs << ", controller " << c.controller
      << ", seed " << o.resolved.seed << "\n";
  } else {
    s << "condition: " << c.object << " " << c.ball << ", terrain " << c.terrain << ", legs " << c.legs << ", controller "
      << c.controller << ", seed " << o.resolved.seed << "\n";
  }
  s << "result:    " << (r.success ? "SUCCESS" : "FAILED (" + name_of(r.failure) + ")");
  if (!r.failure_detail.empty()) s << " " << r.failure_detail;
  s << " after " << r.duration_s << " s\n";
  s << (walking ? "body:      walked " : "ball:      rolled ") << (walking ? r.body_distance_m : r.ball_distance_m)
    << " m at " << 100.0 * r.mean_speed_mps << " cm/s ("
    << r.mean_speed_mps / r.leg_length_m << " leg lengths/s), Froude " << std::setprecision(4) << r.froude
    << std::setprecision(2) << "\n";
  s.precision(1);
  // One phase group standing: a tripod on ALPHA, a diagonal pair on a quadruped.
  s << "gait:      one phase group standing (tripod) " << 100.0 * r.support.tripod << " %, atypical tripod "
    << 100.0 * r.support.atypical_tripod << " %, other " << 100.0 * r.support.other << " %\n";
  s.precision(2);
  s << "energy:    cost of transport " << r.cost_of_transport << "\n";
  s.precision(1);
  s << "ROC:       roll control active " << 100.0 * r.roll_activation << " % of steps, pitch "
    << 100.0 * r.pitch_activation << " %; theta_r = " << r.pitch_reference_deg << " deg\n";
  if (r.imu_hold_steps > 0) s << "IMU:       the gait held for a silent IMU " << r.imu_hold_steps << " control steps\n";
  if (o.resolved.world.object == sim::ObjectKind::Ball) {  // strokes against the ball's surface
    s << "feet:      stance stroke / slip, cm/s:";
    for (std::size_t l = 0; l < r.legs.size(); ++l) {
      s << " " << r.legs[l].name << " " << 100.0 * r.stance_speed_mps[l] << "/" << 100.0 * r.slip_speed_mps[l];
    }
    s << "\n";
  }
  s << "loads:     on own support in commanded swing / stance, N:";
  for (std::size_t l = 0; l < r.legs.size(); ++l) {
    s << " " << r.legs[l].name << " " << r.loads.support_load_in_swing_n[l] << "/" << r.loads.support_load_in_stance_n[l];
  }
  s << "\n";
  if (r.wall) {
    const WallResult& w = *r.wall;
    s << "wall:      final yaw to the wall " << w.final_yaw_to_wall_deg << " deg; ";
    if (!w.contact_time_s) {
      s << "the ball never met the wall\n";
    } else {
      s << "the ball met it at " << *w.contact_time_s << " s; "
        << (w.parallel ? "parallel (heading averaged over " : "not parallel (heading averaged over ") << w.window_s
        << " s within " << w.tolerance_deg << " deg)";
      if (w.last_window_mean_deg) {
        s << ", last window " << *w.last_window_mean_deg << " +- " << *w.last_window_spread_deg << " deg";
      }
      s << "; the old rule (" << w.hold_s << " s within the tolerance): "
        << (w.parallel_by_hold ? "parallel" : "not parallel") << "\n";
    }
  }
  if (!r.success && walking) {
    const FailureSignals& f = r.failure_signals;
    s << "signals:   roll " << f.end_roll_deg << " deg (max " << f.max_abs_roll_deg << "), pitch " << f.pitch_change_deg
      << " deg from the standing pitch" << (f.body_on_ground ? ", body on the ground" : "") << "\n";
  } else if (!r.success) {
    const FailureSignals& f = r.failure_signals;
    s << "signals:   ball ahead " << f.ball_ahead_m << " m, aside " << f.ball_aside_m << " m; roll " << f.end_roll_deg
      << " deg (max " << f.max_abs_roll_deg << "), pitch " << f.pitch_change_deg << " deg from theta_r; "
      << f.time_off_ball_s << " s off the ball" << (f.body_on_ground ? ", body on the ground" : "") << "\n";
  }
  return s.str();
}

}  // namespace scarab::experiments
