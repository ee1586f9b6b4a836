#pragma once
// report.html: the page a designer reads after `nudge plan`, written next to report.json.
// Text only (no GL): a summary table (status, times, seed, settings), the pictures and
// charts the render layer wrote (render/plan_pictures.h), and per active part one sentence
// saying what to change ("screw-B must move 1.6 mm towards +x (play 3 mm)."; "screw-A need
// not move."). The page is self-contained HTML5 with inline CSS; pictures are linked by
// file name, relative to the page.
//
// The sentences claim "must move" only for a solved (verified) path; for an unverified one
// they say what the unverified path used; with no path they say nothing can be concluded.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/solve/min_play_search.h"
#include "core/analysis/plan_report.h"
#include "core/util/number_format.h"  // FormatLength, the page's lengths
#include "core/util/units.h"

namespace nudge {

struct ReportPagePicture {
  std::string file;     ///< relative to the page ("overview.png")
  std::string caption;
};

struct ReportPagePart {
  std::string name;
  double play = 0.0;
  double max_displacement = 0.0;
  Eigen::Vector3d displacement_at_max = Eigen::Vector3d::Zero();
  bool moved = false;
  /// From `nudge min-play`: the smallest play that succeeded.
  std::optional<double> min_play;
  /// From the necessity test (--needed, min-play): with the evidence of a "needed".
  std::optional<bool> needed;
  int needed_trials = 0;
  double needed_time_s = 0.0;
  double needed_tested_play = 0.0;  ///< the part's play in those trials (0: fixed in place)
  bool needed_proven = false;       ///< needed by proof: it overlaps the robot at start or goal
  /// From the penetration-depth post-pass, when it ran.
  bool has_depth = false;
  double depth_lower = 0.0;
  double depth_upper = 0.0;
  double depth_used = 0.0;  ///< the displacement the path used at the deepest sample
  bool depth_bound_holds = true;
};

struct ReportPage {
  std::string scene_name;
  std::string scene_file;
  std::string nudge_version;
  std::string status;   ///< report.json's status
  std::string message;  ///< why, when not solved (may be empty)
  Units units = Units::kUnspecified;
  bool has_path = false;
  /// Rows of the summary table after status: ("search time", "0.42 s"), ("seed", "7"), ...
  std::vector<std::pair<std::string, std::string>> summary;
  /// Rows of the settings table: ("extend", "manhattan-with-robot"), ...
  std::vector<std::pair<std::string, std::string>> settings;
  std::vector<ReportPagePart> parts;
  std::vector<ReportPagePicture> pictures;
  /// Paragraphs after the sentences (e.g. min-play's "a failure is not a proof").
  std::vector<std::string> notes;
  /// HTML of the 3D viewer's section (core/report/report_viewer.h), shown after the notes;
  /// empty: none.
  std::string viewer_html;
};

/// The page's data from a plan report (pictures added by the caller).
ReportPage MakeReportPage(const PlanReport& report, std::vector<ReportPagePicture> pictures = {});

/// The page of a `nudge min-play` run: per part the displacement its best path needed,
/// its minimal play and the necessity verdict; the disclaimer about failures as a note.
ReportPage MakeMinPlayPage(const Scene& scene, const MinPlayResult& result,
                           const MinPlaySettings& settings, const std::string& status);

/// The sentences for one part, e.g. "tab must move 1.6 mm towards +x (play 3 mm); it needs
/// a play of at least 1.5 mm.", followed (when known) by the necessity verdict with its
/// evidence and the penetration depth at the part's own pose.
std::string PartSentence(const ReportPagePart& part, Units units, const std::string& status);

/// The whole page.
std::string ReportHtml(const ReportPage& page);

/// Text with &, <, >, " and ' escaped for HTML.
std::string HtmlEscape(std::string_view text);

}  // namespace nudge
