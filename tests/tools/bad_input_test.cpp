// The bad-input corpus (tests/data/bad/<case>/, written by tests/data/bad/make_cases.py;
// its docstring gives the case.txt format): every case runs the real `nudge` executable
// and must exit with the case's code, print a message naming the file (and the line, key
// or part where there is one), not crash (an exit, not a signal: under tools/sanitize an
// ASan or UBSan report aborts, so it fails here too), not hang (a timeout), and leave
// nothing behind: an -o folder that did not exist still does not, and one that held an
// earlier report is left byte for byte as it was.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nudge::test::FolderSnapshot;
using nudge::test::FreshScratch;
using nudge::test::RunNudgeArgs;
using nudge::test::RunResult;

fs::path CorpusDir() { return fs::path(NUDGE_TEST_DATA_DIR) / "bad"; }

struct BadCase {
  std::string name;
  std::string what;
  std::vector<std::string> runs;
  int exit_code = -1;
  std::vector<std::string> messages;
  std::string requires_command;
};

BadCase ReadCase(const std::string& name) {
  BadCase c;
  c.name = name;
  std::istringstream in(nudge::test::ReadFileText(CorpusDir() / name / "case.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) == 0) {
      c.what = line.substr(2);
      continue;
    }
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    if (key == "run")
      c.runs.push_back(value);
    else if (key == "exit")
      c.exit_code = std::stoi(value);
    else if (key == "message")
      c.messages.push_back(value);
    else if (key == "requires")
      c.requires_command = value;
  }
  return c;
}

std::vector<std::string> CaseNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(CorpusDir(), ec))
    if (e.is_directory() && e.path().filename().string()[0] != '_' &&
        fs::exists(e.path() / "case.txt"))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string Substitute(std::string text, const std::string& placeholder, const std::string& value) {
  for (std::size_t at = 0; (at = text.find(placeholder, at)) != std::string::npos;
       at += value.size())
    text.replace(at, placeholder.size(), value);
  return text;
}

/// The run's arguments: split on spaces first, then placeholders replaced, so paths with
/// spaces stay one argument.
std::vector<std::string> Arguments(const std::string& run, const fs::path& case_dir,
                                   const fs::path& out) {
  std::vector<std::string> args;
  std::istringstream words(run);
  for (std::string w; words >> w;) {
    w = Substitute(w, "{dir}", case_dir.string());
    w = Substitute(w, "{out}", out.string());
    w = Substitute(w, "{meshes}", (CorpusDir() / "_meshes").string());
    w = Substitute(w, "{models}", std::string(NUDGE_SOURCE_DIR) + "/models");
    args.push_back(w);
  }
  return args;
}

/// The case folder the runs use: the corpus folder itself, or, for a case with a
/// symlinks.txt (lines `NAME -> TARGET`: symbolic links, which not every git checkout
/// keeps), a copy of it in `scratch` holding those links, beside a copy of _meshes/.
fs::path CaseFolder(const std::string& name, const fs::path& scratch) {
  const fs::path source = CorpusDir() / name;
  if (!fs::exists(source / "symlinks.txt")) return source;
  const fs::path copy = scratch / "corpus" / name;
  fs::create_directories(copy);
  fs::copy(source, copy, fs::copy_options::recursive);
  fs::copy(CorpusDir() / "_meshes", scratch / "corpus" / "_meshes", fs::copy_options::recursive);
  std::istringstream links(nudge::test::ReadFileText(source / "symlinks.txt"));
  for (std::string line; std::getline(links, line);) {
    const auto arrow = line.find(" -> ");
    if (arrow == std::string::npos) continue;
    fs::create_symlink(line.substr(arrow + 4), copy / line.substr(0, arrow));
  }
  return copy;
}

class BadInput : public testing::TestWithParam<std::string> {};

