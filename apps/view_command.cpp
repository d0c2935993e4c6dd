// `scarab view`: an interactive MuJoCo window on a scenario (needs a
// display; under CI it runs in Xvfb). Keys: space pause/run, right arrow
// one control step while paused, backspace reset, F1 help text.
// Mouse: left drag rotate, right drag move, scroll zoom; double-click a body
// to select it, then ctrl + right drag pushes it (a viewer perturbation
// only: trials never apply forces).
#include <cstdio>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "apps/scenario_options.hpp"
#include "trial/trial.hpp"
#include "hw/realtime_clock.hpp"
#include "sim/viewer.hpp"

namespace scarab::app {
namespace {

struct ViewOptions {
  ScenarioOptions scenario;
  std::string screenshot;
  double quit_after_s = 0.0;
  bool stand = false;
};

/// --stand: the robot upright on the ground this far from the ball, m.
constexpr double kStandDistanceM = 1.2;

constexpr int kWindowWidth = 1024, kWindowHeight = 768;

std::string status_line(const experiments::TrialSample& s, bool finished) {
  char text[200];
  const bool walking = !std::isfinite(s.ball.x);
  std::snprintf(text, sizeof(text), "t %.1f s  %s %.2f m  roll %.1f  pitch %.1f%s", s.time_s, walking ? "walked" : "ball",
                walking ? s.body_distance_m : s.ball_distance_m, s.roll_deg, s.pitch_deg,
                finished ? "  (trial ended: backspace resets)" : "");
  return text;
}

/// The window's title names the task: "scarab: ball rolling", "scarab: walking".
std::unique_ptr<sim::ViewerWindow> open_window(experiments::TaskKind task) {
  const std::string title = task == experiments::TaskKind::Walking ? "scarab: walking" : "scarab: ball rolling";
  try {
    return std::make_unique<sim::ViewerWindow>(kWindowWidth, kWindowHeight, title);
  } catch (const sim::SimError& e) {
    throw UsageError(e.what());
  }
}

/// --stand: the robot in the pose its robot file draws it in (ALPHA's: its
/// makers' walking pose) on the ground beside the ball, its servos holding
/// the pose, no controller; the physics in real time, space pauses.
int run_stand_view(const ViewOptions& o) {
  const experiments::Scenario scenario = resolve_scenario(o.scenario);
  std::unique_ptr<sim::ViewerWindow> window = open_window(scenario.task);
  sim::World world(scenario.world, scenario.robot, scenario.seed);
  JointArray drawn{};
  for (std::size_t j = 0; j < scenario.robot.leg_joint_count(); ++j) drawn[j] = scenario.robot.leg_servos[j].drawn_rad;
  world.stand_on_ground(drawn, kStandDistanceM);
  window->attach(world);
  const double start = hw::RealTimeClock::now_s();
  double last = start, sim_budget = 0.0;
  const double dt = world.model()->opt.timestep;
  while (!window->closed()) {
    const double now = hw::RealTimeClock::now_s();
    sim_budget = window->paused ? 0.0 : sim_budget + (now - last);
    last = now;
    if (window->reset_requested) {
      world.stand_on_ground(drawn, kStandDistanceM);
      window->reset_requested = false;
    }
    for (; sim_budget >= dt; sim_budget -= dt) world.step();
    const sim::Vec3 body = world.torso_position();
    window->look_at(body.x, body.y);
    window->render("standing in the robot file's drawn pose");
    if (o.quit_after_s > 0.0 && now - start >= o.quit_after_s) {
      if (!o.screenshot.empty()) window->screenshot(o.screenshot);
      break;
    }
    window->present();
  }
  std::printf("view: closed at simulated t = %.3f s (standing)\n", world.time());
  window.reset();
  if (!o.screenshot.empty()) std::printf("screenshot written to %s\n", o.screenshot.c_str());
  return 0;
}

int run_view(const ViewOptions& o) {
  if (o.stand) return run_stand_view(o);
  const experiments::Scenario scenario = resolve_scenario(o.scenario);
  std::unique_ptr<sim::ViewerWindow> window = open_window(scenario.task);
  auto runner = std::make_unique<experiments::TrialRunner>(scenario);
  window->attach(runner->world());

  // Simulated time follows the wall clock (the viewer is the one place where
  // the clock paces the simulation; trials never read it).
  const double start = hw::RealTimeClock::now_s();
  double last = start;
  double sim_budget = 0.0;
  std::string status;
  const double control_dt = 1.0 / scenario.controller.control_rate_hz;
  while (!window->closed()) {
    const double now = hw::RealTimeClock::now_s();
    sim_budget += now - last;
    last = now;
    if (window->reset_requested) {
      runner = std::make_unique<experiments::TrialRunner>(scenario);
      window->attach(runner->world());
      window->reset_requested = false;
      status.clear();
    }
    if (window->paused) sim_budget = 0.0;
    while ((!window->paused && sim_budget >= control_dt) || window->steps_pending > 0) {
      sim_budget -= control_dt;
      if (window->steps_pending > 0) --window->steps_pending;
      window->apply_perturbation();
      if (runner->finished()) {
        window->paused = true;
        window->steps_pending = 0;
        break;
      }
      const experiments::TrialSample& s = runner->step();
      status = status_line(s, runner->finished());
      if (std::isfinite(s.ball.x)) window->look_at(0.5 * (s.ball.x + s.body.x), 0.5 * (s.ball.y + s.body.y));
      else window->look_at(s.body.x, s.body.y);  // walking: no ball
    }
    window->render(status);
    if (o.quit_after_s > 0.0 && now - start >= o.quit_after_s) {
      if (!o.screenshot.empty()) window->screenshot(o.screenshot);
      break;
    }
    window->present();
  }
  // What a script (or a test) needs to know about the session it drove.
  const auto& samples_so_far = runner->outcome().samples;
  std::printf("view: closed at simulated t = %.3f s after %zu control steps%s\n",
              samples_so_far.empty() ? 0.0 : samples_so_far.back().time_s, samples_so_far.size(),
              window->paused ? " (paused)" : "");
  window.reset();
  if (!o.screenshot.empty()) std::printf("screenshot written to %s\n", o.screenshot.c_str());
  return 0;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view", "Open an interactive MuJoCo window on a scenario");
  add_scenario_options(cmd, o->scenario);
  CLI::Option* quit_after = cmd->add_option("--quit-after", o->quit_after_s, "Close after S seconds of wall time (for scripts)")
                                ->check(finite_range(0.1, 3600.0));
  // The frame is saved as the window closes itself; closed by hand, none is.
  cmd->add_option("--screenshot", o->screenshot, "With --quit-after: save the last frame as PNG")->needs(quit_after);
  cmd->add_flag("--stand", o->stand,
                "The robot standing on the ground in the pose its robot file draws it in (ALPHA: the walking pose), no controller");
  return {cmd, [o] { return run_view(*o); }};
}

}  // namespace scarab::app
