#include "render/min_play_pictures.h"

#include <algorithm>
#include <map>
#include <utility>

#include "core/report/report_viewer.h"
#include "core/util/number_format.h"
#include "render/picture_session.h"

namespace nudge::render {

const PlaySearch* MinPlayWitness(const MinPlayResult& result) {
  return result.common && !result.common->best_path.empty() ? &*result.common : nullptr;
}

std::vector<ReportPagePicture> WriteMinPlayPictures(Renderer& renderer, const Scene& scene,
                                                    const MinPlayResult& result, ObstacleInterpolation interpolation,
                                                    const std::filesystem::path& dir,
                                                    const PlanPictureOptions& options) {
  PictureSession session(renderer, dir, options);
  const PlaySearch* witness = MinPlayWitness(result);
  if (witness != nullptr && session.MayDraw()) session.Overview(witness->best_scene, witness->best_path, witness->displacements);
  const std::map<std::size_t, std::string> fragment = PartFileFragments(scene);
  const std::string u = UnitsName(scene.units);
  for (const PlaySearch& s : result.parts) {
    if (s.best_path.empty()) continue;
    const int index = s.best_scene.FindPart(s.name);
    for (const PartDisplacement& d : s.displacements) {
      if (index < 0 || d.part_index != static_cast<std::size_t>(index) || !d.moved) continue;
      if (!session.MayDraw()) return session.Finish();
      const auto f = fragment.find(d.part_index);  // the same scene order: best_scene changes plays only
      // Labelled with the play the search found enough (the path's scene may be a larger
      // level's when the path is an earlier one, locally optimised).
      Scene shown = s.best_scene;
      PartDisplacement at = d;
      if (s.min_play) shown.parts[d.part_index].play = at.play = std::max(*s.min_play, d.max_displacement);
      session.CloseUp(shown, s.best_path, at, interpolation, f != fragment.end() ? f->second : FileNameFragment(d.name),
                      "The best path of " + d.name + "'s search" +
                          (s.min_play ? " (its smallest play that succeeded: " + FormatLength(*s.min_play) + " " + u + ")"
                                      : "") +
                          " moved it " + FormatLength(d.max_displacement) + " " + u + " towards " +
                          DescribeDirection(d.displacement_at_max));
    }
  }
  if (options.charts && witness != nullptr && !witness->displacements.empty() && session.MayDraw())
    session.DisplacementPlot(witness->best_scene, witness->best_path, interpolation);
  return session.Finish();
}

std::vector<std::filesystem::path> WriteMinPlayReportPage(const Scene& scene, const MinPlayResult& result,
                                                          ObstacleInterpolation interpolation, ReportPage page,
                                                          const std::filesystem::path& dir,
                                                          const PlanPictureOptions& options) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(RenderBackend::kOsmesa);
  page.pictures = WriteMinPlayPictures(*renderer, scene, result, interpolation, dir, options);
  std::vector<std::filesystem::path> files;
  for (const ReportPagePicture& p : page.pictures) files.push_back(dir / p.file);
  return WritePageWithViewer(std::move(page), dir, options, std::move(files));
}

std::vector<std::string> MinPlayReportPageFileNames(const Scene& scene) {
  std::vector<std::string> names = {"overview.png", "displacement.png"};
  for (const auto& [part, f] : PartFileFragments(scene)) names.push_back("closeup-" + f + ".png");
  for (const std::string& name : ViewerFileNames()) names.push_back(name);
  names.push_back("report.html");
  return names;
}

}  // namespace nudge::render
