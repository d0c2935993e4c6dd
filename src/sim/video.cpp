#include "sim/video.hpp"

#include <sys/wait.h>

#include "sim/shell.hpp"
#include "sim/world.hpp"

namespace scarab::sim {

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps)
    : path_(path), width_(width), height_(height) {
  // vflip: OpenGL rows come bottom first. yuv420p needs even sizes.
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                          std::to_string(width) + "x" + std::to_string(height) + " -r " +
                          std::to_string(fps) +
                          " -i - -vf vflip -c:v libx264 -preset veryfast -pix_fmt yuv420p "
                          "-movflags +faststart " +
                          shell_quote(path);
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw SimError("cannot start ffmpeg for " + path);
}

VideoWriter::~VideoWriter() {
  if (pipe_) pclose(pipe_);
}

void VideoWriter::add_frame(const std::vector<std::uint8_t>& rgb) {
  if (!pipe_) return;
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
    pclose(pipe_);
    pipe_ = nullptr;
    throw SimError(path_ + ": ffmpeg stopped accepting frames");
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (!pipe_) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) {
    throw SimError(path_ + ": ffmpeg failed (exit status " +
                   std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
}

}  // namespace scarab::sim
