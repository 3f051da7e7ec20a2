// Outputs made whole or not at all (output_files.h): what a failing writer leaves, what a
// finished one leaves, and the checks before a run.

#include "wpg/sim/output_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "wpg/error.h"

namespace wpg::sim {
namespace {

namespace fs = std::filesystem;

std::string freshDirectory(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

TEST(OutputFiles, WriteAtomicallyLeavesTheWholeFileOrNothing) {
  const std::string dir = freshDirectory("wpg_output_files_atomic");
  const std::string path = dir + "/out.csv";
  writeAtomically(path, [](std::ostream& out) { out << "a,b\n1,2\n"; });
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "a,b\n1,2\n");
  EXPECT_FALSE(fs::exists(path + kPartialSuffix));

  // A writer that fails halfway: the old file stays as it was, no partial file is left.
  EXPECT_THROW(writeAtomically(path,
                               [](std::ostream& out) {
                                 out << "half";
                                 throw std::runtime_error("the writer failed");
                               }),
               std::runtime_error);
  std::ifstream again(path);
  std::stringstream kept;
  kept << again.rdbuf();
  EXPECT_EQ(kept.str(), "a,b\n1,2\n");
  EXPECT_FALSE(fs::exists(path + kPartialSuffix));

  // A directory that is gone: an I/O error naming the file.
  try {
    writeAtomically(dir + "/gone/out.csv", [](std::ostream& out) { out << "x"; });
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("gone/out.csv: cannot open for writing"), std::string::npos) << e.what();
  }
}

TEST(OutputFiles, ChecksBeforeARunAreInputErrors) {
  const std::string dir = freshDirectory("wpg_output_files_checks");
  EXPECT_THROW(checkWritable(dir + "/no/such/out.csv"), InputError);
  EXPECT_THROW(checkWritable(dir), InputError) << "a directory, not a file name";
  EXPECT_NO_THROW(checkWritable(dir + "/out.csv"));
  EXPECT_FALSE(fs::exists(dir + "/out.csv" + kPartialSuffix)) << "the probe is removed";
  fs::create_directories(dir + "/full");
  std::ofstream(dir + "/full/x") << "x";
  EXPECT_THROW(stagingDirectoryFor(dir + "/full"), InputError) << "a directory with contents";
  const std::string staging = stagingDirectoryFor(dir + "/report/");
  EXPECT_EQ(staging, dir + "/report" + kPartialSuffix);
  createStagingDirectory(staging);
  std::ofstream(staging + "/index.html") << "<html>";
  commitStagingDirectory(staging, dir + "/report");
  EXPECT_TRUE(fs::exists(dir + "/report/index.html"));
  EXPECT_FALSE(fs::exists(staging));
}

TEST(OutputFiles, ShellQuoting) {
  EXPECT_EQ(shellQuoted("plain"), "'plain'");
  EXPECT_EQ(shellQuoted("it's"), "'it'\\''s'");
  EXPECT_EQ(findOnPath("no-such-program-wpg"), "");
  EXPECT_FALSE(findOnPath("sh").empty());
}

}  // namespace
}  // namespace wpg::sim
