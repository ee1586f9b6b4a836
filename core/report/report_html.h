#pragma once
// report.html: the page a designer reads after `nudge plan`, written next to report.json.
// Text only (no GL): a summary table (status, times, seed, settings), the pictures and
// charts the render layer wrote (render/plan_pictures.h), and per active part one sentence
// saying what the path did ("This path moved screw-B 1.6 mm towards +x (at most its play
// 3 mm)."; "screw-A need not move."). The page is self-contained HTML5 with inline CSS;
// pictures are linked by file name, relative to the page.
//
// Honest wording (issue 22): a path's displacement is what this path moved, at most the
// play, never what a part "must move" (another path may need less); the quick least
// displacement is "this path needs at least", an upper bound on the least play, and only
// `nudge min-play`'s answer is the least play found. "Must move" is said only of a part
// the necessity test found needed (with its evidence). For an unverified path the
// sentences say what that path used; with no path, where the search came closest.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/solve/min_play_search.h"
#include "core/solve/min_play_status.h"
#include "core/analysis/plan_report.h"
#include "core/util/number_format.h"  // FormatLength, the page's lengths
#include "core/geometry/pose.h"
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
  /// From `nudge plan`: the quick least displacement along its path (an upper bound on
  /// the least play; core/analysis/least_displacement.h).
  std::optional<double> least_displacement;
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

/// One configuration of the page's path table: the robot's position and its rotation as
/// a turn about an axis (the quaternion is in path.csv and report.json).
struct ReportPagePose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  AxisAngleDeg turn;
};

/// What the page's path is: what its sentences may claim.
enum class PagePath {
  kVerified,    ///< a solved plan, or a min-play run with a path for every part
  kUnverified,  ///< the search found a path that failed the re-verification
  kNone,        ///< no path
};

struct ReportPage {
  std::string scene_name;
  std::string scene_file;
  std::string nudge_version;
  std::string status;   ///< report.json's status, word for word
  std::string status_text;  ///< the status in a sentence (the page's coloured line)
  std::string message;  ///< why, when not solved (may be empty)
  Units units = Units::kUnspecified;
  bool has_path = false;
  PagePath path = PagePath::kNone;
  /// Where a search that found no path came closest (DescribeDiagnosis); empty otherwise.
  std::vector<std::string> diagnosis;
  /// The path's configurations, for the page's path table (at most kPagePoses; the rest
  /// is in path.csv).
  std::vector<ReportPagePose> poses;
  std::size_t path_size = 0;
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

inline constexpr std::size_t kPagePoses = 200;

/// The page's data from a plan report (pictures added by the caller).
ReportPage MakeReportPage(const PlanReport& report, std::vector<ReportPagePicture> pictures = {});

/// The page of a `nudge min-play` run: per part the displacement its best path needed,
/// its minimal play and the necessity verdict; the disclaimer about failures as a note.
/// `options`: the planner settings of its trials (the Settings table).
ReportPage MakeMinPlayPage(const Scene& scene, const MinPlayResult& result, const MinPlaySettings& settings,
                           MinPlayStatus status, const PlannerOptions& options);

/// The sentences for one part, e.g. "This path moved tab 1.6 mm towards +x (at most its
/// play 3 mm); a play of 1.5 mm was enough.", followed (when known) by the necessity
/// verdict with its evidence and the penetration depth at the part's own pose.
std::string PartSentence(const ReportPagePart& part, Units units, PagePath path);

/// The whole page.
std::string ReportHtml(const ReportPage& page);

/// Text with &, <, >, " and ' escaped for HTML.
std::string HtmlEscape(std::string_view text);

}  // namespace nudge
