#include "sim/viewer.hpp"

#include <GLFW/glfw3.h>

#include <cstdint>
#include <vector>

#include "sim/renderer.hpp"

namespace scarab::sim {
namespace {

constexpr int kMaxSceneGeoms = 2000;
constexpr double kDoubleClickS = 0.3;
constexpr double kScrollZoomPerStep = 0.05;
// The initial camera: a three-quarter side view of robot and ball.
constexpr double kCameraLookAtX = 0.3, kCameraLookAtZ = 0.3;
constexpr double kCameraDistanceM = 2.2;

}  // namespace

struct ViewerWindow::State {
  ViewerWindow* owner = nullptr;
  GLFWwindow* window = nullptr;
  World* world = nullptr;
  mjvCamera camera;
  mjvOption option;
  mjvScene scene;
  mjrContext context;
  mjvPerturb perturb;
  bool have_scene = false;
  bool help = false;
  bool left = false, right = false, middle = false;
  double last_x = 0.0, last_y = 0.0;
  double last_click = -1.0;
  int width = 0, height = 0;

  void free_scene() {
    if (!have_scene) return;
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    have_scene = false;
  }
};

namespace {

ViewerWindow::State& state_of(GLFWwindow* w) {
  return *static_cast<ViewerWindow::State*>(glfwGetWindowUserPointer(w));
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
  if (action == GLFW_RELEASE) return;
  ViewerWindow::State& s = state_of(window);
  ViewerWindow& v = *s.owner;
  if (key == GLFW_KEY_SPACE) v.paused = !v.paused;
  if (key == GLFW_KEY_RIGHT && v.paused) ++v.steps_pending;
  if (key == GLFW_KEY_BACKSPACE) v.reset_requested = true;
  if (key == GLFW_KEY_F1) s.help = !s.help;
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, 1);
}

void select_body_under_cursor(GLFWwindow* window, ViewerWindow::State& s) {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  mjtNum pos[3];
  int geom = -1, skin = -1;
  World& world = *s.world;
  const int body = mjv_select(world.model(), world.data(), &s.option, static_cast<mjtNum>(width) / height,
                              s.last_x / width, (height - s.last_y) / height, &s.scene, pos, &geom, &skin);
  s.perturb.select = body > 0 ? body : 0;
  if (body > 0) {
    mjtNum local[3];
    const mjtNum* xpos = world.data()->xpos + 3 * body;
    const mjtNum* xmat = world.data()->xmat + 9 * body;
    mjtNum diff[3] = {pos[0] - xpos[0], pos[1] - xpos[1], pos[2] - xpos[2]};
    mju_mulMatTVec(local, xmat, diff, 3, 3);
    mju_copy3(s.perturb.localpos, local);
  }
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
  ViewerWindow::State& s = state_of(window);
  s.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  s.right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  s.middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  glfwGetCursorPos(window, &s.last_x, &s.last_y);
  if (!s.world) return;
  if (action == GLFW_PRESS && button == GLFW_MOUSE_BUTTON_LEFT) {
    const double now = glfwGetTime();
    if (now - s.last_click < kDoubleClickS) select_body_under_cursor(window, s);
    s.last_click = now;
  }
  if (action == GLFW_PRESS && (mods & GLFW_MOD_CONTROL) && s.perturb.select > 0) {
    mjv_initPerturb(s.world->model(), s.world->data(), &s.scene, &s.perturb);
    s.perturb.active = button == GLFW_MOUSE_BUTTON_RIGHT ? mjPERT_TRANSLATE : mjPERT_ROTATE;
  }
  if (action == GLFW_RELEASE) s.perturb.active = 0;
}

void on_move(GLFWwindow* window, double x, double y) {
  ViewerWindow::State& s = state_of(window);
  if ((!s.left && !s.right && !s.middle) || !s.world) return;
  const double dx = x - s.last_x, dy = y - s.last_y;
  s.last_x = x;
  s.last_y = y;
  int width = 0, height = 0;
  glfwGetWindowSize(window, &width, &height);
  const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
  const mjtMouse action = s.right ? (shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V)
                                  : (s.left ? (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V) : mjMOUSE_ZOOM);
  if (s.perturb.active) {
    mjv_movePerturb(s.world->model(), s.world->data(), action, dx / height, dy / height, &s.scene, &s.perturb);
  } else {
    mjv_moveCamera(s.world->model(), action, dx / height, dy / height, &s.scene, &s.camera);
  }
}

void on_scroll(GLFWwindow* window, double, double dy) {
  ViewerWindow::State& s = state_of(window);
  if (s.world) mjv_moveCamera(s.world->model(), mjMOUSE_ZOOM, 0, -kScrollZoomPerStep * dy, &s.scene, &s.camera);
}

}  // namespace

