#pragma once
// Outputs made whole or not at all, and the external programs that make some of them. Every file
// and directory is built under NAME.partial and renamed to NAME when complete, so a failure or an
// interruption leaves nothing under a final name.

#include <fstream>
#include <functional>
#include <ostream>
#include <string>

namespace wpg::sim {

/// The suffix of every output under construction (files and directories): "out.csv.partial"
/// becomes "out.csv" when it is complete; one suffix for the whole project.
inline constexpr const char* kPartialSuffix = ".partial";

/// Throws InputError unless a file can be created next to `path` (its directory exists and is
/// writable; IoError when the system refuses) — checked before a long run, not after it.
void checkWritable(const std::string& path);

/// Replaces `path` by what `write` puts into PATH.partial, only if `write` and the stream succeed;
/// IoError naming `path` otherwise (a full disk, a directory gone), with the partial file removed.
void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// A file written as it goes and made whole at the end: the stream writes PATH.partial, commit()
/// renames it to PATH (IoError naming `path` if the stream failed, a full disk, and the partial
/// file removed); destroyed uncommitted (an error, an interruption), it removes the partial file.
class PartialFile {
 public:
  explicit PartialFile(std::string path);
  ~PartialFile();
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;
  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  /// IoError naming `path` if a write has failed (checked as the run goes, not only at its end).
  void check() const;
  void commit();

 private:
  std::string path_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Output directories made whole or not at all: `directory` must not exist or be empty; the
/// contents go to the sibling staging directory DIR.partial, which is renamed to DIR at the end.
/// stagingDirectoryFor checks (InputError naming the problem) and returns the staging path
/// without creating it; createStagingDirectory makes it empty (replacing a leftover);
/// commitStagingDirectory moves it into place.
std::string stagingDirectoryFor(const std::string& directory);
void createStagingDirectory(const std::string& staging);
void commitStagingDirectory(const std::string& staging, const std::string& directory);

/// The full path of `program` on PATH, or "" if there is none.
std::string findOnPath(const std::string& program);

/// `s` in single quotes for /bin/sh (a ' inside becomes '\'').
std::string shellQuoted(const std::string& s);

}  // namespace wpg::sim
