#pragma once
// The pictures of one `nudge plan` run and its report page, written into the report
// folder next to report.json:
//   overview.png               the whole scene along the path (render/scene_views.h)
//   closest.png                when no path was found: a close-up of the configuration where
//                              the search came closest to the goal and of the parts in the
//                              way there (PlanReport::diagnosis; ClosestView)
//   closeup-NAME.png           per active part that moved, at its largest displacement
//   displacement.png           the displacement chart (render/chart.h), when there is a
//                              path and an active part
//   depth-NAME.png             per active part, when the penetration-depth post-pass ran
//                              (report.penetration) and the part's profile is not all
//                              zero: depth (band between its bounds), used displacement
//                              and play along the path (render/chart.h)
//   report.html                the page (core/report/report_html.h) linking all of them
//   path-glb.js, three*.js     the page's 3D viewer of path.glb (core/report/report_viewer.h),
//                              when PlanPictureOptions::path_glb is given and the stop has
//                              not been reached (else the page says why there is none)
// NAME is the part's name with every character outside [A-Za-z0-9._-] replaced by '_'
// (and "-2", "-3", ... appended should two names collide, in the scene's order of the
// active parts; a part keeps its fragment for both its files), so the names a run may
// write are known from the scene before it plans (PlanReportPageFileNames). Every file is written atomically (a temporary renamed into place); the
// PNG encoding runs on up to two threads beside the rendering.

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/analysis/plan_report.h"
#include "core/report/report_html.h"
#include "core/scene/scene.h"
#include "core/util/stop_signal.h"
#include "render/png.h"
#include "render/renderer.h"
#include "render/scene_views.h"

namespace nudge::render {

struct PlanPictureOptions {
  ViewOptions view;        ///< width and height are the pictures' size (1600 x 1200)
  int samples = 4;         ///< anti-aliasing
  PngOptions png;
  bool charts = true;
  /// Called on the calling thread with each file's path (pictures, then report.html)
  /// before any of it is written. `nudge plan` lists the file in the report folder's
  /// manifest there (core/report/report_folder.h), so a run killed while rendering leaves no file
  /// that the next run would not know to remove.
  std::function<void(const std::filesystem::path&)> before_write;
  /// Once it is reached (Ctrl-C, or the command's --time-limit), no further picture is
  /// started: those already drawn are finished, written and returned, and the page links
  /// just them, so a run ends near its limit with the pictures it had time for. Nor is one
  /// started when the longest picture drawn so far would end past the deadline (a picture
  /// is not stopped half-drawn).
  StopSignal stop;
  /// When given, set to whether the stop left out a picture that was to be drawn.
  bool* stopped_early = nullptr;
  /// The bytes of the report's path.glb (render/gltf_export.h): when given, the page gets
  /// the 3D viewer and its files (core/report/report_viewer.h) beside it.
  const std::string* path_glb = nullptr;
};

/// Renders and writes the pictures and the chart for `report` (of a run on `scene`) into
/// `dir` (which must exist); returns them in page order with their captions. Throws
/// std::filesystem::filesystem_error when a file cannot be written.
std::vector<ReportPagePicture> WritePlanPictures(Renderer& renderer, const Scene& scene, const PlanReport& report,
                                                 const std::filesystem::path& dir,
                                                 const PlanPictureOptions& options = {});

/// What `nudge plan` calls after writing report.json: WritePlanPictures with an OSMesa
/// renderer, the viewer's files (with options.path_glb), then dir/report.html. Returns the
/// files written (pictures, the viewer's, then the page).
/// Throws std::runtime_error when no renderer can be created and
/// std::filesystem::filesystem_error when a file cannot be written; the caller decides
/// whether that fails the run (report.json is already there).
std::vector<std::filesystem::path> WritePlanReportPage(const Scene& scene, const PlanReport& report,
                                                       const std::filesystem::path& dir,
                                                       const PlanPictureOptions& options = {});

/// A part name as a file-name fragment (see the header comment).
std::string FileNameFragment(const std::string& name);

/// The fragment of each active part of `scene` (scene part index -> fragment), unique.
std::map<std::size_t, std::string> PartFileFragments(const Scene& scene);

/// Every file name WritePlanReportPage may write for a report on `scene`: the pictures of
/// every active part, whether it moves or not, and report.html (`nudge plan` claims them in
/// the report folder before it plans: core/report/report_folder.h).
std::vector<std::string> PlanReportPageFileNames(const Scene& scene);

}  // namespace nudge::render