ViewerWindow::ViewerWindow(int width, int height, const std::string& title) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.owner = this;
  if (!glfwInit()) throw SimError("view: cannot open a window (no display? try xvfb-run)");
  glfwWindowHint(GLFW_SAMPLES, 4);
  s.window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!s.window) {
    glfwTerminate();
    throw SimError("view: cannot create a window (no display? try xvfb-run)");
  }
  glfwMakeContextCurrent(s.window);
  glfwSwapInterval(1);
  mjv_defaultCamera(&s.camera);
  mjv_defaultOption(&s.option);
  mjv_defaultScene(&s.scene);
  mjr_defaultContext(&s.context);
  mjv_defaultPerturb(&s.perturb);
  s.camera.lookat[0] = kCameraLookAtX;
  s.camera.lookat[2] = kCameraLookAtZ;
  s.camera.distance = kCameraDistanceM;
  s.camera.azimuth = kThreeQuarterAzimuthDeg;
  s.camera.elevation = kThreeQuarterElevationDeg;
  glfwSetWindowUserPointer(s.window, &s);
  glfwSetKeyCallback(s.window, on_key);
  glfwSetMouseButtonCallback(s.window, on_button);
  glfwSetCursorPosCallback(s.window, on_move);
  glfwSetScrollCallback(s.window, on_scroll);
}

ViewerWindow::~ViewerWindow() {
  state_->free_scene();
  glfwDestroyWindow(state_->window);
  glfwTerminate();
}

void ViewerWindow::attach(World& world) {
  State& s = *state_;
  s.free_scene();
  s.world = &world;
  mjv_makeScene(world.model(), &s.scene, kMaxSceneGeoms);
  mjr_makeContext(world.model(), &s.context, mjFONTSCALE_150);
  s.have_scene = true;
  s.perturb.select = 0;
  s.perturb.active = 0;
}

void ViewerWindow::apply_perturbation() {
  State& s = *state_;
  World& world = *s.world;
  mju_zero(world.data()->xfrc_applied, 6 * world.model()->nbody);
  mjv_applyPerturbPose(world.model(), world.data(), &s.perturb, 0);
  mjv_applyPerturbForce(world.model(), world.data(), &s.perturb);
}

void ViewerWindow::look_at(double x, double y) {
  state_->camera.lookat[0] = x;
  state_->camera.lookat[1] = y;
}

void ViewerWindow::render(const std::string& status) {
  State& s = *state_;
  glfwGetFramebufferSize(s.window, &s.width, &s.height);
  const mjrRect viewport{0, 0, s.width, s.height};
  mjv_updateScene(s.world->model(), s.world->data(), &s.option, &s.perturb, &s.camera, mjCAT_ALL, &s.scene);
  mjr_render(viewport, &s.scene, &s.context);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, (status + (paused ? "  [paused]" : "")).c_str(), nullptr,
              &s.context);
  if (s.help) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport,
                "space\nright arrow\nbackspace\nleft drag\nright drag\nscroll\n"
                "double click\nctrl + right drag\nesc",
                "pause / run\none step (paused)\nreset\nrotate\nmove\nzoom\nselect body\n"
                "push selected body\nquit",
                &s.context);
  }
}

void ViewerWindow::screenshot(const std::string& path) {
  State& s = *state_;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(s.width) * s.height * 3);
  mjr_readPixels(rgb.data(), nullptr, mjrRect{0, 0, s.width, s.height}, &s.context);
  write_png(path, rgb, s.width, s.height);
}

void ViewerWindow::present() {
  glfwSwapBuffers(state_->window);
  glfwPollEvents();
}

bool ViewerWindow::closed() const { return glfwWindowShouldClose(state_->window) != 0; }

}  // namespace scarab::sim
