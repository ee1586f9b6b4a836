// ReportFolder: a run's files land together, a later run removes what an earlier one wrote
// and did not write again, files nudge did not write stay and are never replaced, and a
// failed write leaves the folder as it was.

#include "core/report/report_folder.h"
#include "core/util/input_error.h"
#include "tests/core/file_text.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

namespace nudge {
namespace {

namespace fs = std::filesystem;

std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("nudge_report_folder_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ReportFolder, CommitWritesEveryFileAndListsThemInTheManifest) {
  const fs::path dir = FreshDir("commit");
  ReportFolder folder(dir);
  folder.Stage("report.json", "{}\n");
  folder.Stage("path.csv", "x\n");
  folder.Stage("path.csv", "y\n");  // replaces
  folder.Commit();
  EXPECT_EQ(test::ReadFileText(dir / "report.json"), "{}\n");
  EXPECT_EQ(test::ReadFileText(dir / "path.csv"), "y\n");
  EXPECT_EQ(Entries(dir), (std::set<std::string>{"report.json", "path.csv", ".nudge-files"}));
  // report.json is renamed last, and listed last.
  EXPECT_EQ(ReportFolder::ReadManifest(dir), (std::vector<std::string>{"path.csv", "report.json"}));
  fs::remove_all(dir);
}

TEST(ReportFolder, ALaterRunRemovesWhatTheEarlierOneWroteOnlyAndKeepsOtherFiles) {
  const fs::path dir = FreshDir("later");
  {
    ReportFolder first(dir);
    first.Stage("report.json", "1\n");
    first.Stage("path.csv", "1\n");
    first.Stage("path-pin-2.csv", "1\n");
    first.Commit();
    first.Record({dir / "part-pin-2.png", dir / "report.html"});  // listed before written
    std::ofstream(dir / "part-pin-2.png") << "png";
    std::ofstream(dir / "report.html") << "html";
  }
  std::ofstream(dir / "notes.txt") << "the designer's own notes";
  ReportFolder second(dir);
  second.Stage("report.json", "2\n");
  second.Commit();
  EXPECT_EQ(test::ReadFileText(dir / "report.json"), "2\n");
  EXPECT_EQ(Entries(dir), (std::set<std::string>{"report.json", "notes.txt", ".nudge-files"}));
  EXPECT_EQ(test::ReadFileText(dir / "notes.txt"), "the designer's own notes");
  second.Record({dir / "report.html"});
  EXPECT_EQ(ReportFolder::ReadManifest(dir), (std::vector<std::string>{"report.json", "report.html"}));
  fs::remove_all(dir);
}

TEST(ReportFolder, ManifestNamesOutsideTheFolderAreIgnored) {
  const fs::path dir = FreshDir("outside");
  const fs::path victim = dir.parent_path() / "nudge_report_folder_victim.txt";
  std::ofstream(victim) << "keep";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / ".nudge-files") << "# a hand-edited manifest\n../nudge_report_folder_victim.txt\n"
                                      << victim.string() << "\nsub\n.hidden\n";
  std::ofstream(dir / ".hidden") << "h";
  ReportFolder folder(dir);
  folder.Stage("report.json", "{}\n");
  folder.Commit();
  EXPECT_TRUE(fs::exists(victim));
  EXPECT_TRUE(fs::is_directory(dir / "sub"));
  EXPECT_TRUE(fs::exists(dir / ".hidden"));
  fs::remove(victim);
  fs::remove_all(dir);
}

TEST(ReportFolder, AFailedWriteLeavesTheEarlierRunAndNoTemporary) {
  const fs::path dir = FreshDir("failed");
  {
    ReportFolder first(dir);
    first.Stage("report.json", "old\n");
    first.Stage("path.csv", "old\n");
    first.Commit();
  }
  const std::set<std::string> before = Entries(dir);
  ReportFolder second(dir);
  second.Stage("report.json", "new\n");
  second.Stage("path.csv", "new\n");
  second.Stage(std::string(250, 'x') + ".csv", "too long a name\n");  // ENAMETOOLONG
  EXPECT_THROW(second.Commit(), fs::filesystem_error);
  EXPECT_EQ(test::ReadFileText(dir / "report.json"), "old\n");
  EXPECT_EQ(test::ReadFileText(dir / "path.csv"), "old\n");
  EXPECT_EQ(Entries(dir), before);
  fs::remove_all(dir);
}

/// The message of the InputError `f` throws ("" when it throws none).
template <typename F>
std::string RefusalOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReportFolder, AFileNudgeDidNotWriteIsRefusedNamingItAndLeftAsItWas) {
  const fs::path dir = FreshDir("foreign");
  std::ofstream(dir / "report.html") << "my own page";
  const std::set<std::string> before = Entries(dir);
  ReportFolder folder(dir);
  EXPECT_EQ(RefusalOf([&] { folder.Claim({"report.json", "path.csv"}); }), "");
  const std::string said = RefusalOf([&] { folder.Claim({"report.json", "report.html"}); });
  EXPECT_EQ(said, "--output: " + (dir / "report.html").string() + " exists and nudge did not write it (it is not in " +
                      (dir / ".nudge-files").string() + "): move it away, or choose another folder");
  // Commit checks every staged file before it writes any.
  folder.Stage("report.json", "{}\n");
  folder.Stage("report.html", "nudge's page");
  EXPECT_NE(RefusalOf([&] { folder.Commit(); }).find("report.html exists and nudge did not write it"),
            std::string::npos);
  EXPECT_EQ(Entries(dir), before);
  EXPECT_EQ(test::ReadFileText(dir / "report.html"), "my own page");
  fs::remove_all(dir);
}

TEST(ReportFolder, AFileListedInTheManifestIsNudgesAndAPictureIsCheckedBeforeItIsWritten) {
  const fs::path dir = FreshDir("listed");
  {
    ReportFolder first(dir);
    first.Stage("report.json", "1\n");
    first.Commit();
    first.Record({dir / "report.html"});
    std::ofstream(dir / "report.html") << "page 1";
  }
  std::ofstream(dir / "overview.png") << "the user's picture";
  fs::create_directories(dir / "closeup-pin.png");  // a folder where a picture would go
  ReportFolder second(dir);
  EXPECT_EQ(RefusalOf([&] { second.Claim({"report.json", "report.html"}); }), "");
  second.Stage("report.json", "2\n");
  second.Commit();
  EXPECT_NE(RefusalOf([&] { second.Record({dir / "overview.png"}); }).find("overview.png exists"), std::string::npos);
  EXPECT_NE(RefusalOf([&] { second.Record({dir / "closeup-pin.png"}); }).find("closeup-pin.png exists"),
            std::string::npos);
  EXPECT_EQ(RefusalOf([&] { second.Record({dir / "report.html"}); }), "");
  EXPECT_EQ(ReportFolder::ReadManifest(dir), (std::vector<std::string>{"report.json", "report.html"}));
  EXPECT_EQ(test::ReadFileText(dir / "overview.png"), "the user's picture");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nudge
