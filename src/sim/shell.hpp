#pragma once
// Quoting for the few places that start another program through a shell
// (ffmpeg for video, /usr/bin/python3 for figures).
#include <string>

namespace scarab::sim {

/// s in single quotes, safe as one shell word whatever it contains.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace scarab::sim