TEST_P(BadInput, ExitsWithItsCodeAndMessageAndLeavesNothing) {
  const BadCase c = ReadCase(GetParam());
  ASSERT_FALSE(c.runs.empty()) << c.name << "/case.txt has no run: line";
  ASSERT_GE(c.exit_code, 0) << c.name << "/case.txt has no exit: line";
  ASSERT_FALSE(c.messages.empty()) << c.name << "/case.txt has no message: line";
  if (!c.requires_command.empty() && !nudge::test::NudgeHasCommand(c.requires_command))
    GTEST_SKIP() << "`nudge " << c.requires_command << "` does not exist in this build yet, so "
                 << c.name << " (" << c.what << ") cannot run; it runs once the command exists";

  const fs::path scratch = FreshScratch("bad_" + c.name);
  const fs::path case_dir = CaseFolder(c.name, scratch);
  std::vector<std::string> messages;
  for (const std::string& m : c.messages)
    messages.push_back(Substitute(m, "{dir}", case_dir.string()));
  for (const std::string& run : c.runs) {
    const bool writes = run.find("{out}") != std::string::npos;
    // Twice when the run names an output folder: absent before, and holding an old report.
    for (int variant = 0; variant < (writes ? 2 : 1); ++variant) {
      const fs::path out = scratch / (variant == 0 ? "absent" : "existing");
      if (variant == 1) {
        fs::create_directories(out / "pictures");
        std::ofstream(out / "report.json")
            << "{\"status\": \"solved\", \"note\": \"old report\"}\n";
        std::ofstream(out / "path.csv") << "t,x,y,z\n0,1,2,3\n";
        // The earlier run's manifest: files it does not list would be a user's, which
        // nudge refuses to replace (core/report/report_folder.h).
        std::ofstream(out / ".nudge-files") << "report.json\npath.csv\n";
        std::ofstream(out / "pictures" / "start.png") << "not really a png";
      }
      const auto before = FolderSnapshot(out);
      const fs::path logs = scratch / ("logs" + std::to_string(variant));
      fs::create_directories(logs);
      const RunResult r = RunNudgeArgs(Arguments(run, case_dir, out), logs, 60.0);
      const std::string said = r.out + r.err;
      SCOPED_TRACE(c.name + " (" + c.what + "): nudge " + run + (variant ? " [existing -o]" : "") +
                   "\noutput:\n" + said);
      ASSERT_TRUE(r.exited) << r.Describe();
      EXPECT_EQ(r.exit_code, c.exit_code);
      for (const std::string& message : messages)
        EXPECT_NE(said.find(message), std::string::npos)
            << "expected the message to contain: " << message;
      if (c.exit_code == 2) {
        // Bad input: a short error on stderr (the message, perhaps a usage hint), no report.
        for (const std::string& message : messages)
          EXPECT_NE(r.err.find(message), std::string::npos) << "the message is not on stderr";
        EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << "stderr:\n" << r.err;
        if (variant == 0) {
          EXPECT_FALSE(fs::exists(out)) << "the output folder was created";
        }
        if (variant == 1) {
          EXPECT_EQ(FolderSnapshot(out), before) << "the existing report folder changed";
        }
      }
    }
  }
  fs::remove_all(scratch);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(CaseNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(BadInputCorpus, HasAtLeastFortyCasesCoveringEveryInput) {
  const auto names = CaseNames();
  EXPECT_GE(names.size(), 40u);
  auto count = [&](const std::string& prefix) {
    return std::count_if(names.begin(), names.end(),
                         [&](const std::string& n) { return n.rfind(prefix, 0) == 0; });
  };
  EXPECT_GE(count("mesh_"), 7);
  EXPECT_GE(count("cfg_"), 5);
  EXPECT_GE(count("cli_"), 8);
  EXPECT_GE(count("cli_shard_"), 3);
  EXPECT_GE(names.size() - count("mesh_") - count("cfg_") - count("cli_"), 30u)
      << "scene-file cases";
}

}  // namespace
