#include "sim/renderer.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <png.h>

#include <cstdio>
#include <memory>

#include "sim/world.hpp"

namespace scarab::sim {

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height)
    : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > model->vis.global.offwidth ||
      height > model->vis.global.offheight) {
    throw SimError("render size " + std::to_string(width) + "x" + std::to_string(height) +
                   " is outside 1x1 .. " + std::to_string(model->vis.global.offwidth) + "x" +
                   std::to_string(model->vis.global.offheight));
  }
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay display = get_display
                           ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                           : eglGetDisplay(EGL_DEFAULT_DISPLAY);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    throw SimError("cannot initialise an EGL display for offscreen rendering");
  }
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                   EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
                                   EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count < 1) {
    eglTerminate(display);
    throw SimError("no EGL configuration for offscreen rendering");
  }
  eglBindAPI(EGL_OPENGL_API);
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT ||
      !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglTerminate(display);
    throw SimError("cannot make an EGL context current for offscreen rendering");
  }
  display_ = display;
  context_ = context;
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&gl_);
  mjv_makeScene(model, &scene_, 2000);
  mjr_makeContext(model, &gl_, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  rgb_.resize(static_cast<std::size_t>(width) * height * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&gl_);
  mjv_freeScene(&scene_);
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

const std::vector<std::uint8_t>& OffscreenRenderer::render(const mjModel* model, mjData* data,
                                                           const CameraPose& camera,
                                                           const std::string& overlay) {
  camera_.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) camera_.lookat[k] = camera.lookat[k];
  camera_.distance = camera.distance;
  camera_.azimuth = camera.azimuth_deg;
  camera_.elevation = camera.elevation_deg;
  mjv_updateScene(model, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &gl_);
  if (!overlay.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.c_str(), nullptr, &gl_);
  }
  mjr_readPixels(rgb_.data(), nullptr, viewport, &gl_);
  return rgb_;
}

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width, int height) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw SimError(path + ": cannot open for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw SimError(path + ": PNG write failed");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = height - 1; row >= 0; --row) {
    png_write_row(png, const_cast<png_bytep>(rgb.data() + static_cast<std::size_t>(row) * width * 3));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

}  // namespace scarab::sim
