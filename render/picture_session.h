#pragma once
// One report page's pictures as they are drawn, shared by `nudge plan`'s page
// (render/plan_pictures.h) and `nudge min-play`'s (render/min_play_pictures.h): each PNG is
// encoded and written on a thread of its own while the next picture renders (zlib costs
// more than the rendering; at most two at a time), each file is announced to
// PlanPictureOptions::before_write before it is written, and the stop is asked before each
// picture (PlanPictureOptions::stop: none is started once it is reached, nor when the
// longest picture so far would end past the deadline). Then the page itself: the viewer's
// files beside it when there is a glb and the stop is not reached, and report.html.

#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "core/analysis/part_displacement.h"
#include "core/report/report_html.h"
#include "core/scene/scene.h"
#include "render/plan_pictures.h"
#include "render/chart.h"
#include "render/renderer.h"

namespace nudge::render {

class PictureSession {
 public:
  PictureSession(Renderer& renderer, std::filesystem::path dir, const PlanPictureOptions& options);
  ~PictureSession();
  PictureSession(const PictureSession&) = delete;
  PictureSession& operator=(const PictureSession&) = delete;

  /// Whether the next picture may be drawn (see the header comment); when not, the
  /// options' stopped_early is set.
  bool MayDraw();
  /// Renders `view` and writes it as `file` (relative to the folder) with its caption.
  void Draw(const std::string& file, const PictureView& view, std::string caption);
  /// Writes a chart as `file`.
  void DrawChart(const std::string& file, const ChartSpec& chart, std::string caption);
  /// The overview of `path` (OverviewView) as overview.png, with plan's captions.
  void Overview(const Scene& scene, const Path& path, const std::vector<PartDisplacement>& parts);
  /// The close-up of `part` along `path` (CloseUpView) as closeup-FRAGMENT.png; `caption`
  /// empty: plan's ("This path moved ...").
  void CloseUp(const Scene& scene, const Path& path, const PartDisplacement& part, ObstacleInterpolation interpolation,
               const std::string& fragment, std::string caption = "");
  /// The displacement chart of `path` as displacement.png.
  void DisplacementPlot(const Scene& scene, const Path& path, ObstacleInterpolation interpolation);
  Renderer& renderer() { return renderer_; }
  const PlanPictureOptions& options() const { return options_; }
  /// Waits for the writes (rethrowing a failed one); the pictures in page order.
  std::vector<ReportPagePicture> Finish();

 private:
  void Write(const std::string& file, Image image, std::string caption);

  Renderer& renderer_;
  std::filesystem::path dir_;
  const PlanPictureOptions& options_;
  RenderSettings settings_;
  std::vector<std::future<void>> pending_;
  std::vector<ReportPagePicture> pictures_;
  StopSignal::Clock::duration longest_ = StopSignal::Clock::duration::zero();
  StopSignal::Clock::time_point began_ = StopSignal::Clock::now();
};

/// The page's tail: with options.path_glb, the viewer's files (core/report/report_viewer.h)
/// beside the page unless the stop is reached (the page then says why there is none);
/// then `page` (its pictures set) as dir/report.html. Returns `files` with those appended.
std::vector<std::filesystem::path> WritePageWithViewer(ReportPage page, const std::filesystem::path& dir,
                                                       const PlanPictureOptions& options,
                                                       std::vector<std::filesystem::path> files);

}  // namespace nudge::render
