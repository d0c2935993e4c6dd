// `scarab run`: one simulated ball-rolling trial with a readable summary and
// its outputs (result.json, config.yaml, timeseries.csv).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli_checks.hpp"
#include "apps/commands.hpp"
#include "apps/scenario_options.hpp"
#include "trial/results.hpp"
#include "trial/scenario.hpp"
#include "trial/trial.hpp"
#include "hw/realtime_clock.hpp"
#include "sim/renderer.hpp"
#include "sim/video.hpp"

namespace scarab::app {
namespace {

struct RunOptions {
  ScenarioOptions scenario;
  std::string out = "out/run";
  std::string save_model;
  double frames_every_s = 0.0;
  std::string video;
  std::string video_size = "640x480";
  int fps = 30;
  double camera_azimuth_deg = sim::kThreeQuarterAzimuthDeg;
  double camera_elevation_deg = sim::kThreeQuarterElevationDeg;
};

/// Camera that follows the robot and the ball (the robot alone where there
/// is none) from a three-quarter side view.
sim::CameraPose follow_camera(const experiments::TrialSample& sample, const RunOptions& o) {
  sim::CameraPose cam;
  const bool ball = std::isfinite(sample.ball.x);
  cam.lookat[0] = ball ? 0.5 * (sample.ball.x + sample.body.x) : sample.body.x;
  cam.lookat[1] = ball ? 0.5 * (sample.ball.y + sample.body.y) : sample.body.y;
  cam.lookat[2] = 0.3;
  cam.distance = 2.1;
  cam.azimuth_deg = o.camera_azimuth_deg;
  cam.elevation_deg = o.camera_elevation_deg;
  return cam;
}

/// Renders trial frames at a fixed rate of simulated time, into a video
/// and/or PNG stills. Only constructed when asked for: a trial without
/// --video or --frames-every renders nothing.
class TrialRecorder {
 public:
  TrialRecorder(const RunOptions& o, int width, int height)
      : o_(o), width_(width), height_(height) {
    if (!o.video.empty()) frame_period_ = 1.0 / o.fps;
    if (o.frames_every_s > 0.0) std::filesystem::create_directories(o.out + "/frames");
  }

  void operator()(const sim::World& world, const experiments::TrialSample& sample) {
    const bool walking = !std::isfinite(sample.ball.x);
    const double distance_m = walking ? sample.body_distance_m : sample.ball_distance_m;
    history_.push_back({sample.time_s, distance_m});
    while (history_.size() > 1 && history_.front().first < sample.time_s - 1.0) history_.erase(history_.begin());
    const bool video_due = frame_period_ > 0.0 && sample.time_s + 1e-9 >= next_video_;
    const bool still_due = o_.frames_every_s > 0.0 && sample.time_s + 1e-9 >= next_still_;
    if (!video_due && !still_due) return;
    auto& w = const_cast<sim::World&>(world);  // rendering reads the state only
    if (!renderer_) {
      renderer_ = std::make_unique<sim::OffscreenRenderer>(world.model(), width_, height_);
      if (frame_period_ > 0.0) video_ = std::make_unique<sim::VideoWriter>(o_.video, width_, height_, o_.fps);
    }
    const double span = sample.time_s - history_.front().first;
    const double speed = span > 0.0 ? (distance_m - history_.front().second) / span : 0.0;
    char text[256];
    std::snprintf(text, sizeof(text), "t %.1f s   %s %.2f m   %.1f cm/s   roll control %s   pitch control %s",
                  sample.time_s, walking ? "walked" : "ball", distance_m, 100.0 * speed,
                  sample.roll_active ? "ON" : "off", sample.pitch_active ? "ON" : "off");
    const auto& rgb = renderer_->render(w.model(), w.data(), follow_camera(sample, o_), text);
    if (video_due) {
      while (next_video_ <= sample.time_s + 1e-9) next_video_ += frame_period_;
      video_->add_frame(rgb);
    }
    if (still_due) {
      next_still_ += o_.frames_every_s;
      char path[512];
      std::snprintf(path, sizeof(path), "%s/frames/frame_%04d.png", o_.out.c_str(), stills_++);
      sim::write_png(path, rgb, width_, height_);
    }
  }

  /// Closes the video; returns the number of frames written.
  int finish() {
    if (!video_) return 0;
    video_->finish();
    return video_->frames();
  }

