// SIGTERM while the penetration-depth pass decomposes a big part (issue 21: a plan of a
// big assembly with the pass on did not stop on SIGTERM): the decomposition of a part of
// 100,000 triangles takes seconds, and the signal ends it within the same second as every
// other long step (tests/tools/signal_test.cpp), with exit code 130, a complete report
// marked interrupted, and no temporary file.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include <unistd.h>

#include "tests/tools/long_scenes.h"
#include "tests/tools/nudge_process.h"
#include "tools/bench/load_measurement.h"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using nudge::test::FreshScratch;
using nudge::test::NudgeProcess;
using nudge::test::ReadFileText;
using nudge::test::RunResult;
using nudge::test::TestTimeFactor;

/// User and system CPU seconds of process `pid` so far (/proc/PID/stat), 0 when unknown.
double ProcessCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');  // after the command name, which may hold spaces
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int k = 3; k <= 15 && fields >> field; ++k)  // utime and stime are fields 14 and 15
    if (k >= 14) ticks += std::stod(field);
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

TEST(InterruptDuringTheDepthPass, EndsWithinASecond) {
  const fs::path dir = FreshScratch("signal_depth_pass");
  const fs::path out = dir / "out";
  // A ball of 100,000 triangles (radius 10, play 12) across the straight path of a small
  // cube: the search pushes it aside at once, and the pass (the zeroing's escape
  // directions first) must decompose it.
  const std::size_t triangles = nudge::bench::WriteSphereStl(dir / "ball.stl", 51, 1000, 10.0);
  ASSERT_EQ(triangles, 100000u);
  nudge::test::WriteBoxStl(dir / "cube.stl", 0.5, 0.5, 0.5);
  std::ofstream(dir / "scene.yaml") << "format: 1\nunits: mm\nrobot:\n  name: cube\n  mesh: cube.stl\n"
                                       "  start: {position: [0, 0, -40]}\n  goal: {position: [0, 0, 40]}\n"
                                       "parts:\n  - {name: ball, mesh: ball.stl, play: 12}\n";
  NudgeProcess process({"plan", (dir / "scene.yaml").string(), "--time-limit", "600", "--seed", "1",
                        "--no-pictures", "-o", out.string()},
                       dir);
  ASSERT_TRUE(process.Running());
  for (int i = 0; i < 1200 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(out)) << "nudge plan never created its output folder";
  // The trees take a few tenths of a second of CPU, the decomposition seconds: the signal
  // goes once the process has worked for 1.5 s of CPU (of its own: mesh files are read in
  // children), however loaded the machine.
  for (int i = 0; i < 1200 && ProcessCpuSeconds(process.Pid()) < 1.5; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const double sent_at = process.Elapsed();
  ASSERT_TRUE(process.Signal(SIGTERM));
  const RunResult r = process.Wait(60.0);
  SCOPED_TRACE("stdout:\n" + r.out + "\nstderr:\n" + r.err);
  ASSERT_TRUE(r.exited) << r.Describe();
  const json report = json::parse(ReadFileText(out / "report.json"), nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "report.json is not complete JSON";
  if (report.value("message", std::string()).find("building the collision structures") != std::string::npos)
    GTEST_SKIP() << "the signal arrived while the trees were still built: not the depth pass";
  EXPECT_EQ(r.exit_code, 130);
  EXPECT_LE(r.seconds - sent_at, (1.0 + 0.5) * TestTimeFactor()) << "from the signal to the exit";
  EXPECT_EQ(report.value("status", std::string()), "interrupted") << report.dump();
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "temporary file left: " << e.path();
  fs::remove_all(dir);
}

}  // namespace
