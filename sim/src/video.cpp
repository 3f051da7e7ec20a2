#include "wpg/sim/video.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wpg::sim {
namespace fs = std::filesystem;

namespace {

std::string lastLines(const std::string& file, int count) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string tail;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(count) ? lines.size() - count : 0; i < lines.size();
       ++i) {
    tail += "\n  " + lines[i];
  }
  return tail;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : path_(path),
      temporary_(path + kPartialSuffix),
      log_(path + ".ffmpeg-log" + kPartialSuffix),
      width_(width),
      height_(height) {
  const std::string ffmpeg = findOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    throw InputError(path + ": ffmpeg is not on PATH; install Debian's package ffmpeg (tools/setup does)");
  }
  if (!(fps > 0.0 && fps <= 240.0)) throw InputError(path + ": frame rate must be in (0, 240] frames/s");
  if (width % 2 != 0 || height % 2 != 0) {
    throw InputError(path + ": H.264 (yuv420p) needs an even frame width and height, got " + std::to_string(width) +
                     " x " + std::to_string(height));
  }
  checkWritable(path);
  std::ostringstream command;
  command << shellQuoted(ffmpeg) << " -nostdin -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " << width << "x"
          << height << " -r " << fps
          << " -i - -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p -movflags +faststart"
          << " -f mp4 " << shellQuoted(temporary_) << " 2> " << shellQuoted(log_);
  pipe_ = ::popen(command.str().c_str(), "w");
  if (!pipe_) throw IoError(path + ": cannot start ffmpeg (" + std::strerror(errno) + ")");
}

VideoEncoder::~VideoEncoder() {
  if (pipe_) {
    ::pclose(pipe_);  // ffmpeg sees the end of its input and exits
    std::remove(temporary_.c_str());
  }
  std::remove(log_.c_str());
}

void VideoEncoder::write(const std::vector<unsigned char>& rgb) {
  if (!pipe_) throw InternalError(path_ + ": the video is already finished");
  if (rgb.size() != static_cast<std::size_t>(width_) * height_ * 3) {
    throw InvalidArgumentError(path_ + ": frame does not match " + std::to_string(width_) + " x " +
                               std::to_string(height_));
  }
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
    throw IoError(path_ + ": ffmpeg stopped taking frames:" + lastLines(log_, 5));
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (!pipe_) throw InternalError(path_ + ": the video is already finished");
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  // At -loglevel error ffmpeg logs only errors, and some (a failed trailer: a full disk) leave its
  // exit status 0 and the file truncated: any line in the log is a failure.
  std::error_code logError;
  const bool logged = fs::exists(log_, logError) && fs::file_size(log_, logError) > 0;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || logged) {
    const std::string why = lastLines(log_, 5);
    std::remove(temporary_.c_str());
    throw IoError(path_ + ": ffmpeg failed:" + why);
  }
  std::error_code error;
  fs::rename(temporary_, path_, error);
  if (error) {
    std::remove(temporary_.c_str());
    throw IoError(path_ + ": cannot rename the finished video into place (" + error.message() + ")");
  }
}

FrameDirectory::FrameDirectory(const std::string& directory, int width, int height)
    : directory_(directory), temporary_(stagingDirectoryFor(directory)), width_(width), height_(height) {
  createStagingDirectory(temporary_);
}

FrameDirectory::~FrameDirectory() {
  if (!finished_) {
    std::error_code error;
    fs::remove_all(temporary_, error);
  }
}

void FrameDirectory::write(const std::vector<unsigned char>& rgb) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06d.png", frames_);
  writePng(temporary_ + name, rgb, width_, height_);
  ++frames_;
}

void FrameDirectory::finish() {
  commitStagingDirectory(temporary_, directory_);
  finished_ = true;
}

}  // namespace wpg::sim
