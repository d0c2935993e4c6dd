// `scarab stroke`: the kinematic stance stroke of each leg (experiments/
// stroke.hpp) for a scenario: the geometry and the motor pattern together,
// without the dynamics.
#include <cstdio>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "apps/scenario_options.hpp"
#include "experiments/stroke.hpp"

namespace scarab::app {
namespace {

constexpr double kCmPerM = 100.0;

void print_strokes(const std::array<std::array<experiments::StanceStroke, kLegCount>, 4>& rows) {
  std::printf("kinematic stance stroke per CPG period, torso held in the settled posture\n");
  std::printf("(> 0 rolls the ball the right way; front: horizontal, away from the ball;\n");
  std::printf(" middle/hind: with the ball's surface as it rolls away; cm, and cm/s = cm / period)\n");
  std::printf("leg   all joints        BC alone   CF alone   FT alone   into/out of the surface\n");
  for (Leg leg : kAllLegs) {
    const std::size_t l = index(leg);
    std::printf("%s  %6.1f (%6.1f cm/s)  %8.1f   %8.1f   %8.1f   %6.1f\n", std::string(name(leg)).c_str(),
                kCmPerM * rows[0][l].along_m, kCmPerM * rows[0][l].speed_mps, kCmPerM * rows[1][l].along_m,
                kCmPerM * rows[2][l].along_m, kCmPerM * rows[3][l].along_m, kCmPerM * rows[0][l].normal_m);
  }
}

}  // namespace

Command add_stroke_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("stroke", "Each leg's kinematic stance stroke in the settled posture (no dynamics)");
  auto o = std::make_shared<ScenarioOptions>();
  add_scenario_options(cmd, *o);
  return {cmd, [o] {
            print_strokes(experiments::measure_stance_strokes(resolve_scenario(*o)));
            return 0;
          }};
}

}  // namespace scarab::app
