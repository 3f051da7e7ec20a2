// What wpg takes from its surroundings: its data directory, the Python for the plots, and other
// programs run to completion.

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "cli.h"

namespace wpg::cli {

/// The Python interpreter with matplotlib: $WPG_PYTHON, else the project's virtual environment that
/// wpg was built with (.venv/bin/python, filled by tools/setup from tools/python-requirements.txt),
/// else python3 on PATH.
std::string pythonForPlots() {
  if (const char* p = std::getenv("WPG_PYTHON"); p && *p) return p;
  if (::access(WPG_VENV_PYTHON, X_OK) == 0) return WPG_VENV_PYTHON;
  const std::string onPath = sim::findOnPath("python3");
  if (onPath.empty()) {
    throw wpg::InputError("no Python for the plots: set WPG_PYTHON to one with matplotlib (tools/setup makes .venv)");
  }
  return onPath;
}

namespace {

std::string locateDataDirectory() {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error).parent_path();
  if (error) throw wpg::IoError("cannot find wpg's own path (/proc/self/exe): " + error.message());
  if (fs::equivalent(self, WPG_BUILD_DIR, error)) return WPG_SOURCE_DIR;  // the build tree's wpg
  return (self / WPG_DATA_FROM_BIN).lexically_normal().string();
}

}  // namespace

std::string dataDirectory() {
  static const std::string directory = locateDataDirectory();  // where the executable lies: fixed for the process
  return directory;
}

int runCommand(const std::string& command, std::string& output) {
  int pipeEnds[2];
  if (::pipe(pipeEnds) != 0) throw wpg::IoError("cannot run '" + command + "': pipe: " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipeEnds[0]), ::close(pipeEnds[1]);
    throw wpg::IoError("cannot run '" + command + "': fork: " + std::strerror(errno));
  }
  if (pid == 0) {  // the child: its own process group, so that a stop reaches all of it
    ::setpgid(0, 0);
    ::dup2(pipeEnds[1], STDOUT_FILENO);
    ::dup2(pipeEnds[1], STDERR_FILENO);
    ::close(pipeEnds[0]), ::close(pipeEnds[1]);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  ::close(pipeEnds[1]);
  char buffer[4096];
  for (;;) {
    pollfd readable{pipeEnds[0], POLLIN, 0};
    const int ready = ::poll(&readable, 1, 100);
    if (stopRequested()) break;
    if (ready <= 0) continue;  // a time-out, or EINTR from the stop signal
    const ssize_t n = ::read(pipeEnds[0], buffer, sizeof buffer);
    if (n <= 0) break;  // the command closed its output
    output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipeEnds[0]);
  if (stopRequested()) ::kill(-pid, SIGTERM);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  stopIfInterrupted();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace wpg::cli
