#include "wpg/sim/output_files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "wpg/error.h"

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

PartialFile::PartialFile(std::string path) : path_(std::move(path)), out_(path_ + kPartialSuffix) {
  if (!out_) throw IoError(path_ + ": cannot open for writing (" + std::strerror(errno) + ")");
}

PartialFile::~PartialFile() {
  if (committed_) return;
  out_.close();
  std::remove((path_ + kPartialSuffix).c_str());
}

void PartialFile::check() const {
  if (!out_) throw IoError(path_ + ": error while writing (" + std::strerror(errno) + ")");
}

void PartialFile::commit() {
  const std::string temporary = path_ + kPartialSuffix;
  out_.flush();
  check();
  out_.close();
  if (!out_ || std::rename(temporary.c_str(), path_.c_str()) != 0) {
    throw IoError(path_ + ": cannot write (" + std::strerror(errno) + ")");
  }
  committed_ = true;
}

void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  PartialFile file(path);  // removes PATH.partial if write or commit throws
  write(file.stream());
  file.commit();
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

}  // namespace wpg::sim
