#include "render/plan_pictures.h"

#include <algorithm>
#include <future>
#include <map>
#include <set>
#include <utility>

#include "core/util/atomic_file.h"
#include "core/util/number_format.h"
#include "core/report/report_viewer.h"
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

// PNG encoding (zlib) costs more than rendering a picture: each picture is encoded and
// written on a thread of its own while the next one renders, at most two at a time.
class PngWriter {
 public:
  explicit PngWriter(PngOptions options) : options_(options) {}
  ~PngWriter() {
    for (auto& f : pending_)
      if (f.valid()) f.wait();
  }
  void Write(std::filesystem::path file, Image image) {
    if (pending_.size() >= 2) {
      pending_.front().get();  // rethrows a failed write
      pending_.erase(pending_.begin());
    }
    pending_.push_back(std::async(std::launch::async, [file = std::move(file), image = std::move(image), this] {
      WritePng(file, image, options_);
    }));
  }
  void Finish() {
    for (auto& f : pending_) f.get();
    pending_.clear();
  }

 private:
  PngOptions options_;
  std::vector<std::future<void>> pending_;
};

bool AnyDepth(const PartPenetration& p) {
  return std::any_of(p.profile.begin(), p.profile.end(),
                     [](const DepthSample& d) { return d.upper > 0.0 || d.used > 0.0; });
}

}  // namespace

std::vector<ReportPagePicture> WritePlanPictures(Renderer& renderer, const Scene& scene, const PlanReport& report,
                                                 const std::filesystem::path& dir,
                                                 const PlanPictureOptions& options) {
  std::vector<ReportPagePicture> out;
  RenderSettings settings;
  settings.width = options.view.width;
  settings.height = options.view.height;
  settings.samples = options.samples;
  const std::string u = UnitsName(scene.units);
  PngWriter writer(options.png);
  const auto write = [&](const std::string& file, Image image) {
    if (options.before_write) options.before_write(dir / file);
    writer.Write(dir / file, std::move(image));
  };
  // Asked just before a picture would be drawn, so a stop after the last one leaves none out.
  // A picture is not started when the longest one drawn so far would end past the deadline:
  // a picture cannot be stopped half-drawn, so that would overrun the limit by its time.
  auto longest = StopSignal::Clock::duration::zero();
  auto began = StopSignal::Clock::now();
  const auto interrupted = [&] {
    const auto now = StopSignal::Clock::now();
    longest = std::max(longest, now - began);
    began = now;
    const auto deadline = options.stop.Deadline();
    const bool stopped = options.stop.Stopped() || (deadline && now + longest > *deadline);
    if (stopped && options.stopped_early != nullptr) *options.stopped_early = true;
    return stopped;
  };

  if (!interrupted()) {
    const PictureView view = OverviewView(scene, report.path, report.parts, options.view);
    write("overview.png", RenderPicture(renderer, view, settings));
    out.push_back({"overview.png", report.path.empty()
                                       ? "The scene with the robot at start (opaque) and goal (translucent)."
                                       : "The whole scene along the path: the robot at start (opaque) and at poses "
                                         "along the path (translucent), the trace of its reference point, and red "
                                         "arrows where the moved parts have to go (drawn longer than the move)."});
  }
  if (report.diagnosis && report.path.empty() && !interrupted()) {
    const FailureDiagnosis& d = *report.diagnosis;
    std::string way;
    for (const DiagnosedContact& c : d.contacts) way += (way.empty() ? "" : ", ") + c.name;
    const std::string title = scene.name + ": closest to the goal, " + FormatLength(d.position_distance) + " " + u +
                              " away" + (way.empty() ? "" : "; in the way: " + way);
    write("closest.png", RenderPicture(renderer, ConfigurationView(scene, d.closest, title, options.view), settings));
    out.push_back({"closest.png", "Where the search came closest to the goal: the robot there, the active parts at "
                                  "their offsets there. " + DescribeDiagnosis(d, scene.units)[1]});
  }
  const std::map<std::size_t, std::string> fragment = PartFileFragments(scene);
  const auto fragment_of = [&](std::size_t part_index, const std::string& name) {
    const auto it = fragment.find(part_index);
    return it != fragment.end() ? it->second : FileNameFragment(name);
  };
  for (const PartDisplacement& d : report.parts) {
    if (!d.moved || report.path.empty()) continue;
    if (interrupted()) break;
    const std::string file = "closeup-" + fragment_of(d.part_index, d.name) + ".png";
    const PictureView view = CloseUpView(renderer, scene, report.path, d, report.planner.interpolation, options.view);
    write(file, RenderPicture(renderer, view, settings));
    out.push_back({file, "This path moved " + d.name + " " + FormatLength(d.max_displacement) + " " + u + " towards " +
                             DescribeDirection(d.displacement_at_max) + " (at most its play " + FormatLength(d.play) +
                             " " + u + "): as designed (faint orange), where this path puts it (solid orange, the "
                             "red arrow between them) and the robot where it takes the room."});
  }
  if (options.charts && !report.path.empty() && !report.parts.empty() && !interrupted()) {
    const ChartSpec spec = DisplacementChart(scene, report.path, report.planner.interpolation);
    write("displacement.png", RenderChart(spec));
    out.push_back({"displacement.png", "Displacement of each active part along the path" +
                                           std::string(report.planner.interpolation == ObstacleInterpolation::kTeleport
                                                           ? " (teleportation: each segment holds its end's offsets)."
                                                           : ".")});
  }
  if (options.charts && report.penetration && !report.path.empty()) {
    for (const PartPenetration& p : report.penetration->parts) {
      if (p.profile.empty() || !AnyDepth(p)) continue;
      if (interrupted()) break;
      const std::string file = "depth-" + fragment_of(p.part_index, p.name) + ".png";
      write(file, RenderChart(PenetrationChart(SeriesFromProfile(p, report.path), scene.units)));
      out.push_back({file, p.name + " along the path: how deep the robot would reach into it at its designed "
                                    "pose (penetration depth" +
                               std::string(p.exact ? "" : ", between its lower and upper bound") +
                               "), the displacement the path uses, and its play."});
    }
  }
  writer.Finish();
  return out;
}

std::vector<std::filesystem::path> WritePlanReportPage(const Scene& scene, const PlanReport& report,
                                                       const std::filesystem::path& dir,
                                                       const PlanPictureOptions& options) {
  std::unique_ptr<Renderer> renderer = MakeRenderer(RenderBackend::kOsmesa);
  const std::vector<ReportPagePicture> pictures = WritePlanPictures(*renderer, scene, report, dir, options);
  std::vector<std::filesystem::path> files;
  for (const ReportPagePicture& p : pictures) files.push_back(dir / p.file);
  ReportPage page = MakeReportPage(report, pictures);
  // The 3D view copies three.js (about 1 MB, each file synced to disk): like a picture, it
  // is not started once the stop is reached, and the page then says so.
  if (options.path_glb != nullptr && options.stop.Stopped()) {
    page.viewer_html = ViewerSection(options.stop.Interrupted() ? "the run was interrupted before it was written"
                                                                : "the time limit ran out before it was written");
  } else if (options.path_glb != nullptr) {
    for (const auto& file : WriteViewerFiles(dir, *options.path_glb, options.before_write)) files.push_back(file);
    page.viewer_html = ViewerSection(ViewerUnavailableReason());
  }
  if (options.before_write) options.before_write(dir / "report.html");
  WriteFileAtomically(dir / "report.html", ReportHtml(page));
  files.push_back(dir / "report.html");
  return files;
}

}  // namespace nudge::render
