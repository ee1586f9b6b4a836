#pragma once
// The pictures of one `nudge min-play` run and its page, written into the report folder
// next to report.json, drawn with plan's picture code (render/picture_session.h) on the
// run's witnesses:
//   overview.png           the witness path (path.csv: the common search's best path, every
//                          play at the common scale found) in its scene
//   closeup-NAME.png       per active part whose own best path (path-NAME.csv, at the
//                          smallest play of it that succeeded) moved it: that part there
//   displacement.png       the displacement chart of the witness path
//   path-glb.js, three*.js the page's 3D viewer of the witness's path.glb, when
//                          PlanPictureOptions::path_glb is given (core/report/report_viewer.h)
//   report.html            the page (core/report/report_html.h MakeMinPlayPage), with them
// NAME as for plan's pictures (render/plan_pictures.h FileNameFragment). No picture is
// started once the stop is reached (PlanPictureOptions::stop): a run that its time limit
// ended gets its page without them, saying so (`nudge render SCENE --report` draws the witness later).

#include <filesystem>
#include <string>
#include <vector>

#include "core/report/report_html.h"
#include "core/solve/min_play_search.h"
#include "render/plan_pictures.h"
#include "render/renderer.h"

namespace nudge::render {

/// The witness of a min-play run: the common search's best path and its scene, or null
/// when it has none (no path.csv, no path.glb, no overview).
const PlaySearch* MinPlayWitness(const MinPlayResult& result);

/// Renders the pictures of the header comment into `dir`; returns them in page order.
std::vector<ReportPagePicture> WriteMinPlayPictures(Renderer& renderer, const Scene& scene,
                                                    const MinPlayResult& result, ObstacleInterpolation interpolation,
                                                    const std::filesystem::path& dir,
                                                    const PlanPictureOptions& options = {});

/// WriteMinPlayPictures with an OSMesa renderer, the viewer's files (with
/// options.path_glb), then `page` with the pictures as dir/report.html; returns the files
/// written. Throws as WritePlanReportPage does.
std::vector<std::filesystem::path> WriteMinPlayReportPage(const Scene& scene, const MinPlayResult& result,
                                                          ObstacleInterpolation interpolation, ReportPage page,
                                                          const std::filesystem::path& dir,
                                                          const PlanPictureOptions& options = {});

/// Every file name WriteMinPlayReportPage may write for a run on `scene` (claimed before
/// the search: core/report/report_folder.h), report.html last.
std::vector<std::string> MinPlayReportPageFileNames(const Scene& scene);

}  // namespace nudge::render
