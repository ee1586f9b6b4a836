// WriteFileAtomically: the file holds exactly the text, replaces an old one, leaves no
// temporary behind, and fails loudly without touching anything when the folder is missing.

#include "core/util/atomic_file.h"
#include "tests/core/file_text.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace nudge {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, WritesReplacesAndCleansUp) {
  const fs::path dir = fs::temp_directory_path() / "nudge_atomic_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "report.json";
  WriteFileAtomically(file, "first\n");
  EXPECT_EQ(test::ReadFileText(file), "first\n");
  const std::string big(1 << 20, 'x');
  WriteFileAtomically(file, big);
  EXPECT_EQ(test::ReadFileText(file), big);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "report.json");
  }
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingFolderThrowsNamingTheFile) {
  const fs::path file = fs::temp_directory_path() / "nudge_no_such_folder" / "report.json";
  fs::remove_all(file.parent_path());
  try {
    WriteFileAtomically(file, "x");
    FAIL() << "no exception";
  } catch (const fs::filesystem_error& e) {
    EXPECT_NE(std::string(e.what()).find("report.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file.parent_path()));
}

}  // namespace
}  // namespace nudge
