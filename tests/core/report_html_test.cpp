#include "core/report_html.h"

#include <gtest/gtest.h>

namespace nudge {
namespace {

ReportPagePart Part(const std::string& name, double play, Eigen::Vector3d d, bool moved) {
  return {name, play, d.norm(), d, moved};
}

TEST(PartSentence, SaysWhatToChange) {
  EXPECT_EQ(PartSentence(Part("screw-B", 3, {1.6, 0, 0}, true), Units::kMillimetre, "solved"),
            "screw-B must move 1.6 mm towards +x (play 3 mm).");
  EXPECT_EQ(PartSentence(Part("screw-A", 3, {0, 0, 0}, false), Units::kMillimetre, "solved"),
            "screw-A need not move.");
  EXPECT_EQ(PartSentence(Part("pin", 2, {0, 0, -0.5}, true), Units::kInch, "unverified"),
            "The unverified path moves pin 0.5 in towards -z (play 2 in).");
  EXPECT_EQ(PartSentence(Part("pin", 2, {0, 0, 0}, false), Units::kMillimetre, "timeout"),
            "No path was found, so nothing can be said about pin.");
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
  r.status = "solved";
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
  EXPECT_NE(html.find("screw-B must move 1.6 mm towards +x (play 3 mm)."), std::string::npos);
  EXPECT_NE(html.find("screw-A need not move."), std::string::npos);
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
  r.status = "timeout";
  PartDisplacement a;
  a.name = "tab";
  a.play = 3;
  r.parts = {a};
  const std::string html = ReportHtml(MakeReportPage(r));
  EXPECT_NE(html.find("No path was found, so nothing can be said about tab."), std::string::npos);
  EXPECT_EQ(html.find("need not move"), std::string::npos);
}

}  // namespace
}  // namespace nudge
