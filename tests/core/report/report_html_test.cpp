#include "core/report/report_html.h"

#include <gtest/gtest.h>

namespace nudge {
namespace {

ReportPagePart Part(const std::string& name, double play, Eigen::Vector3d d, bool moved) {
  ReportPagePart p;
  p.name = name;
  p.play = play;
  p.max_displacement = d.norm();
  p.displacement_at_max = d;
  p.moved = moved;
  return p;
}

// The sentences with what min-play, the necessity test and the depth post-pass add.
TEST(PartSentence, SaysMinimalPlayNecessityAndDepth) {
  ReportPagePart b = Part("screw-B", 5, {2.1, 0, 0}, true);
  b.min_play = 1.5902;
  EXPECT_EQ(PartSentence(b, Units::kMillimetre, PagePath::kVerified),
            "This path moved screw-B 2.1 mm towards +x (at most its play 5 mm); a play of 1.59 mm was enough.");
  b.needed = true;
  b.needed_trials = 3;
  b.needed_time_s = 1.5;
  b.has_depth = true;
  b.depth_lower = b.depth_upper = 1.69;
  b.depth_used = 1.79;
  EXPECT_EQ(PartSentence(b, Units::kMillimetre, PagePath::kVerified),
            "This path moved screw-B 2.1 mm towards +x (at most its play 5 mm); a play of 1.59 mm was enough. "
            "Fixed in place, it blocked every one of 3 searches (1.500 s in all; evidence, not proof). "
            "Without moving, the robot would penetrate it by 1.69 mm (the path moved it 1.79 mm there).");
  b.depth_upper = 1.8;
  b.depth_bound_holds = false;
  b.needed.reset();
  b.min_play.reset();
  EXPECT_EQ(PartSentence(b, Units::kMillimetre, PagePath::kVerified),
            "This path moved screw-B 2.1 mm towards +x (at most its play 5 mm). Without moving, the robot would penetrate "
            "it by 1.69 to 1.8 mm (the path moved it 1.79 mm there; the bound depth <= displacement <= "
            "play does NOT hold).");
  ReportPagePart a = Part("screw-A", 5, {0.4, 0, 0}, true);
  a.needed = false;
  EXPECT_EQ(PartSentence(a, Units::kMillimetre, PagePath::kVerified),
            "screw-A need not move: a path exists with it fixed in place.");
}

// A min-play verdict taken from a failed level at play L > 0, and one by proof, say so.
TEST(PartSentence, SaysWhichEvidenceMadeAPartNeeded) {
  ReportPagePart b = Part("pin-1", 3, {0.5, 0, 0}, true);
  b.needed = true;
  b.needed_trials = 3;
  b.needed_time_s = 0.15;
  b.needed_tested_play = 0.251;
  EXPECT_EQ(PartSentence(b, Units::kMillimetre, PagePath::kVerified),
            "This path moved pin-1 0.5 mm towards +x (at most its play 3 mm). With its play limited to 0.251 mm, it "
            "blocked every one of 3 searches (0.150 s in all; a path with it fixed would pass there "
            "too; evidence, not proof).");
  b.needed_trials = 1;  // min-play --trials 1: not "every one of 1 searches"
  EXPECT_NE(PartSentence(b, Units::kMillimetre, PagePath::kVerified).find("it blocked the one search (0.150 s"),
            std::string::npos);
  b.needed_proven = true;
  b.needed_trials = 0;
  EXPECT_EQ(PartSentence(b, Units::kMillimetre, PagePath::kVerified),
            "This path moved pin-1 0.5 mm towards +x (at most its play 3 mm). It must move: the robot overlaps it at "
            "its start or goal pose (a proof).");
}

TEST(PartSentence, SaysWhatToChange) {
  EXPECT_EQ(PartSentence(Part("screw-B", 3, {1.6, 0, 0}, true), Units::kMillimetre, PagePath::kVerified),
            "This path moved screw-B 1.6 mm towards +x (at most its play 3 mm).");
  EXPECT_EQ(PartSentence(Part("screw-A", 3, {0, 0, 0}, false), Units::kMillimetre, PagePath::kVerified),
            "screw-A need not move.");
  EXPECT_EQ(PartSentence(Part("pin", 2, {0, 0, -0.5}, true), Units::kInch, PagePath::kUnverified),
            "The unverified path moves pin 0.5 in towards -z (play 2 in).");
  EXPECT_EQ(PartSentence(Part("pin", 2, {0, 0, 0}, false), Units::kMillimetre, PagePath::kNone),
            "No path was found: how far pin must move is not known (play 2 mm).");
}

TEST(HtmlEscape, EscapesMarkup) {
  EXPECT_EQ(HtmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
}

TEST(FormatLength, ThreeSignificantDigits) {
  EXPECT_EQ(FormatLength(1.6000000001), "1.6");
  EXPECT_EQ(FormatLength(0.012345), "0.0123");
  EXPECT_EQ(FormatLength(1250.4), "1250");
  EXPECT_EQ(FormatLength(3), "3");
}

TEST(ReportHtml, HoldsSummarySentencesAndPictures) {
  PlanReport r;
  r.scene_name = "fig1 <screws>";
  r.scene_file = "models/fig1-screws/scene.yaml";
  r.units = Units::kMillimetre;
  r.status = PlanStatus::kSolved;
  r.seed = 42;
  r.run_seed = 42;
  r.total_time_s = 1.25;
  r.counters.iterations = 321;
  r.planner.resolution = 0.2;
  r.path.resize(5);
  PartDisplacement a;
  a.name = "screw-A";
  a.play = 3;
  PartDisplacement b;
  b.name = "screw-B";
  b.play = 3;
  b.max_displacement = 1.6;
  b.displacement_at_max = {1.6, 0, 0};
  b.moved = true;
  r.parts = {a, b};
  const ReportPage page = MakeReportPage(r, {{"overview.png", "The whole scene"}});
  const std::string html = ReportHtml(page);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<h1>fig1 &lt;screws&gt;</h1>"), std::string::npos);
  EXPECT_NE(html.find("This path moved screw-B 1.6 mm towards +x (at most its play 3 mm)."), std::string::npos);
  EXPECT_NE(html.find("screw-A need not move."), std::string::npos);
  EXPECT_NE(html.find("Run `nudge min-play` for the least play."), std::string::npos) << html;
  EXPECT_EQ(html.find("must move"), std::string::npos) << html;
  EXPECT_NE(html.find("<img src=\"overview.png\" alt=\"The whole scene\">"), std::string::npos);
  EXPECT_NE(html.find("<th>seed</th><td>42</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>iterations</th><td>321</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>resolution</th><td>0.2 mm</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>extend</th><td>"), std::string::npos);
  EXPECT_NE(html.find("</html>"), std::string::npos);
}

TEST(ReportHtml, NoPathNoClaims) {
  PlanReport r;
  r.scene_name = "s";
  r.status = PlanStatus::kTimeout;
  PartDisplacement a;
  a.name = "tab";
  a.play = 3;
  r.parts = {a};
  FailureDiagnosis d;
  d.position_distance = 12.5;
  d.turn_deg = 90;
  d.distance = 20;
  d.contacts = {{"tab", 0, true, 3.0, 2.9, true}};
  d.next = NextStep::kLargerPlay;
  d.suggestion = "a larger play for tab";
  r.diagnosis = d;
  r.units = Units::kMillimetre;
  const std::string html = ReportHtml(MakeReportPage(r));
  EXPECT_NE(html.find("No path was found: how far tab must move is not known (play 3 mm)."), std::string::npos);
  EXPECT_EQ(html.find("need not move"), std::string::npos);
  // Issue 22: a failed run says where the search came closest and what to try.
  EXPECT_NE(html.find("<h2>Where the search came closest</h2>"), std::string::npos) << html;
  EXPECT_NE(html.find("The search came closest to the goal 12.5 mm from its position and 90 degrees"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("tab (active, moved 2.9 mm of its play 3 mm: at its play)"), std::string::npos) << html;
  EXPECT_NE(html.find("Next step: a larger play for tab."), std::string::npos) << html;
}

// A report's depth and necessity reach the page's sentences.
TEST(ReportHtml, PlanPageCarriesDepthAndNecessity) {
  PlanReport r;
  r.scene_name = "s";
  r.units = Units::kMillimetre;
  r.status = PlanStatus::kSolved;
  r.path.resize(3);
  PartDisplacement b;
  b.name = "screw-B";
  b.part_index = 2;
  b.play = 5;
  b.max_displacement = 1.7;
  b.displacement_at_max = {1.7, 0, 0};
  b.moved = true;
  r.parts = {b};
  PathPenetration pass;
  PartPenetration p;
  p.name = "screw-B";
  p.part_index = 2;
  p.max_lower = p.max_upper = 1.6;
  p.used_displacement = 1.7;
  pass.parts = {p};
  pass.samples = 10;
  r.penetration = pass;
  PartNecessity n;
  n.needed = true;
  n.trials = 3;
  n.time_s = 2.0;
  r.necessity = {n};
  const std::string html = ReportHtml(MakeReportPage(r));
  EXPECT_NE(html.find("This path moved screw-B 1.7 mm towards +x (at most its play 5 mm). Fixed in place, it blocked every one of 3 "
                      "searches (2.000 s in all; evidence, not proof). Without moving, the robot would penetrate it "
                      "by 1.6 mm (the path moved it 1.7 mm there)."),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("penetration-depth post-pass"), std::string::npos);
}

// The min-play page: per part the minimal play and verdict, the disclaimer as a note.
TEST(ReportHtml, MinPlayPage) {
  Scene scene;
  scene.name = "fig1";
  scene.units = Units::kMillimetre;
  MinPlayResult m;
  m.part_names = {"screw-A", "screw-B"};
  m.plays = {5, 5};
  m.trial_time_s = 0.5;
  PlaySearch a;
  a.name = "screw-A";
  a.min_play = 0.0;
  a.best_source = "necessity_test";
  a.necessity = PartNecessity{};
  a.necessity->needed = false;
  a.necessity->trials = 1;
  a.necessity->successes = 1;
  PlaySearch b;
  b.name = "screw-B";
  b.min_play = 1.6;
  b.best_source = "local_optimisation";
  b.necessity = PartNecessity{};
  b.necessity->needed = true;
  b.necessity->trials = 3;
  b.necessity->time_s = 1.5;
  nudge::Part part_b;
  part_b.name = "screw-B";
  part_b.play = 5;
  b.best_scene.parts = {part_b};
  PartDisplacement d;
  d.name = "screw-B";
  d.part_index = 0;
  d.max_displacement = 1.6;
  d.displacement_at_max = {1.6, 0, 0};
  d.moved = true;
  b.displacements = {d};
  m.parts = {a, b};
  MinPlaySettings settings;
  PlannerOptions options;
  options.resolution = 0.25;
  const std::string html = ReportHtml(MakeMinPlayPage(scene, m, settings, MinPlayStatus::kComplete, options));
  // Issue 22: the page said "status solved" where report.json says "complete", and had
  // an empty Settings table.
  EXPECT_NE(html.find("<th>status</th><td>complete</td>"), std::string::npos) << html;
  EXPECT_EQ(html.find("<td>solved</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<th>resolution</th><td>0.25 mm</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<th>extend</th><td>"), std::string::npos) << html;
  EXPECT_NE(html.find("screw-A need not move: a path exists with it fixed in place."), std::string::npos) << html;
  EXPECT_NE(html.find("This path moved screw-B 1.6 mm towards +x (at most its play 5 mm); a play of 1.6 mm was enough. Fixed "
                      "in place, it blocked every one of 3 searches"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("is not a proof that no path exists"), std::string::npos);
}

}  // namespace
}  // namespace nudge
