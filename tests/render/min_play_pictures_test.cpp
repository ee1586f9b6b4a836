// `nudge min-play`'s pictures: plan's overview, close-ups and chart drawn on the run's
// witness paths (the common search's best path, each part's own best path), the close-up
// labelled with the play the search found enough, and none drawn after the stop.

#include "render/min_play_pictures.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>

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

fs::path FreshDir(const std::string& name) { return test::FreshPictureDir("min_play_pictures", name); }

using test::SmallPictures;

/// A min-play result on slot-tab: the witness path as both the common search's best path
/// and tab's, whose search found 1.7 mm enough (the scene's play is 3).
MinPlayResult SlotTabResult(const Scene& scene) {
  MinPlayResult r;
  PlaySearch common;
  common.name = "common";
  common.best_scene = scene;
  common.best_path = test::SlotTabPath();
  common.displacements = SummariseDisplacements(scene, common.best_path, 0.2);
  common.min_play = 0.567;
  r.common = common;
  PlaySearch tab = common;
  tab.name = "tab";
  tab.slot = 0;
  tab.min_play = 1.7;
  r.parts = {tab};
  r.part_names = {"tab"};
  r.plays = {3.0};
  return r;
}

TEST(WriteMinPlayPictures, OverviewCloseUpOfTheNeededPartAndChart) {
  const Scene scene = test::SlotTab();
  const fs::path dir = FreshDir("witness");
  const auto pictures =
      WriteMinPlayPictures(test::SharedRenderer(), scene, SlotTabResult(scene), ObstacleInterpolation::kTeleport, dir,
                           SmallPictures());
  ASSERT_EQ(pictures.size(), 3u);
  EXPECT_EQ(pictures[0].file, "overview.png");
  EXPECT_EQ(pictures[1].file, "closeup-tab.png");
  EXPECT_EQ(pictures[2].file, "displacement.png");
  EXPECT_NE(pictures[1].caption.find("its smallest play that succeeded: 1.7 mm"), std::string::npos)
      << pictures[1].caption;
  for (const auto& p : pictures) EXPECT_EQ(ReadPng(dir / p.file).width, p.file == "displacement.png" ? 1200 : 400);
  // Every file the run may write is claimed before it: these and the page.
  const std::vector<std::string> names = MinPlayReportPageFileNames(scene);
  for (const auto& p : pictures) EXPECT_NE(std::find(names.begin(), names.end(), p.file), names.end()) << p.file;
  EXPECT_EQ(names.back(), "report.html");
  fs::remove_all(dir);
}

TEST(WriteMinPlayPictures, NoWitnessNoPicturesAndNoneAfterTheStop) {
  const Scene scene = test::SlotTab();
  const fs::path dir = FreshDir("none");
  MinPlayResult empty;
  empty.part_names = {"tab"};
  empty.plays = {3.0};
  EXPECT_TRUE(WriteMinPlayPictures(test::SharedRenderer(), scene, empty, ObstacleInterpolation::kTeleport, dir,
                                   SmallPictures())
                  .empty());
  std::atomic<bool> interrupt{true};
  PlanPictureOptions stopped = SmallPictures();
  stopped.stop = StopSignal(&interrupt, std::nullopt);
  bool cut = false;
  stopped.stopped_early = &cut;
  EXPECT_TRUE(WriteMinPlayPictures(test::SharedRenderer(), scene, SlotTabResult(scene),
                                   ObstacleInterpolation::kTeleport, dir, stopped)
                  .empty());
  EXPECT_TRUE(cut);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nudge::render
