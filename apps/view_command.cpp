// `scarab view`: an interactive MuJoCo window on a scenario (needs a
// display; under CI it runs in Xvfb). Keys: space pause/run, right arrow
// one control step while paused, backspace reset, F1 help text.
// Mouse: left drag rotate, right drag move, scroll zoom; double-click a body
// to select it, then ctrl + right drag pushes it (a viewer perturbation
// only: trials never apply forces).
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/scenario_options.hpp"
#include "experiments/trial.hpp"
#include "sim/renderer.hpp"

namespace scarab::app {
namespace {

struct ViewOptions {
  ScenarioOptions scenario;
  std::string screenshot;
  double quit_after_s = 0.0;
};

struct Viewer {
  std::unique_ptr<experiments::TrialRunner> runner;
  experiments::Scenario scenario;
  mjvCamera camera;
  mjvOption option;
  mjvScene scene;
  mjrContext context;
  mjvPerturb perturb;
  bool paused = false;
  /// Single steps asked for while paused and not yet taken: presses that
  /// arrive together (e.g. during a reset) each count.
  int steps_pending = 0;
  bool reset = false;
  bool help = false;
  bool left = false, right = false, middle = false;
  double last_x = 0.0, last_y = 0.0;
  double last_click = -1.0;
};

Viewer* viewer_of(GLFWwindow* w) { return static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

void on_key(GLFWwindow* window, int key, int, int action, int) {
  if (action == GLFW_RELEASE) return;
  Viewer& v = *viewer_of(window);
  if (key == GLFW_KEY_SPACE) v.paused = !v.paused;
  if (key == GLFW_KEY_RIGHT && v.paused) ++v.steps_pending;
  if (key == GLFW_KEY_BACKSPACE) v.reset = true;
  if (key == GLFW_KEY_F1) v.help = !v.help;
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, 1);
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
  Viewer& v = *viewer_of(window);
  v.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  v.right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  v.middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  glfwGetCursorPos(window, &v.last_x, &v.last_y);
  sim::World& world = v.runner->world();
  if (action == GLFW_PRESS && button == GLFW_MOUSE_BUTTON_LEFT) {
    const double now = glfwGetTime();
    if (now - v.last_click < 0.3) {
      // Double click: select the body under the cursor.
      int width = 0, height = 0;
      glfwGetFramebufferSize(window, &width, &height);
      mjtNum pos[3];
      int geom = -1, skin = -1;
      const int body = mjv_select(world.model(), world.data(), &v.option,
                                  static_cast<mjtNum>(width) / height, v.last_x / width,
                                  (height - v.last_y) / height, &v.scene, pos, &geom, &skin);
      v.perturb.select = body > 0 ? body : 0;
      if (body > 0) {
        mjtNum local[3];
        const mjtNum* xpos = world.data()->xpos + 3 * body;
        const mjtNum* xmat = world.data()->xmat + 9 * body;
        mjtNum diff[3] = {pos[0] - xpos[0], pos[1] - xpos[1], pos[2] - xpos[2]};
        mju_mulMatTVec(local, xmat, diff, 3, 3);
        mju_copy3(v.perturb.localpos, local);
      }
    }
    v.last_click = now;
  }
  if (action == GLFW_PRESS && (mods & GLFW_MOD_CONTROL) && v.perturb.select > 0) {
    mjv_initPerturb(world.model(), world.data(), &v.scene, &v.perturb);
    v.perturb.active = button == GLFW_MOUSE_BUTTON_RIGHT ? mjPERT_TRANSLATE : mjPERT_ROTATE;
  }
  if (action == GLFW_RELEASE) v.perturb.active = 0;
}

void on_move(GLFWwindow* window, double x, double y) {
  Viewer& v = *viewer_of(window);
  if (!v.left && !v.right && !v.middle) return;
  const double dx = x - v.last_x, dy = y - v.last_y;
  v.last_x = x;
  v.last_y = y;
  int width = 0, height = 0;
  glfwGetWindowSize(window, &width, &height);
  const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
  mjtMouse action = v.right ? (shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V)
                            : (v.left ? (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V) : mjMOUSE_ZOOM);
  sim::World& world = v.runner->world();
  if (v.perturb.active) {
    mjv_movePerturb(world.model(), world.data(), action, dx / height, dy / height, &v.scene, &v.perturb);
  } else {
    mjv_moveCamera(world.model(), action, dx / height, dy / height, &v.scene, &v.camera);
  }
}

void on_scroll(GLFWwindow* window, double, double dy) {
  Viewer& v = *viewer_of(window);
  mjv_moveCamera(v.runner->world().model(), mjMOUSE_ZOOM, 0, -0.05 * dy, &v.scene, &v.camera);
}

void write_screenshot(const std::string& path, int width, int height, mjrContext& context) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
  mjr_readPixels(rgb.data(), nullptr, mjrRect{0, 0, width, height}, &context);
  sim::write_png(path, rgb, width, height);
}

int run_view(const ViewOptions& o) {
  Viewer v;
  v.scenario = resolve_scenario(o.scenario);
  if (!glfwInit()) throw UsageError("view: cannot open a window (no display? try xvfb-run)");
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(1024, 768, "scarab: ball rolling", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw UsageError("view: cannot create a window (no display? try xvfb-run)");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  v.runner = std::make_unique<experiments::TrialRunner>(v.scenario);
  mjv_defaultCamera(&v.camera);
  mjv_defaultOption(&v.option);
  mjv_defaultScene(&v.scene);
  mjr_defaultContext(&v.context);
  mjv_defaultPerturb(&v.perturb);
  mjv_makeScene(v.runner->world().model(), &v.scene, 2000);
  mjr_makeContext(v.runner->world().model(), &v.context, mjFONTSCALE_150);
  v.camera.lookat[0] = 0.3;
  v.camera.lookat[2] = 0.3;
  v.camera.distance = 2.2;
  v.camera.azimuth = 115.0;
  v.camera.elevation = -14.0;
  glfwSetWindowUserPointer(window, &v);
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetCursorPosCallback(window, on_move);
  glfwSetScrollCallback(window, on_scroll);

  // Simulated time follows the wall clock (the viewer is the one place where
  // the clock paces the simulation; trials never read it).
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  double sim_budget = 0.0;
  std::string status;
  while (!glfwWindowShouldClose(window)) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    sim_budget += std::chrono::duration<double>(now - last).count();
    last = now;
    if (v.reset) {
      // A new trial has a new model: rebuild what was made from the old one.
      v.runner = std::make_unique<experiments::TrialRunner>(v.scenario);
      mjr_freeContext(&v.context);
      mjv_freeScene(&v.scene);
      mjv_makeScene(v.runner->world().model(), &v.scene, 2000);
      mjr_makeContext(v.runner->world().model(), &v.context, mjFONTSCALE_150);
      v.perturb.select = 0;
      v.perturb.active = 0;
      v.reset = false;
      status.clear();
    }
    sim::World& world = v.runner->world();
    const mjModel* m = world.model();
    const double control_dt = 1.0 / v.scenario.controller.control_rate_hz;
    if (v.paused) sim_budget = 0.0;
    while ((!v.paused && sim_budget >= control_dt) || v.steps_pending > 0) {
      sim_budget -= control_dt;
      if (v.steps_pending > 0) --v.steps_pending;
      mju_zero(world.data()->xfrc_applied, 6 * m->nbody);
      mjv_applyPerturbPose(world.model(), world.data(), &v.perturb, 0);
      mjv_applyPerturbForce(world.model(), world.data(), &v.perturb);
      if (v.runner->finished()) {
        v.paused = true;
        v.steps_pending = 0;
        break;
      }
      const experiments::TrialSample& s = v.runner->step();
      char text[200];
      std::snprintf(text, sizeof(text), "t %.1f s  ball %.2f m  roll %.1f  pitch %.1f%s", s.time_s,
                    s.ball_distance_m, s.roll_deg, s.pitch_deg,
                    v.runner->finished() ? "  (trial ended: backspace resets)" : "");
      status = text;
      v.camera.lookat[0] = 0.5 * (s.ball.x + s.body.x);
      v.camera.lookat[1] = 0.5 * (s.ball.y + s.body.y);
    }
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    const mjrRect viewport{0, 0, width, height};
    mjv_updateScene(m, world.data(), &v.option, &v.perturb, &v.camera, mjCAT_ALL, &v.scene);
    mjr_render(viewport, &v.scene, &v.context);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport,
                (status + (v.paused ? "  [paused]" : "")).c_str(), nullptr, &v.context);
    if (v.help) {
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport,
                  "space\nright arrow\nbackspace\nleft drag\nright drag\nscroll\n"
                  "double click\nctrl + right drag\nesc",
                  "pause / run\none step (paused)\nreset\nrotate\nmove\nzoom\nselect body\n"
                  "push selected body\nquit",
                  &v.context);
    }
    if (o.quit_after_s > 0.0 && elapsed >= o.quit_after_s) {
      if (!o.screenshot.empty()) write_screenshot(o.screenshot, width, height, v.context);
      break;
    }
    glfwSwapBuffers(window);
    glfwPollEvents();
  }
  // What a script (or a test) needs to know about the session it drove.
  const auto& samples_so_far = v.runner->outcome().samples;
  std::printf("view: closed at simulated t = %.3f s after %zu control steps%s\n",
              samples_so_far.empty() ? 0.0 : samples_so_far.back().time_s, samples_so_far.size(),
              v.paused ? " (paused)" : "");
  mjr_freeContext(&v.context);
  mjv_freeScene(&v.scene);
  v.runner.reset();
  glfwDestroyWindow(window);
  glfwTerminate();
  if (!o.screenshot.empty()) std::printf("screenshot written to %s\n", o.screenshot.c_str());
  return 0;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view", "Open an interactive MuJoCo window on a scenario");
  add_scenario_options(cmd, o->scenario);
  cmd->add_option("--quit-after", o->quit_after_s, "Close after S seconds of wall time (for scripts)")
      ->check(CLI::Range(0.1, 3600.0));
  cmd->add_option("--screenshot", o->screenshot, "With --quit-after: save the last frame as PNG");
  return {cmd, [o] { return run_view(*o); }};
}

}  // namespace scarab::app
