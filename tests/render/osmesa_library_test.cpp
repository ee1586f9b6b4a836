// render/osmesa_library.h: OSMesa is loaded when the first picture is drawn, not at start.

#include "render/osmesa_library.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/tools/nudge_process.h"

namespace nudge::render {
namespace {

namespace fs = std::filesystem;

bool ProcessMapsMention(const std::string& text) {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

TEST(OsmesaLibrary, LoadsWithEveryFunctionTheRendererCalls) {
  const OsmesaLibrary& f = Osmesa();
  EXPECT_NE(f.create_context_attribs, nullptr);
  EXPECT_NE(f.destroy_context, nullptr);
  EXPECT_NE(f.make_current, nullptr);
  ASSERT_NE(f.get_proc_address, nullptr);
  EXPECT_NE(f.get_proc_address("glDrawArrays"), nullptr);
  EXPECT_TRUE(ProcessMapsMention("libOSMesa")) << "loaded, so mapped into this process";
  EXPECT_EQ(&Osmesa(), &f) << "loaded once";
}

/// The dynamic loader's account of the files a nudge run opened (LD_DEBUG=files).
nudge::test::RunResult RunNudgeTracingLoads(const std::string& words, const fs::path& scratch) {
  setenv("LD_DEBUG", "files", 1);
  nudge::test::RunResult r = nudge::test::RunNudge(words, scratch, 120.0);
  unsetenv("LD_DEBUG");
  return r;
}

TEST(OsmesaLibrary, NudgeLoadsItOnlyToDrawAPicture) {
  const fs::path dir = nudge::test::FreshScratch("osmesa_on_demand");
  const std::string scene = nudge::test::BundledScene("pins-1");
  const nudge::test::RunResult check = RunNudgeTracingLoads("check " + scene, dir);
  ASSERT_TRUE(check.exited && check.exit_code == 0) << check.Describe() << check.err;
  ASSERT_NE(check.err.find("file=libyaml-cpp"), std::string::npos)
      << "the loader's trace is missing, so the check below would prove nothing:\n" << check.err;
  EXPECT_EQ(check.err.find("libOSMesa"), std::string::npos) << "`nudge check` loaded OSMesa";
  EXPECT_EQ(check.err.find("libLLVM"), std::string::npos) << "`nudge check` loaded LLVM";

  const fs::path png = dir / "start.png";
  const nudge::test::RunResult render =
      RunNudgeTracingLoads("render " + scene + " -o " + png.string() + " --width 64 --height 48", dir);
  ASSERT_TRUE(render.exited && render.exit_code == 0) << render.Describe() << render.err;
  EXPECT_NE(render.err.find("libOSMesa"), std::string::npos) << "`nudge render` drew without OSMesa?";
  EXPECT_GT(fs::file_size(png), 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nudge::render
