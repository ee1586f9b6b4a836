#include "render/plan_pictures.h"

#include <set>

#include "core/atomic_file.h"
#include "render/chart.h"
#include "render/picture_view.h"

namespace nudge::render {

std::string FileNameFragment(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out.empty() ? "_" : out;
}

std::vector<ReportPagePicture> WritePlanPictures(Renderer& renderer, const Scene& scene, const PlanReport& report,
                                                 const std::filesystem::path& dir,
                                                 const PlanPictureOptions& options) {
  std::vector<ReportPagePicture> out;
  RenderSettings settings;
  settings.width = options.view.width;
  settings.height = options.view.height;
  settings.samples = options.samples;
  const std::string u = UnitsName(scene.units);

  {
    const PictureView view = OverviewView(scene, report.path, report.parts, options.view);
    WritePng(dir / "overview.png", RenderPicture(renderer, view, settings), options.png);
    out.push_back({"overview.png", report.path.empty()
                                       ? "The scene with the robot at start (opaque) and goal (translucent)."
                                       : "The whole scene along the path: the robot at start (opaque) and at poses "
                                         "along the path (translucent), the trace of its reference point, and the "
                                         "largest displacement of each moved part (arrows lengthened to be visible)."});
  }
  std::set<std::string> used;
  for (const PartDisplacement& d : report.parts) {
    if (!d.moved || report.path.empty()) continue;
    std::string name = FileNameFragment(d.name);
    for (int k = 2; used.count(name); ++k) name = FileNameFragment(d.name) + "-" + std::to_string(k);
    used.insert(name);
    const std::string file = "closeup-" + name + ".png";
    const PictureView view = CloseUpView(renderer, scene, report.path, d, report.planner.interpolation, options.view);
    WritePng(dir / file, RenderPicture(renderer, view, settings), options.png);
    out.push_back({file, d.name + " at its largest displacement, " + FormatLength(d.max_displacement) + " " + u +
                             " towards " + DescribeDirection(d.displacement_at_max) +
                             ": the original pose translucent, the displaced part opaque, the robot where it "
                             "needs the displacement."});
  }
  if (options.charts && !report.path.empty() && !report.parts.empty()) {
    const ChartSpec spec = DisplacementChart(scene, report.path, report.planner.interpolation);
    WritePng(dir / "displacement.png", RenderChart(spec), options.png);
    out.push_back({"displacement.png", "Displacement of each active part along the path" +
                                           std::string(report.planner.interpolation == ObstacleInterpolation::kTeleport
                                                           ? " (teleportation: each segment holds its end's offsets)."
                                                           : ".")});
  }
  return out;
}

std::vector<std::filesystem::path> WritePlanReportPage(const Scene& scene, const PlanReport& report,
                                                       const std::filesystem::path& dir,
                                                       const PlanPictureOptions& options) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(RenderBackend::kOsmesa);
  const std::vector<ReportPagePicture> pictures = WritePlanPictures(*renderer, scene, report, dir, options);
  std::vector<std::filesystem::path> files;
  for (const ReportPagePicture& p : pictures) files.push_back(dir / p.file);
  WriteFileAtomically(dir / "report.html", ReportHtml(MakeReportPage(report, pictures)));
  files.push_back(dir / "report.html");
  return files;
}

}  // namespace nudge::render
