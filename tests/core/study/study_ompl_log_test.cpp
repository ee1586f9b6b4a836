// The OMPL benchmark log writer against the log file grammar documented by OMPL ("How to
// benchmark planners", section "The benchmark logfile format", OMPL 1.5; EBNF there). The
// checker below is written from that EBNF, not from the writer: it accepts exactly the
// documented productions (optional parts included) and checks the counts the document
// says a reader assumes (k planners, n properties, m runs with n fields each).

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/study/study_grid.h"
#include "core/study/study_ompl_log.h"
#include "core/study/study_spec.h"

namespace nudge {
namespace {

/// What the checker found (or the first violation).
struct LogCheck {
  bool ok = false;
  std::string error;
  int planners = 0;
  std::vector<std::string> planner_names;
  std::vector<int> runs;  ///< per planner
  std::vector<std::vector<std::string>> properties;  ///< per planner, "name TYPE"
  std::vector<std::vector<std::vector<std::string>>> data;  ///< per planner, per run
};

class Lines {
 public:
  explicit Lines(const std::string& text) {
    std::size_t begin = 0;
    while (begin < text.size()) {
      const std::size_t end = text.find('\n', begin);
      if (end == std::string::npos) {
        lines_.push_back(text.substr(begin));
        unterminated_ = true;
        break;
      }
      lines_.push_back(text.substr(begin, end - begin));
      begin = end + 1;
    }
  }
  bool AtEnd() const { return i_ >= lines_.size(); }
  const std::string& Peek() const { return lines_[i_]; }
  std::string Next() { return AtEnd() ? std::string() : lines_[i_++]; }
  std::size_t Number() const { return i_; }
  bool unterminated() const { return unterminated_; }

