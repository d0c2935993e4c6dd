// `scarab stroke`: the kinematic stance stroke of each leg (experiments/
// stroke.hpp) for a scenario: the geometry and the motor pattern together,
// without the dynamics.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <tuple>

#include "apps/commands.hpp"
#include "apps/scenario_options.hpp"
#include "trial/stroke.hpp"

namespace scarab::app {
namespace {

constexpr double kCmPerM = 100.0;

void print_strokes(const experiments::StrokeReport& report) {
  const experiments::StrokeTable& rows = report.strokes;
  const experiments::SettledPosture& p = report.posture;
  std::printf(
      "settled posture: pitch %.1f deg, body %s the ball, %.0f %% of the weight on the front feet, ball "
      "%.1f cm from where it rested\n",
      p.pitch_deg, p.body_on_ball ? "on" : "off", 100.0 * p.front_load_share, kCmPerM * p.ball_drift_m);
  std::printf(
      "statics: centre of mass %.1f cm and front feet %.1f cm from the ball's ground contact, so the front "
      "feet carry %.0f %% wherever the other feet touch the ball\n",
      kCmPerM * p.statics.com_m, kCmPerM * p.statics.front_feet_m, 100.0 * p.statics.front_share);
  std::printf("kinematic stance stroke per CPG period, torso held in the settled posture\n");
  std::printf("(> 0 rolls the ball the right way; front: horizontal, away from the ball;\n");
  std::printf(" middle/hind: with the ball's surface as it rolls away; cm, and cm/s = cm / period)\n");
  std::printf("leg   all joints        BC alone   CF alone   FT alone   into/out   swing clearance   settled on, N\n");
  for (std::size_t l = 0; l < report.legs.size(); ++l) {
    std::printf("%s  %6.1f (%6.1f cm/s)  %8.1f   %8.1f   %8.1f   %8.1f   %15.1f   %6s %5.1f\n",
                report.legs[l].name.c_str(), kCmPerM * rows[0][l].along_m, kCmPerM * rows[0][l].speed_mps,
                kCmPerM * rows[1][l].along_m, kCmPerM * rows[2][l].along_m, kCmPerM * rows[3][l].along_m,
                kCmPerM * rows[0][l].normal_m, kCmPerM * rows[0][l].clearance_m,
                std::string(sim::kFootContactNames[static_cast<std::size_t>(p.feet.contact[l])]).c_str(),
                p.feet.normal_force_n[l]);
  }
}

/// {"all": {"L1": {"along_m", "normal_m", "speed_mps", "clearance_m"}, ...}, "BC", "CF", "FT": the same,
/// "posture": {"contact", "normal_force_n": per leg, "body_on_ball", "pitch_deg", "front_load_share", "ball_drift_m",
/// "statics": {"com_from_ball_contact_m", "front_feet_from_ball_contact_m", "front_share"}}}
void write_stroke_json(const experiments::StrokeReport& report, const std::string& path) {
  const experiments::StrokeTable& rows = report.strokes;
  static constexpr std::array<const char*, std::tuple_size_v<experiments::StrokeTable>> kRowNames = {
      "all", "BC", "CF", "FT"};
  nlohmann::json j;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t l = 0; l < report.legs.size(); ++l) {
      const experiments::StanceStroke& s = rows[r][l];
      j[kRowNames[r]][report.legs[l].name] = {{"along_m", s.along_m},
                                                  {"normal_m", s.normal_m},
                                                  {"speed_mps", s.speed_mps},
                                                  {"clearance_m", s.clearance_m}};
    }
  }
  const experiments::SettledPosture& p = report.posture;
  for (std::size_t l = 0; l < report.legs.size(); ++l) {
    const std::string& leg = report.legs[l].name;
    j["posture"]["contact"][leg] = std::string(sim::kFootContactNames[static_cast<std::size_t>(p.feet.contact[l])]);
    j["posture"]["normal_force_n"][leg] = p.feet.normal_force_n[l];
  }
  j["posture"]["body_on_ball"] = p.body_on_ball;
  j["posture"]["pitch_deg"] = p.pitch_deg;
  j["posture"]["front_load_share"] = p.front_load_share;
  j["posture"]["ball_drift_m"] = p.ball_drift_m;
  j["posture"]["statics"] = {{"com_from_ball_contact_m", p.statics.com_m},
                             {"front_feet_from_ball_contact_m", p.statics.front_feet_m},
                             {"front_share", p.statics.front_share}};
  std::ofstream out(path);
  if (!(out << j.dump(2) << "\n")) throw UsageError(path + ": cannot write");
}

struct StrokeOptions {
  ScenarioOptions scenario;
  std::string json;
};

}  // namespace

Command add_stroke_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("stroke", "Each leg's kinematic stance stroke in the settled posture (no dynamics)");
  auto o = std::make_shared<StrokeOptions>();
  add_scenario_options(cmd, o->scenario);
  cmd->add_option("--json", o->json, "Also write the strokes to this JSON file");
  return {cmd, [o] {
            const experiments::Scenario scenario = resolve_scenario(o->scenario);
            if (scenario.task != experiments::TaskKind::Rolling || scenario.world.object != sim::ObjectKind::Ball) {
              throw UsageError("stroke: the stroke is measured against the ball's surface; --task rolling with the ball only");
            }
            const auto report = experiments::measure_stance_strokes(scenario);
            print_strokes(report);
            if (!o->json.empty()) write_stroke_json(report, o->json);
            return 0;
          }};
}

}  // namespace scarab::app
