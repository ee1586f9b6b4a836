// Scene files git cannot hold, made at run time (the rest of the bad-input corpus is
// tests/data/bad, see bad_input_test.cpp): a scene that is /dev/zero (it used to abort
// with bad_alloc), a FIFO (it blocked, and ignored the first SIGINT), a .cfg FIFO, and a
// sparse scene file above the 64 MiB cap. Each run of the real `nudge` exits 2 promptly
// with a message naming the file and what it is, and creates no -o folder.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nudge::test::FreshScratch;
using nudge::test::RunNudgeArgs;
using nudge::test::RunResult;

void ExpectRefused(const fs::path& scene, const fs::path& scratch, const std::string& why) {
  const fs::path out = scratch / "out";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", scene.string()},
        std::vector<std::string>{"plan", scene.string(), "-o", out.string()}}) {
    const RunResult r = RunNudgeArgs(args, scratch, 30.0);
    SCOPED_TRACE("nudge " + args[0] + " " + scene.string() + "\n" + r.err);
    ASSERT_TRUE(r.exited) << r.Describe();
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(scene.string() + ": " + why), std::string::npos);
    EXPECT_FALSE(fs::exists(out)) << "the output folder was created";
  }
}

TEST(SpecialInput, ASceneThatIsDevZeroIsRefused) {
  const fs::path dir = FreshScratch("special_zero");
  fs::create_symlink("/dev/zero", dir / "scene.yaml");
  ExpectRefused(dir / "scene.yaml", dir,
                "cannot read scene file: it is a character device, not a regular file");
}

TEST(SpecialInput, AFifoSceneOrCfgIsRefusedWithoutBlocking) {
  const fs::path dir = FreshScratch("special_fifo");
  for (const char* name : {"scene.yaml", "problem.cfg"}) {
    ASSERT_EQ(::mkfifo((dir / name).c_str(), 0600), 0);
    const std::string kind = std::string(name) == "problem.cfg" ? "OMPL.app problem file" : "scene file";
    ExpectRefused(dir / name, dir, "cannot read " + kind + ": it is a FIFO (named pipe), not a regular file");
  }
}

TEST(SpecialInput, ASceneFileAboveTheCapIsRefusedFromItsSize) {
  const fs::path dir = FreshScratch("special_huge");
  std::ofstream(dir / "scene.yaml") << "format: 1\n";
  fs::resize_file(dir / "scene.yaml", (std::uintmax_t{64} << 20) + 1);  // sparse: no disk used
  ExpectRefused(dir / "scene.yaml", dir,
                "cannot read scene file: it holds 67108865 bytes, more than the 64 MiB a scene file "
                "may hold");
}

}  // namespace