 private:
  std::vector<std::string> lines_;
  std::size_t i_ = 0;
  bool unterminated_ = false;
};

const std::regex kInt(R"(-?[0-9]+)");
const std::regex kFloat(R"(-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?)");
const std::regex kNoSpace(R"(\S+)");

bool Matches(const std::string& s, const std::regex& r) { return std::regex_match(s, r); }

/// `line` is `<int-or-float> suffix`; sets value.
bool CountLine(const std::string& line, const std::string& suffix, const std::regex& number, std::string* value) {
  if (line.size() <= suffix.size() || line.compare(line.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  const std::string v = line.substr(0, line.size() - suffix.size());
  if (!Matches(v, number)) return false;
  if (value) *value = v;
  return true;
}

LogCheck CheckOmplLog(const std::string& text) {
  LogCheck c;
  Lines in(text);
  auto fail = [&](const std::string& what) {
    c.ok = false;
    c.error = "line " + std::to_string(in.Number()) + ": " + what;
    return c;
  };
  if (in.unterminated()) return fail("the last line has no EOL");
  // preamble ::= [version] experiment [exp_property_count exp_properties] hostname date setup
  //              [cpuinfo] random_seed time_limit memory_limit [num_runs] total_time
  //              [num_enums enums] num_planners;
  static const std::regex version(R"(\S+ version \S+)");
  if (!in.AtEnd() && Matches(in.Peek(), version)) in.Next();
  {
    const std::string l = in.Next();
    if (l.rfind("Experiment ", 0) != 0 || !Matches(l.substr(11), kNoSpace)) return fail("expected experiment");
  }
  std::string n;
  if (!in.AtEnd() && CountLine(in.Peek(), " experiment properties", kInt, &n)) {
    in.Next();
    static const std::regex prop(R"(.+ (BOOLEAN|INTEGER|REAL) ?= ?\S+)");
    for (int k = 0; k < std::stoi(n); ++k)
      if (!Matches(in.Next(), prop)) return fail("expected exp_property");
  }
  {
    const std::string l = in.Next();
    if (l.rfind("Running on ", 0) != 0 || !Matches(l.substr(11), kNoSpace)) return fail("expected hostname");
  }
  {
    const std::string l = in.Next();
    if (l.rfind("Starting at ", 0) != 0 || !Matches(l.substr(12), kNoSpace)) return fail("expected date");
  }
  auto multi_line = [&]() -> bool {
    if (in.Next() != "<<<|") return false;
    int strings = 0;
    while (!in.AtEnd() && in.Peek() != "|>>>") {
      in.Next();
      ++strings;
    }
    return in.Next() == "|>>>" && strings >= 1;
  };
  if (!multi_line()) return fail("expected setup multi_line_string");
  if (!in.AtEnd() && in.Peek() == "<<<|" && !multi_line()) return fail("bad cpuinfo");
  if (!CountLine(in.Next(), " is the random seed", kInt, nullptr)) return fail("expected random_seed");
  if (!CountLine(in.Next(), " seconds per run", kFloat, nullptr)) return fail("expected time_limit");
  if (!CountLine(in.Next(), " MB per run", kFloat, nullptr)) return fail("expected memory_limit");
  if (!in.AtEnd() && CountLine(in.Peek(), " runs per planner", kInt, nullptr)) in.Next();
  if (!CountLine(in.Next(), " seconds spent to collect the data", kFloat, nullptr)) return fail("expected total_time");
  if (!in.AtEnd() && CountLine(in.Peek(), " enum type", kFloat, &n)) {
    in.Next();
    static const std::regex e(R"([^|\s]+(\|[^|]+)+)");
    for (int k = 0; k < std::stoi(n); ++k)
      if (!Matches(in.Next(), e)) return fail("expected enum");
  }
  if (!CountLine(in.Next(), " planners", kInt, &n)) return fail("expected num_planners");
  const int planners = std::stoi(n);
  // planner_data ::= planner_name EOL int " common properties" EOL planner_properties
  //   int " properties for each run" EOL run_properties int " runs" EOL run_measurements
  //   [progress ...] "." EOL;
  static const std::regex planner_property(R"(.+ = .*)");
  static const std::regex property(R"((.+) (BOOLEAN|INTEGER|REAL))");
  for (int p = 0; p < planners; ++p) {
    const std::string name = in.Next();
    if (!Matches(name, kNoSpace)) return fail("expected planner_name");
    c.planner_names.push_back(name);
    if (!CountLine(in.Next(), " common properties", kInt, &n)) return fail("expected common properties count");
    for (int k = 0; k < std::stoi(n); ++k)
      if (!Matches(in.Next(), planner_property)) return fail("expected planner_property");
    if (!CountLine(in.Next(), " properties for each run", kInt, &n)) return fail("expected run property count");
    const int props = std::stoi(n);
    if (props < 1) return fail("run_properties needs at least one property");
    std::vector<std::string> types;
    c.properties.emplace_back();
    for (int k = 0; k < props; ++k) {
      const std::string l = in.Next();
      std::smatch m;
      if (!std::regex_match(l, m, property)) return fail("expected property \"name TYPE\"");
      types.push_back(m[2]);
      c.properties.back().push_back(l);
    }
    if (!CountLine(in.Next(), " runs", kInt, &n)) return fail("expected runs count");
    const int runs = std::stoi(n);
    if (runs < 1) return fail("run_measurements needs at least one run");
    c.runs.push_back(runs);
    c.data.emplace_back();
    for (int r = 0; r < runs; ++r) {
      // run_measurement ::= data "; " | data "; " run_measurement;  data ::= num | inf | nan | "";
      std::string l = in.Next();
      std::vector<std::string> fields;
      while (!l.empty()) {
        const std::size_t sep = l.find("; ");
        if (sep == std::string::npos) return fail("a run measurement must end with \"; \"");
        fields.push_back(l.substr(0, sep));
        l = l.substr(sep + 2);
      }
      if (static_cast<int>(fields.size()) != props) return fail("run has a field count other than the properties'");
      for (std::size_t k = 0; k < fields.size(); ++k) {
        const std::string& d = fields[k];
        if (d.empty() || d == "inf" || d == "nan") continue;
        if (!Matches(d, kFloat)) return fail("data \"" + d + "\" is not a num");
        if (types[k] == "INTEGER" && !Matches(d, kInt)) return fail("INTEGER data \"" + d + "\"");
        if (types[k] == "BOOLEAN" && d != "0" && d != "1") return fail("BOOLEAN data \"" + d + "\"");
      }
      c.data.back().push_back(fields);
    }
    if (in.Next() != ".") return fail("expected \".\" ending the planner");
  }
  if (!in.AtEnd()) return fail("text after the last planner");
  c.planners = planners;
  c.ok = true;
  return c;
}

StudySpec TinySpec() {
  StudySpec s;
  s.scene_file = "models/slot-tab/scene.yaml";
  s.scene_name = "slot tab";  // a space: the writer must not put it into a no-whitespace field
  s.units = "mm";
  s.grid.plays = {3.0, 2.5};
  s.grid.variants = {"configured", "+alg2"};
  s.grid.runs = 2;
  s.grid.seed = 7;
  s.parts = {{"tab", 3.0}};
  s.nudge_version = "0.1.0";
  return s;
}

StudyTrialRecord Trial(double play, const std::string& variant, int run, bool solved) {
  StudyTrialRecord t;
  t.play = play;
  t.variant = variant;
  t.run = run;
  t.seed = TrialSeed(7, play, variant, run);
  t.status = solved ? PlanStatus::kSolved : PlanStatus::kTimeout;
  t.search_status = t.status;
  t.iterations = 120 + static_cast<std::uint64_t>(run);
  t.nodes = 40;
  t.collision_checks = 5000;
  t.time_s = 0.25 * (run + 1);
  t.total_s = 0.5;
  t.path_configurations = solved ? 5 : 0;
  t.path_length = solved ? 120.5 : 0.0;
  StudyTrialPart part;
  part.name = "tab";
  part.play = play;
  part.used_displacement = solved ? 1.6 : 0.0;
  if (solved) {
    part.pd_lower = 1.5;
    part.pd_upper = 1.5;
    part.pd_exact = true;
  }
  t.parts.push_back(part);
  return t;
}

TEST(StudyOmplLog, FollowsTheDocumentedGrammar) {
  const StudySpec spec = TinySpec();
  // Cell (2.5, +alg2) has no trials: it must not appear (the grammar needs >= 1 run).
  const std::vector<StudyTrialRecord> trials = {Trial(3.0, "configured", 1, false), Trial(3.0, "configured", 0, true),
                                           Trial(3.0, "+alg2", 0, true), Trial(2.5, "configured", 0, false)};
  OmplLogInfo info;
  info.host = "my host";
  info.date = "2026-12-13T05:45:32Z";
  info.total_time_s = 2.0;
  const std::string log = OmplLogText(spec, trials, info);
  const LogCheck c = CheckOmplLog(log);
  ASSERT_TRUE(c.ok) << c.error << "\n" << log;
  ASSERT_EQ(c.planners, 3);
  EXPECT_EQ(c.planner_names, (std::vector<std::string>{"nudge_configured_play3", "nudge_+alg2_play3",
                                                       "nudge_configured_play2.5"}));
  EXPECT_EQ(c.runs, (std::vector<int>{2, 1, 1}));
  // The properties ompl_benchmark_statistics.py and Planner Arena read.
  for (const char* p : {"time REAL", "solved BOOLEAN", "iterations INTEGER", "graph states INTEGER"})
    EXPECT_NE(std::find(c.properties[0].begin(), c.properties[0].end(), p), c.properties[0].end()) << p;
  // Runs in run order: run 0 (solved, time 0.25) before run 1 (timeout, 0.5).
  const auto& props = c.properties[0];
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(props.begin(), props.end(), name) - props.begin());
  };
  EXPECT_EQ(c.data[0][0][column("solved BOOLEAN")], "1");
  EXPECT_DOUBLE_EQ(std::stod(c.data[0][0][column("time REAL")]), 0.25);
  EXPECT_EQ(c.data[0][1][column("solved BOOLEAN")], "0");
  EXPECT_EQ(c.data[0][1][column("solution length REAL")], "");  // absent, not 0
  EXPECT_DOUBLE_EQ(std::stod(c.data[0][1][column("time REAL")]), 0.5);
  EXPECT_EQ(c.data[0][0][column("iterations INTEGER")], "120");
}

TEST(StudyOmplLog, CheckerRejectsBrokenLogs) {
  // The checker can fail: each mutation of a valid log breaks one production.
  const StudySpec spec = TinySpec();
  const std::string good = OmplLogText(spec, {Trial(3.0, "configured", 0, true)}, {});
  ASSERT_TRUE(CheckOmplLog(good).ok) << CheckOmplLog(good).error;
  auto mutate = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_FALSE(CheckOmplLog(mutate("1 planners", "2 planners")).ok);
  EXPECT_FALSE(CheckOmplLog(mutate("1 runs\n", "2 runs\n")).ok);
  EXPECT_FALSE(CheckOmplLog(mutate("time REAL", "time FLOAT")).ok);
  EXPECT_FALSE(CheckOmplLog(mutate("; \n.", ";\n.")).ok);
  EXPECT_FALSE(CheckOmplLog(mutate("|>>>", "")).ok);
  EXPECT_FALSE(CheckOmplLog(good.substr(0, good.size() - 1)).ok);
}

TEST(StudyOmplLog, RemovalGoalIsExperimentProperties) {
  // A pose goal: no experiment property; a removal goal: its region as typed numbers (the
  // grammar allows BOOLEAN, INTEGER and REAL only), in the documented production.
  StudySpec spec = TinySpec();
  const std::vector<StudyTrialRecord> trials = {Trial(3.0, "configured", 0, true)};
  EXPECT_NE(OmplLogText(spec, trials, {}).find("\n0 experiment properties\nRunning on"), std::string::npos);
  spec.removal = StudyRemovalGoal{std::array<double, 3>{0.0, 0.0, 1.0}, 0.75};
  const std::string log = OmplLogText(spec, trials, {});
  ASSERT_TRUE(CheckOmplLog(log).ok) << CheckOmplLog(log).error << "\n" << log;
  EXPECT_NE(log.find("\n6 experiment properties\ngoal_region BOOLEAN = 1\ngoal_any_direction BOOLEAN = 0\n"
                     "goal_direction_x REAL = 0\ngoal_direction_y REAL = 0\ngoal_direction_z REAL = 1\n"
                     "goal_margin REAL = 0.75\nRunning on"),
            std::string::npos)
      << log;
  spec.removal = StudyRemovalGoal{std::nullopt, 2.5};
  const std::string any = OmplLogText(spec, trials, {});
  ASSERT_TRUE(CheckOmplLog(any).ok) << CheckOmplLog(any).error;
  EXPECT_NE(any.find("\n3 experiment properties\ngoal_region BOOLEAN = 1\ngoal_any_direction BOOLEAN = 1\n"
                     "goal_margin REAL = 2.5\nRunning on"),
            std::string::npos)
      << any;
  // study.json keeps the region (and files without it still read).
  const StudySpec back = StudySpecFromJson(ToJson(spec), "study.json");
  ASSERT_TRUE(back.removal.has_value());
  EXPECT_FALSE(back.removal->direction.has_value());
  EXPECT_EQ(back.removal->margin, 2.5);
  EXPECT_FALSE(StudySpecFromJson(ToJson(TinySpec()), "study.json").removal.has_value());
}

TEST(StudyOmplLog, StatusCodes) {
  EXPECT_EQ(NudgeStatusCode(PlanStatus::kSolved), 0);
  EXPECT_EQ(NudgeStatusCode(PlanStatus::kTimeout), 1);
  EXPECT_EQ(NudgeStatusCode(PlanStatus::kUnverified), 3);
  // A status no ToString spells cannot reach a record: reading it back refuses it.
  nlohmann::json whatever = ToJson(Trial(3.0, "configured", 0, true));
  whatever["status"] = "whatever";
  EXPECT_THROW(StudyTrialRecordFromJson(whatever), std::invalid_argument);
}

}  // namespace
}  // namespace nudge
