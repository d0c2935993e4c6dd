#pragma once
// Offscreen rendering on the CPU: an EGL surfaceless context (Mesa
// llvmpipe), no display and no GPU needed. One renderer per thread.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

namespace scarab::sim {

/// The three-quarter side view of robot and ball that the videos, stills
/// and the viewer open with, degrees.
inline constexpr double kThreeQuarterAzimuthDeg = 115.0;
inline constexpr double kThreeQuarterElevationDeg = -14.0;

struct CameraPose {
  double lookat[3] = {0.0, 0.0, 0.3};
  double distance = 2.0;
  double azimuth_deg = 120.0;
  double elevation_deg = -20.0;
};

class OffscreenRenderer {
 public:
  /// Throws SimError if no EGL context can be made or the size exceeds the
  /// model's offscreen buffer.
  OffscreenRenderer(const mjModel* model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders the current state; rgb holds width*height*3 bytes, bottom row
  /// first (OpenGL order). overlay: text drawn at the top left.
  const std::vector<std::uint8_t>& render(const mjModel* model, mjData* data, const CameraPose& camera,
                                          const std::string& overlay = {});
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  void* display_ = nullptr;
  void* context_ = nullptr;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext gl_;
  std::vector<std::uint8_t> rgb_;
};

/// Writes an RGB image (bottom row first) as PNG.
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace scarab::sim
