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

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream entries(path);
  std::string dir;
  while (std::getline(entries, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
  }
  return "";
}

void checkWritable(const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    throw InputError(path + ": cannot write here: the directory '" + dir.string() + "' does not exist");
  }
  if (fs::is_directory(target, error)) throw InputError(path + ": is a directory, expected a file name");
  const std::string probe = path + kPartialSuffix;
  std::ofstream out(probe, std::ios::binary);
  if (!out) throw IoError(path + ": cannot write here (" + std::strerror(errno) + ")");
  out.close();
  std::remove(probe.c_str());
}

std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string stagingDirectoryFor(const std::string& directory) {
  std::error_code error;
  if (fs::exists(directory, error) && !(fs::is_directory(directory, error) && fs::is_empty(directory, error))) {
    throw InputError(directory + ": exists and is not an empty directory");
  }
  std::string trimmed = directory;
  while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
  const std::string staging = trimmed + kPartialSuffix;
  checkWritable(staging);
  return staging;
}

void createStagingDirectory(const std::string& staging) {
  std::error_code error;
  fs::remove_all(staging, error);
  if (!fs::create_directory(staging, error)) {
    throw IoError(staging + ": cannot create the directory (" + error.message() + ")");
  }
}

void commitStagingDirectory(const std::string& staging, const std::string& directory) {
  std::error_code error;
  if (fs::is_directory(directory, error)) fs::remove(directory, error);  // empty: stagingDirectoryFor checked
  fs::rename(staging, directory, error);
  if (error) {
    throw IoError(directory + ": cannot rename " + staging + " into place (" + error.message() + ")");
  }
}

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
