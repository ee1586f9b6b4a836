#include "render/picture_session.h"

#include <algorithm>
#include <utility>

#include "core/report/report_viewer.h"
#include "core/util/atomic_file.h"
#include "core/util/number_format.h"
#include "render/picture_view.h"
#include "render/png.h"
#include "render/scene_views.h"

namespace nudge::render {

PictureSession::PictureSession(Renderer& renderer, std::filesystem::path dir, const PlanPictureOptions& options)
    : renderer_(renderer), dir_(std::move(dir)), options_(options) {
  settings_.width = options.view.width;
  settings_.height = options.view.height;
  settings_.samples = options.samples;
}

PictureSession::~PictureSession() {
  for (auto& f : pending_)
    if (f.valid()) f.wait();
}

bool PictureSession::MayDraw() {
  // Asked just before a picture would be drawn, so a stop after the last one leaves none
  // out. A picture cannot be stopped half-drawn: one that would end past the deadline by
  // the longest picture's time is not started.
  const auto now = StopSignal::Clock::now();
  longest_ = std::max(longest_, now - began_);
  began_ = now;
  const auto deadline = options_.stop.Deadline();
  const bool stopped = options_.stop.Stopped() || (deadline && now + longest_ > *deadline);
  if (stopped && options_.stopped_early != nullptr) *options_.stopped_early = true;
  return !stopped;
}

void PictureSession::Write(const std::string& file, Image image, std::string caption) {
  if (options_.before_write) options_.before_write(dir_ / file);
  if (pending_.size() >= 2) {
    pending_.front().get();  // rethrows a failed write
    pending_.erase(pending_.begin());
  }
  pending_.push_back(std::async(std::launch::async, [path = dir_ / file, image = std::move(image), this] {
    WritePng(path, image, options_.png);
  }));
  pictures_.push_back({file, std::move(caption)});
}

void PictureSession::Draw(const std::string& file, const PictureView& view, std::string caption) {
  Write(file, RenderPicture(renderer_, view, settings_), std::move(caption));
}

void PictureSession::DrawChart(const std::string& file, const ChartSpec& chart, std::string caption) {
  Write(file, RenderChart(chart), std::move(caption));
}

void PictureSession::Overview(const Scene& scene, const Path& path, const std::vector<PartDisplacement>& parts) {
  Draw("overview.png", OverviewView(scene, path, parts, options_.view),
       path.empty() ? "The scene with the robot at start (opaque) and goal (translucent)."
                    : "The whole scene along the path: the robot at start (opaque) and at poses along the path "
                      "(translucent, numbered), the trace of its reference point, and red arrows where the moved "
                      "parts have to go (drawn longer than the move).");
}

void PictureSession::CloseUp(const Scene& scene, const Path& path, const PartDisplacement& part,
                             ObstacleInterpolation interpolation, const std::string& fragment, std::string caption) {
  const std::string u = UnitsName(scene.units);
  if (caption.empty())
    caption = "This path moved " + part.name + " " + FormatLength(part.max_displacement) + " " + u + " towards " +
              DescribeDirection(part.displacement_at_max) + " (at most its play " + FormatLength(part.play) + " " + u +
              ")";
  caption += ": as designed (faint orange), where this path puts it (solid orange, the red arrow between them) "
             "and the robot where it takes the room.";
  Draw("closeup-" + fragment + ".png", CloseUpView(renderer_, scene, path, part, interpolation, options_.view),
       std::move(caption));
}

void PictureSession::DisplacementPlot(const Scene& scene, const Path& path, ObstacleInterpolation interpolation) {
  DrawChart("displacement.png", DisplacementChart(scene, path, interpolation),
            "Displacement of each active part along the path" +
                std::string(interpolation == ObstacleInterpolation::kTeleport
                                ? " (teleportation: each segment holds its end's offsets)."
                                : "."));
}

std::vector<ReportPagePicture> PictureSession::Finish() {
  for (auto& f : pending_) f.get();
  pending_.clear();
  return pictures_;
}

std::vector<std::filesystem::path> WritePageWithViewer(ReportPage page, const std::filesystem::path& dir,
                                                       const PlanPictureOptions& options,
                                                       std::vector<std::filesystem::path> files) {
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
