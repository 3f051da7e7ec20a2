#pragma once
// Writing rendered frames: an MP4 video encoded by Debian's ffmpeg (frames piped to it as raw
// RGB), or a directory of numbered PNG files. Both write under a temporary name and move the
// result into place only when finish() succeeds: a run that fails or is interrupted leaves
// nothing partial behind.

#include <cstdio>
#include <string>
#include <vector>

#include "wpg/sim/output_files.h"
#include "wpg/sim/renderer.h"

namespace wpg::sim {

/// H.264 MP4 (yuv420p, playable everywhere) at `fps` frames per second. Throws IoError when
/// ffmpeg is not on PATH, the output cannot be written, or ffmpeg fails.
class VideoEncoder {
 public:
  VideoEncoder(const std::string& path, int width, int height, double fps);
  ~VideoEncoder();  // without finish(): stops ffmpeg and removes the temporary file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// One frame, width x height RGB, rows from the top.
  void write(const std::vector<unsigned char>& rgb);
  /// Ends the stream, waits for ffmpeg and renames the video into place.
  void finish();
  int frames() const { return frames_; }

 private:
  std::string path_, temporary_, log_;
  int width_, height_, frames_ = 0;
  std::FILE* pipe_ = nullptr;
};

/// frame_000000.png, frame_000001.png, ... in `directory`, which must not exist or be empty; the
/// frames go to a temporary sibling directory renamed at finish().
class FrameDirectory {
 public:
  FrameDirectory(const std::string& directory, int width, int height);
  ~FrameDirectory();  // without finish(): removes the temporary directory
  FrameDirectory(const FrameDirectory&) = delete;
  FrameDirectory& operator=(const FrameDirectory&) = delete;

  void write(const std::vector<unsigned char>& rgb);
  void finish();
  int frames() const { return frames_; }

 private:
  std::string directory_, temporary_;
  int width_, height_, frames_ = 0;
  bool finished_ = false;
};

}  // namespace wpg::sim
