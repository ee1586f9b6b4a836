#include "render/plan_pictures.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "core/util/number_format.h"
#include "core/report/report_viewer.h"
#include "render/picture_session.h"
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

std::map<std::size_t, std::string> PartFileFragments(const Scene& scene) {
  std::set<std::string> used;
  std::map<std::size_t, std::string> fragment;
  for (const std::size_t i : scene.ActivePartIndices()) {
    const std::string base = FileNameFragment(scene.parts[i].name);
    std::string f = base;
    for (int k = 2; used.count(f); ++k) f = base + "-" + std::to_string(k);
    used.insert(f);
    fragment[i] = f;
  }
  return fragment;
}

std::vector<std::string> PlanReportPageFileNames(const Scene& scene) {
  std::vector<std::string> names = {"overview.png", "closest.png", "displacement.png"};
  for (const auto& [part, f] : PartFileFragments(scene)) {
    names.push_back("closeup-" + f + ".png");
    names.push_back("depth-" + f + ".png");
  }
  for (const std::string& name : ViewerFileNames()) names.push_back(name);
  names.push_back("report.html");
  return names;
}

namespace {

bool AnyDepth(const PartPenetration& p) {
  return std::any_of(p.profile.begin(), p.profile.end(),
                     [](const DepthSample& d) { return d.upper > 0.0 || d.used > 0.0; });
}

}  // namespace

std::vector<ReportPagePicture> WritePlanPictures(Renderer& renderer, const Scene& scene, const PlanReport& report,
                                                 const std::filesystem::path& dir,
                                                 const PlanPictureOptions& options) {
  PictureSession session(renderer, dir, options);
  const std::string u = UnitsName(scene.units);
  // A failed search's close-up first: it is what the designer needs, and the time left for
  // the pictures may hold only one.
  const bool failed_with_diagnosis = report.diagnosis && report.path.empty();
  if (!failed_with_diagnosis && session.MayDraw()) session.Overview(scene, report.path, report.parts);
  if (failed_with_diagnosis && session.MayDraw()) {
    const FailureDiagnosis& d = *report.diagnosis;
    std::string way;
    for (const DiagnosedContact& c : d.contacts) way += (way.empty() ? "" : ", ") + c.name;
    const std::string title = scene.name + ": closest to the goal, " + FormatLength(d.position_distance) + " " + u +
                              " away" + (way.empty() ? "" : "; in the way: " + way);
    std::vector<std::size_t> contacts;
    for (const DiagnosedContact& c : d.contacts) contacts.push_back(c.part_index);
    session.Draw("closest.png", ClosestView(scene, d.closest, contacts, title, options.view),
                 "Where the search came closest to the goal, close up: the robot there, the parts in its way there "
                 "(the active ones at their offsets there) and the direction to the goal. " +
                     DescribeDiagnosis(d, scene.units)[1]);
    if (session.MayDraw()) session.Overview(scene, report.path, report.parts);
  }
  const std::map<std::size_t, std::string> fragment = PartFileFragments(scene);
  const auto fragment_of = [&](std::size_t part_index, const std::string& name) {
    const auto it = fragment.find(part_index);
    return it != fragment.end() ? it->second : FileNameFragment(name);
  };
  for (const PartDisplacement& d : report.parts) {
    if (!d.moved || report.path.empty()) continue;
    if (!session.MayDraw()) break;
    session.CloseUp(scene, report.path, d, report.planner.interpolation, fragment_of(d.part_index, d.name));
  }
  if (options.charts && !report.path.empty() && !report.parts.empty() && session.MayDraw())
    session.DisplacementPlot(scene, report.path, report.planner.interpolation);
  if (options.charts && report.penetration && !report.path.empty()) {
    for (const PartPenetration& p : report.penetration->parts) {
      if (p.profile.empty() || !AnyDepth(p)) continue;
      if (!session.MayDraw()) break;
      session.DrawChart("depth-" + fragment_of(p.part_index, p.name) + ".png",
                        PenetrationChart(SeriesFromProfile(p, report.path), scene.units),
                        p.name + " along the path: how deep the robot would reach into it at its designed pose "
                                 "(penetration depth" +
                            std::string(p.exact ? "" : ", between its lower and upper bound") +
                            "), the displacement the path uses, and its play.");
    }
  }
  return session.Finish();
}

std::vector<std::filesystem::path> WritePlanReportPage(const Scene& scene, const PlanReport& report,
                                                       const std::filesystem::path& dir,
                                                       const PlanPictureOptions& options) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(RenderBackend::kOsmesa);
  const std::vector<ReportPagePicture> pictures = WritePlanPictures(*renderer, scene, report, dir, options);
  std::vector<std::filesystem::path> files;
  for (const ReportPagePicture& p : pictures) files.push_back(dir / p.file);
  return WritePageWithViewer(MakeReportPage(report, pictures), dir, options, std::move(files));
}

}  // namespace nudge::render
