// OutputFolder: a run's hold on its -o folder. A second hold on the folder is refused naming
// the holder's pid, the hold ends with the run (its lock file gone, a folder it created and
// left empty gone), a stale lock file of a killed run is taken over, and paths that cannot
// be a folder are refused in words. Holding the lock across processes, SIGKILL included, is
// tested end to end in tests/tools/output_folder_test.cpp.

#include "core/report/output_folder.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/util/input_error.h"
#include "tests/core/file_text.h"

namespace nudge {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("nudge_output_folder_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// The message OutputFolder(dir) refuses `dir` with ("" when it takes it).
std::string RefusalOf(const fs::path& dir) {
  try {
    const OutputFolder held(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFolder, CreatesAMissingFolderAndRemovesItWhenTheRunWroteNothing) {
  const fs::path root = FreshDir("create");
  const fs::path dir = root / "a" / "b";
  {
    const OutputFolder held(dir);
    EXPECT_TRUE(fs::is_directory(dir));
    EXPECT_EQ(test::ReadFileText(dir / OutputFolder::kLockFile), std::to_string(getpid()) + "\n");
    EXPECT_EQ(held.Warning(), "");
  }
  EXPECT_FALSE(fs::exists(root / "a")) << "the folders it created and left empty";
  {
    const OutputFolder held(dir);
    std::ofstream(dir / "report.json") << "{}\n";
  }
  EXPECT_EQ(Entries(dir), (std::set<std::string>{"report.json"})) << "the lock file is removed";
  fs::remove_all(root);
}

TEST(OutputFolder, AnExistingFolderIsLeftAsItWas) {
  const fs::path dir = FreshDir("existing");
  std::ofstream(dir / "notes.txt") << "mine";
  { const OutputFolder held(dir); }
  EXPECT_EQ(Entries(dir), (std::set<std::string>{"notes.txt"}));
  EXPECT_TRUE(fs::is_directory(dir)) << "an empty folder it did not create stays too";
  fs::remove(dir / "notes.txt");
  { const OutputFolder held(dir); }
  EXPECT_TRUE(fs::is_directory(dir));
  fs::remove_all(dir);
}

TEST(OutputFolder, ASecondHoldIsRefusedNamingTheHolderAndTheFolderIsFreeAfterwards) {
  const fs::path dir = FreshDir("second");
  std::optional<OutputFolder> first(std::in_place, dir / "out");
  // flock(2) locks are per open file, so a second hold in this process conflicts as another
  // process's would.
  EXPECT_EQ(RefusalOf(dir / "out"), "--output: " + (dir / "out").string() + " is in use by another nudge run (pid " +
                                        std::to_string(getpid()) + "): wait for it to end, or choose another folder");
  EXPECT_TRUE(fs::exists(dir / "out" / OutputFolder::kLockFile)) << "the refused run removed the holder's lock";
  first.reset();
  EXPECT_EQ(RefusalOf(dir / "out"), "");
  fs::remove_all(dir);
}

TEST(OutputFolder, TheStaleLockFileOfAKilledRunIsTakenOver) {
  const fs::path dir = FreshDir("stale");
  std::ofstream(dir / OutputFolder::kLockFile) << "999999999\n";  // nobody holds it
  {
    const OutputFolder held(dir);
    EXPECT_EQ(test::ReadFileText(dir / OutputFolder::kLockFile), std::to_string(getpid()) + "\n");
  }
  EXPECT_FALSE(fs::exists(dir / OutputFolder::kLockFile));
  fs::remove_all(dir);
}

TEST(OutputFolder, PathsThatCannotBeAFolderAreRefusedInWords) {
  const fs::path dir = FreshDir("refused");
  std::ofstream(dir / "file") << "x";
  EXPECT_EQ(RefusalOf(dir / "file"), "--output: " + (dir / "file").string() + " exists and is not a folder");
  fs::create_symlink(dir / "nowhere", dir / "link");
  const std::string dangling = "--output: " + (dir / "link").string() + " is a symbolic link to " +
                               (dir / "nowhere").string() + ", which does not exist: create that folder, or remove the link";
  EXPECT_EQ(RefusalOf(dir / "link"), dangling);
  EXPECT_EQ(RefusalOf(dir / "link" / "sub"), dangling) << "a dangling link above the folder";
  EXPECT_FALSE(fs::exists(dir / "nowhere"));
  EXPECT_NE(RefusalOf(dir / "file" / "sub").find(dir.string() + "/file/sub"), std::string::npos);
  // A link to a folder is that folder.
  fs::create_directories(dir / "real");
  fs::create_symlink(dir / "real", dir / "to-real");
  EXPECT_EQ(RefusalOf(dir / "to-real"), "");
  EXPECT_EQ(Entries(dir), (std::set<std::string>{"file", "link", "real", "to-real"}));
  EXPECT_TRUE(fs::is_empty(dir / "real"));
  // A lock file that is a symbolic link is not followed.
  fs::create_symlink(dir / "file", dir / "real" / OutputFolder::kLockFile);
  EXPECT_NE(RefusalOf(dir / "real").find("cannot create the lock file"), std::string::npos);
  EXPECT_EQ(test::ReadFileText(dir / "file"), "x");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nudge
