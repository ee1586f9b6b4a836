#include "render/plan_pictures.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/analysis/part_displacement.h"
#include "render/png.h"
#include "tests/core/file_text.h"
#include "tests/render/picture_test_util.h"
#include "tests/render/render_test_util.h"

namespace nudge::render {
namespace {

namespace fs = std::filesystem;

// A report as `nudge plan` would make it for the slot-tab witness path.
PlanReport WitnessReport(const Scene& scene) {
  PlanReport r;
  r.nudge_version = NUDGE_VERSION;
  r.scene_file = "models/slot-tab/scene.yaml";
  r.scene_name = scene.name;
  r.units = scene.units;
  r.collision_backend = "bullet";
  r.status = PlanStatus::kSolved;
  r.seed = r.run_seed = 1;
  r.planner = scene.planner;
  r.planner.resolution = 0.2;
  r.path = test::SlotTabPath();
  r.part_names = {"tab"};
  r.parts = SummariseDisplacements(scene, r.path, 0.2);
  return r;
}

fs::path FreshDir(const std::string& name) { return test::FreshPictureDir("plan_pictures", name); }

using test::SmallPictures;

TEST(FileNameFragment, ReplacesUnsafeCharacters) {
  EXPECT_EQ(FileNameFragment("screw-B"), "screw-B");
  EXPECT_EQ(FileNameFragment("a b/c<d>"), "a_b_c_d_");
  EXPECT_EQ(FileNameFragment(""), "_");
}

TEST(WritePlanReportPage, SlotTabWritesPicturesChartAndPage) {
  const Scene scene = test::SlotTab();
  const PlanReport report = WitnessReport(scene);
  const fs::path dir = fs::temp_directory_path() / ("nudge_plan_pictures_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const auto files = WritePlanReportPage(scene, report, dir);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0], dir / "overview.png");
  EXPECT_EQ(files[1], dir / "closeup-tab.png");
  EXPECT_EQ(files[2], dir / "displacement.png");
  EXPECT_EQ(files[3], dir / "report.html");
  for (int i = 0; i < 2; ++i) {
    const Image image = ReadPng(files[i]);
    EXPECT_EQ(image.width, 1600);
    EXPECT_EQ(image.height, 1200);
  }
  const std::string html = nudge::test::ReadFileText(dir / "report.html");
  EXPECT_NE(html.find("This path moved tab 1.7 mm towards +x (at most its play 3 mm)"), std::string::npos) << html;
  EXPECT_EQ(html.find("must move"), std::string::npos) << "a path's displacement is not what a part must move";
  EXPECT_NE(html.find("<img src=\"closeup-tab.png\""), std::string::npos);
  EXPECT_NE(html.find("<img src=\"overview.png\""), std::string::npos);
  // Keep a copy for people to look at.
  const fs::path keep = fs::path(NUDGE_BINARY_DIR) / "render_test_output" / "slot_tab_report";
  fs::create_directories(keep);
  for (const auto& f : files) fs::copy_file(f, keep / f.filename(), fs::copy_options::overwrite_existing);
  fs::remove_all(dir);
}

// nudge plan claims these names in the report folder before it plans (a user's file of one
// of them is refused then): what it writes must be among them, and two parts whose names
// make one fragment get two, in the scene's order, whichever of them moves.
TEST(PlanReportPageFileNames, ListEveryFileWrittenAndOneFragmentPerPart) {
  const Scene scene = test::SlotTab();
  const PlanReport report = WitnessReport(scene);
  const fs::path dir = FreshDir("names");
  const std::vector<std::string> names = PlanReportPageFileNames(scene);
  PlanPictureOptions with_viewer = SmallPictures();
  const std::string glb = "glTF";  // the viewer's files too (the bytes are not read here)
  with_viewer.path_glb = &glb;
  for (const fs::path& f : WritePlanReportPage(scene, report, dir, with_viewer))
    EXPECT_NE(std::find(names.begin(), names.end(), f.filename().string()), names.end()) << f;
  fs::remove_all(dir);

  Scene two = scene;
  const auto tab = static_cast<std::size_t>(two.FindPart("tab"));
  two.parts.push_back(two.parts[tab]);
  two.parts[tab].name = "t?b";
  two.parts.back().name = "t/b";
  EXPECT_EQ(PlanReportPageFileNames(two),
            (std::vector<std::string>{"overview.png", "closest.png", "displacement.png", "closeup-t_b.png",
                                      "depth-t_b.png", "closeup-t_b-2.png", "depth-t_b-2.png", "path-glb.js",
                                      "three.min.js", "three-GLTFLoader.js", "three-OrbitControls.js",
                                      "report.html"}));
}

// nudge plan lists each file in the folder's manifest in this call, so a run killed while
// rendering leaves nothing unlisted: every file must be announced before it exists.
TEST(WritePlanReportPage, AnnouncesEachFileBeforeWritingIt) {
  const Scene scene = test::SlotTab();
  const PlanReport report = WitnessReport(scene);
  const fs::path dir = FreshDir("announce");
  PlanPictureOptions options = SmallPictures();
  const std::string glb = "glTF";
  options.path_glb = &glb;
  std::vector<fs::path> announced;
  options.before_write = [&](const fs::path& file) {
    EXPECT_FALSE(fs::exists(file)) << file << " was announced after it was written";
    for (const fs::path& earlier : announced)
      EXPECT_NE(earlier, file) << file << " announced twice";
    announced.push_back(file);
  };
  const auto files = WritePlanReportPage(scene, report, dir, options);
  EXPECT_EQ(announced, files);
  for (const fs::path& f : files) EXPECT_TRUE(fs::exists(f)) << f;
  fs::remove_all(dir);
}

// Ctrl-C while the pictures are drawn: the one being drawn is finished, no other is
// started, and the page links those written.
TEST(WritePlanReportPage, InterruptStopsAfterThePictureBeingDrawn) {
  const Scene scene = test::SlotTab();
  const PlanReport report = WitnessReport(scene);
  const fs::path dir = FreshDir("interrupt");
  PlanPictureOptions options = SmallPictures();
  std::atomic<bool> interrupt{false};
  options.stop = StopSignal(&interrupt, std::nullopt);
  bool stopped_early = false;
  options.stopped_early = &stopped_early;
  const std::string glb = "glTF";
  options.path_glb = &glb;  // the 3D view is not started after the stop either
  options.before_write = [&](const fs::path& file) {
    if (file.filename() == "closeup-tab.png") interrupt = true;
  };
  const auto files = WritePlanReportPage(scene, report, dir, options);
  EXPECT_EQ(files, (std::vector<fs::path>{dir / "overview.png", dir / "closeup-tab.png", dir / "report.html"}));
  EXPECT_FALSE(fs::exists(dir / "displacement.png"));
  EXPECT_TRUE(stopped_early);
  EXPECT_EQ(ReadPng(dir / "closeup-tab.png").width, 400);
  const std::string html = nudge::test::ReadFileText(dir / "report.html");
  EXPECT_NE(html.find("<img src=\"closeup-tab.png\""), std::string::npos) << html;
  EXPECT_EQ(html.find("displacement.png"), std::string::npos) << html;
  EXPECT_FALSE(fs::exists(dir / "three.min.js"));
  EXPECT_NE(html.find("No 3D view here: the run was interrupted before it was written"), std::string::npos);
  fs::remove_all(dir);
}

TEST(WritePlanPictures, UnsolvedRunGetsOnlyTheOverview) {
  const Scene scene = test::SlotTab();
  PlanReport report = WitnessReport(scene);
  report.status = PlanStatus::kTimeout;
  report.path.clear();
  report.parts = SummariseDisplacements(scene, report.path, 0.2);
  const fs::path dir = FreshDir("unsolved");
  const PlanPictureOptions options = SmallPictures();
  const auto pictures = WritePlanPictures(test::SharedRenderer(), scene, report, dir, options);
  ASSERT_EQ(pictures.size(), 1u);
  EXPECT_EQ(pictures[0].file, "overview.png");
  EXPECT_EQ(ReadPng(dir / "overview.png").width, 400);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nudge::render