 private:
  const RunOptions& o_;
  int width_, height_;
  double frame_period_ = 0.0, next_video_ = 0.0, next_still_ = 0.0;
  int stills_ = 0;
  std::vector<std::pair<double, double>> history_;
  std::unique_ptr<sim::OffscreenRenderer> renderer_;
  std::unique_ptr<sim::VideoWriter> video_;
};

/// Checks --video's path and size before the trial; returns the problem.
std::string video_problem(const RunOptions& o, int& width, int& height) {
  if (o.video.empty()) return {};
  char x = 0;
  if (std::sscanf(o.video_size.c_str(), "%dx%d%c", &width, &height, &x) != 2) {
    return "--video-size: expected WxH, e.g. 640x480, got '" + o.video_size + "'";
  }
  if (width < 16 || height < 16 || width > 1920 || height > 1080 || width % 2 || height % 2) {
    return "--video-size: " + o.video_size + " is impossible (allowed: even sizes from 16x16 to 1920x1080)";
  }
  std::FILE* probe = std::fopen(o.video.c_str(), "wb");
  if (!probe) return o.video + ": cannot write the video there";
  std::fclose(probe);
  std::remove(o.video.c_str());
  return {};
}

int run_trial_command(const RunOptions& o) {
  const experiments::Scenario scenario = resolve_scenario(o.scenario);
  // Fail on an unwritable output before simulating, not after.
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw UsageError(o.out + ": cannot create the output directory: " + ec.message());
  if (!o.save_model.empty()) {
    // After the output directory, so that the model may go into it (as
    // --video may); a directory elsewhere must exist, as for --video.
    experiments::make_world(scenario)->save_model(o.save_model);
    std::printf("model written to %s\n", o.save_model.c_str());
  }

  // A bad video request must not cost the result: run the trial without
  // video, write its outputs, then report the problem (exit code 2).
  int width = 640, height = 480;
  const std::string video_error = video_problem(o, width, height);
  RunOptions recorded = o;
  if (!video_error.empty()) recorded.video.clear();
  std::unique_ptr<TrialRecorder> recorder;
  if (!recorded.video.empty() || recorded.frames_every_s > 0.0) {
    recorder = std::make_unique<TrialRecorder>(recorded, width, height);
  }
  experiments::StepObserver observer;
  if (recorder) observer = [&](const sim::World& w, const experiments::TrialSample& s) { (*recorder)(w, s); };

  const double start = hw::RealTimeClock::now_s();  // wall time for the summary only
  experiments::TrialOutcome outcome;
  std::string render_error;
  try {
    outcome = experiments::run_trial(scenario, observer);
  } catch (const sim::SimError& e) {
    if (!recorder) throw;
    // Rendering failed mid-trial: rerun without it so the result is kept.
    render_error = e.what();
    outcome = experiments::run_trial(scenario);
  }
  int frames = 0;
  if (recorder && render_error.empty()) {
    try {
      frames = recorder->finish();
    } catch (const sim::SimError& e) {
      render_error = e.what();
    }
  }
  const double wall = hw::RealTimeClock::now_s() - start;
  experiments::write_trial_outputs(o.out, outcome, wall);
  std::fputs(experiments::trial_summary(outcome).c_str(), stdout);
  std::printf("outputs:   %s/{result.json,config.yaml,timeseries.csv} (%.1f s wall time)\n",
              o.out.c_str(), wall);
  if (frames > 0) std::printf("video:     %s, %d frames, %dx%d at %d frames/s\n", o.video.c_str(), frames, width, height, o.fps);
  if (!video_error.empty()) throw UsageError(video_error + " (the trial's result was written)");
  if (!render_error.empty()) throw UsageError(render_error + " (the trial's result was written)");
  return 0;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one simulated ball-rolling trial");
  add_scenario_options(cmd, o->scenario);
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--save-model", o->save_model, "Also write the compiled model (MJCF) to this file");
  cmd->add_option("--frames-every", o->frames_every_s, "Write a PNG still every S seconds to OUT/frames")
      ->check(finite_range(0.01, 1000.0));
  cmd->add_option("--video", o->video, "Render the trial offscreen into this MP4 (H.264)");
  cmd->add_option("--video-size", o->video_size, "Video size WxH")->capture_default_str();
  cmd->add_option("--camera-azimuth", o->camera_azimuth_deg, "Camera azimuth, degrees (90: side view)")
      ->check(finite_range(-360.0, 360.0))->capture_default_str();
  cmd->add_option("--camera-elevation", o->camera_elevation_deg, "Camera elevation, degrees (negative: from above)")
      ->check(finite_range(-89.0, 89.0))->capture_default_str();
  cmd->add_option("--fps", o->fps, "Video frames per second")->check(CLI::Range(1, 120))->capture_default_str();
  return {cmd, [o] { return run_trial_command(*o); }};
}

}  // namespace scarab::app
