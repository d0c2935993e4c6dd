#include "experiments/results.hpp"

#include "experiments/record.hpp"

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
  for (const char* kind : {"q", "target"}) {
    for (Leg leg : kAllLegs) {
      for (Joint j : kAllJoints) {
        std::fprintf(f, ",%s.%s.%s", kind, std::string(name(leg)).c_str(), std::string(name(j)).c_str());
      }
    }
  }
  for (Leg leg : kAllLegs) std::fprintf(f, ",contact.%s", std::string(name(leg)).c_str());
  for (Leg leg : kAllLegs) std::fprintf(f, ",force_n.%s", std::string(name(leg)).c_str());
  for (Leg leg : kAllLegs) std::fprintf(f, ",ball_load_n.%s", std::string(name(leg)).c_str());
  for (Leg leg : kAllLegs) std::fprintf(f, ",ground_load_n.%s", std::string(name(leg)).c_str());
  for (Leg leg : kAllLegs) {
    for (const char* axis : {"x", "y", "z"}) std::fprintf(f, ",foot_%s.%s", axis, std::string(name(leg)).c_str());
  }
  std::fputs(",body_on_ball,m_L,m_R,sf_F,sf_B,roll_inhibition,roll_active,pitch_active", f);
  for (Leg leg : kAllLegs) {
    for (const char* sig : {"cpg0", "cpg1", "P11", "P12"}) std::fprintf(f, ",%s.%s", std::string(name(leg)).c_str(), sig);
  }
  for (Leg leg : kAllLegs) std::fprintf(f, ",swing.%s", std::string(name(leg)).c_str());
  std::fputs(",body_distance_m\n", f);
  for (const TrialSample& s : o.samples) {
    std::fprintf(f, "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%.6f", s.time_s,
                 s.ball.x, s.ball.y, s.ball.z, s.ball_quat[0], s.ball_quat[1], s.ball_quat[2], s.ball_quat[3],
                 s.body.x, s.body.y, s.body.z, s.roll_deg, s.pitch_deg, s.yaw_deg, s.ball_distance_m);
    for (double q : s.joint_angles) std::fprintf(f, ",%.5f", q);
    for (double q : s.targets) std::fprintf(f, ",%.5f", q);
    for (auto c : s.contacts) std::fprintf(f, ",%s", std::string(sim::kFootContactNames[static_cast<int>(c)]).c_str());
    for (double force : s.foot_normal_force_n) std::fprintf(f, ",%.3f", force);
    for (double force : s.ball_load_n) std::fprintf(f, ",%.3f", force);
    for (double force : s.ground_load_n) std::fprintf(f, ",%.3f", force);
    for (const sim::Vec3& p : s.feet) std::fprintf(f, ",%.5f,%.5f,%.5f", p.x, p.y, p.z);
    std::fprintf(f, ",%d,%.4f,%.4f,%.4f,%.4f,%d,%d,%d", s.body_on_ball ? 1 : 0, s.m_left, s.m_right,
                 s.sf_front, s.sf_back, s.roll_inhibition ? 1 : 0, s.roll_active ? 1 : 0,
                 s.pitch_active ? 1 : 0);
    for (const auto& leg : s.neural) {
      for (double v : leg) std::fprintf(f, ",%.5f", v);
    }
    for (bool swing : s.commanded_swing) std::fprintf(f, ",%d", swing ? 1 : 0);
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
    s << "condition: ball " << c.ball << ", terrain " << c.terrain << ", legs " << c.legs << ", controller "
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
  s << "gait:      tripod " << 100.0 * r.support.tripod << " %, atypical tripod "
    << 100.0 * r.support.atypical_tripod << " %, other " << 100.0 * r.support.other << " %\n";
  s.precision(2);
  s << "energy:    cost of transport " << r.cost_of_transport << "\n";
  s.precision(1);
  s << "ROC:       roll control active " << 100.0 * r.roll_activation << " % of steps, pitch "
    << 100.0 * r.pitch_activation << " %; theta_r = " << r.pitch_reference_deg << " deg\n";
  if (r.imu_hold_steps > 0) s << "IMU:       the gait held for a silent IMU " << r.imu_hold_steps << " control steps\n";
  if (!walking) {  // strokes against the ball's surface
    s << "feet:      stance stroke / slip, cm/s:";
    for (Leg leg : kAllLegs) {
      s << " " << name(leg) << " " << 100.0 * r.stance_speed_mps[index(leg)] << "/" << 100.0 * r.slip_speed_mps[index(leg)];
    }
    s << "\n";
  }
  s << "loads:     on own support in commanded swing / stance, N:";
  for (Leg leg : kAllLegs) {
    s << " " << name(leg) << " " << r.loads.support_load_in_swing_n[index(leg)] << "/"
      << r.loads.support_load_in_stance_n[index(leg)];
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
