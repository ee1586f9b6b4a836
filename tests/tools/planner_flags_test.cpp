// The planner's command-line options (tools/nudge/planner_flags.h) through the built
// executable: every numeric option refuses NaN, infinity and out-of-range values as a
// parse error (exit code 2, the message naming the option, no output folder written),
// never an abort later in the planner; --max-nodes stops the search with status
// node_limit (exit code 1). Iteration limits and fixed seeds only.


#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/nudge_process.h"

namespace {

namespace fs = std::filesystem;
using nudge::test::BundledScene;
using nudge::test::FreshScratch;
using nudge::test::ReadFileText;

using Outcome = nudge::test::RunResult;
using nudge::test::RunNudge;

struct BadFlag {
  std::string option;
  std::string value;
};

TEST(PlannerFlags, BadNumbersAreParseErrorsNamingTheOption) {
  const std::vector<BadFlag> cases = {
      {"--goal-bias", "1.5"},        {"--goal-bias", "-0.1"},       {"--goal-bias", "nan"},
      {"--goal-bias", "inf"},        {"--obstacle-weight", "0"},    {"--obstacle-weight", "-1"},
      {"--obstacle-weight", "nan"},  {"--obstacle-weight", "inf"},  {"--resolution", "0"},
      {"--resolution", "-0.5"},      {"--resolution", "nan"},       {"--resolution", "inf"},
      {"--range", "0"},              {"--range", "nan"},            {"--range", "-inf"},
      {"--time-limit", "-1"},        {"--time-limit", "nan"},       {"--time-limit", "inf"},
      {"--threads", "0"},            {"--threads", "nan"},          {"--threads", "1.5"},
      {"--seed", "-3"},              {"--seed", "nan"},             {"--max-iterations", "0"},
      {"--max-iterations", "inf"},   {"--max-nodes", "0"},          {"--max-nodes", "-5"},
      {"--max-nodes", "1e3"},        {"--max-nodes", "nan"},
      // Beyond the ranges of core/scene/input_ranges.h (huge but finite values aborted the planner).
      {"--obstacle-weight", "1e160"}, {"--obstacle-weight", "1.1e12"}, {"--obstacle-weight", "9e-13"},
      {"--time-limit", "1e300"},     {"--range", "1e300"},          {"--resolution", "1e-400"},
      {"--goal-bias", "1e-400"},     {"--threads", "257"},          {"--threads", "100000"},
      {"--seed", "18446744073709551616"}, {"--max-iterations", "18446744073709551616"},
  };
  const fs::path dir = FreshScratch("bad");
  for (const BadFlag& c : cases) {
    SCOPED_TRACE(c.option + " " + c.value);
    const fs::path out = dir / "out";
    fs::remove_all(out);
    // "--option=value": a value starting with '-' is not taken for an option.
    const Outcome r = RunNudge("plan " + BundledScene("pins-1") + " -o " + out.string() + " --max-iterations 10 " +
                              c.option + "=" + c.value,
                          dir);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(c.option), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written on a parse error";
  }
  fs::remove_all(dir);
}

TEST(PlannerFlags, BoundaryValuesAreAccepted) {
  const fs::path dir = FreshScratch("edges");
  const fs::path out = dir / "out";
  // Goal bias 0 and 1 are probabilities; weights and seeds may reach their range's ends.
  // (No --seed in the common flags: the default is 1, and one option may be given once.)
  for (const std::string flags : {"--goal-bias 0", "--goal-bias 1", "--obstacle-weight 1e-12",
                                  "--obstacle-weight 1e12", "--seed 18446744073709551615"}) {
    SCOPED_TRACE(flags);
    const Outcome r = RunNudge("plan " + BundledScene("pins-1") + " -o " + out.string() +
                              " --no-pictures --max-iterations 2000 --time-limit 0 " + flags,
                          dir);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.out << r.err;
    EXPECT_TRUE(fs::exists(out / "report.json"));
  }
  fs::remove_all(dir);
}

// pins-2 is not solved by its first few nodes: with --max-nodes 5 the search stops with
// node_limit, written to the report and given the exit code of an unsolved run.
TEST(PlannerFlags, MaxNodesStopsWithNodeLimit) {
  const fs::path dir = FreshScratch("max_nodes");
  const fs::path out = dir / "out";
  const Outcome r = RunNudge("plan " + BundledScene("rotate-slot") + " -o " + out.string() +
                            " --no-pictures --seed 1 --max-iterations 100000 --time-limit 0 --max-nodes 5",
                        dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(ReadFileText(out / "report.json"));
  EXPECT_EQ(report["status"], "node_limit");
  EXPECT_EQ(report["planner"]["max_nodes"], 5);
  EXPECT_GE(report["nodes"].get<int>(), 5);
  EXPECT_LT(report["iterations"].get<int>(), 100000);
  EXPECT_TRUE(report["path"].empty());
  fs::remove_all(dir);
}

}  // namespace
