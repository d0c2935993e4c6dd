#pragma once
// H.264 video of a trial: raw RGB frames piped into ffmpeg (libx264).
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace scarab::sim {

class VideoWriter {
 public:
  /// Starts ffmpeg writing path. Throws SimError if ffmpeg cannot start.
  VideoWriter(const std::string& path, int width, int height, int fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// One frame, width*height*3 bytes, bottom row first (OpenGL order).
  void add_frame(const std::vector<std::uint8_t>& rgb);
  /// Flushes and waits for ffmpeg; throws SimError if encoding failed.
  void finish();
  int frames() const { return frames_; }

 private:
  std::string path_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace scarab::sim
