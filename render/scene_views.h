#pragma once
// The pictures nudge draws of a scene and a plan, as PictureViews (render/picture_view.h)
// built from core types, with the role colours of render/colour.h:
//   - passive parts light grey, translucent; active parts orange; the robot blue;
//   - an active part displaced in the configuration shown: orange at its displaced pose,
//     its original pose a translucent orange ghost, and a red arrow from the ghost's centre
//     to the displaced centre, drawn over everything (its true length in close-ups and
//     configuration views, but at least a visible fraction of the view: the label gives
//     the exact value);
//   - along a path: translucent robot poses evenly spaced by the distance the reference
//     point travels, and the trace of the reference point as a dark blue tube.
//
// Views are orthographic by default (a scale bar is then exact everywhere) and framed with
// FrameCamera on the geometry they are about, the bottom band left free for the legend
// and scale bar.

#include <string>
#include <vector>

#include "core/space/configuration.h"
#include "core/analysis/part_displacement.h"
#include "core/space/plan_result.h"
#include "core/scene/scene.h"
#include "render/camera.h"
#include "render/picture_view.h"
#include "render/renderer.h"

namespace nudge::render {

struct ViewOptions {
  int width = 1600;
  int height = 1200;
  Shading shading = Shading::kFlat;
  FramingOptions framing;
  /// Robot poses drawn along the path in the overview, start and goal included (>= 2).
  int robot_poses = 6;
  /// The overview looks along minus this (from the front right, above).
  Eigen::Vector3d overview_from = Eigen::Vector3d(0.9, -1.3, 0.8);
};

/// The whole scene along a path: every part at its original pose, the robot at start
/// (opaque) and at robot_poses - 1 more poses to the goal (translucent), the trace, and
/// for each part that moved an arrow along its displacement at its largest. Labels name
/// every part (moved ones with their displacement) and the robot. An empty path shows the
/// robot at start and goal.
/// A removal goal's region is outlined in green (render/removal_region_outline.h), with a
/// legend entry saying what the outline is.
PictureView OverviewView(const Scene& scene, const Path& path, const std::vector<PartDisplacement>& parts,
                         const ViewOptions& options = {});

/// The close-up of one active part at the configuration of its largest displacement
/// (path[part.configuration_at_max] = c): the part displaced there (orange), its ghost at
/// the designed pose (translucent orange, drawn over everything), the red arrow from the
/// ghost's centre along the displacement (true length when that is at least 6% of the
/// view, else lengthened up to the displaced part's far side or 12% of the view, and
/// labelled "arrow drawn longer than the move"), the robot where it needs that
/// displacement: on the motion that holds c's offsets (with teleportation the segment into
/// c, with linear interpolation the segments on either side), the robot pose (64 steps a
/// segment) whose world box is closest to the part's centre, or c's own pose on a
/// one-configuration path. Framed on the part at both poses and on the robot there; a
/// section box 10% of that size larger on every side cuts everything else (passive parts
/// faint grey, other active parts that reach into it pale orange). The view direction:
/// among the cube's 26 directions, the part's principal axes and those turned at right
/// angles to the displacement, the ones that see the arrow at least 85% side-on, ranked
/// by side-on, oblique and from above; the best 12 are probe-rendered with `renderer`
/// (96 pixels wide, one sample) and the one showing most of the displaced part, of the
/// robot and of where they meet wins. Labels: the arrow (length and direction in words),
/// the part, the robot; an axis triad.
PictureView CloseUpView(Renderer& renderer, const Scene& scene, const Path& path, const PartDisplacement& part,
                        ObstacleInterpolation interpolation, const ViewOptions& options = {});

/// The robot pose CloseUpView shows for `part`, and a description of where it lies
/// ("configuration 2", "between configurations 1 and 2").
struct BindingPose {
  Pose robot;
  std::string where;
};
BindingPose FindBindingPose(const Scene& scene, const Path& path, const PartDisplacement& part,
                            ObstacleInterpolation interpolation);

/// The scene in one configuration (`nudge render`): every part, active ones at their
/// offsets with ghosts and arrows where displaced, the robot there; framed on the whole
/// scene. `configuration` must have one offset per active part.
PictureView ConfigurationView(const Scene& scene, const Configuration& configuration, const std::string& title,
                              const ViewOptions& options = {});

/// The close-up of a failed search's closest configuration (core/analysis/failure_diagnosis.h,
/// closest.png): the robot there (blue), the parts in contact there (`contacts`, scene part
/// indices: passive ones opaque grey, active ones orange at their offsets with their
/// ghosts), framed on the robot and on the pieces of those parts within half the robot's
/// middle extent of its box (a large plate or housing does not fill the picture; a long
/// peg lying across one still shows its length); a section box 10% of
/// that size larger on every side cuts everything else (other parts faint). The robot at
/// its goal pose is a translucent ghost when it lies in the section, and a dark blue arrow
/// points from the robot towards the goal position (at most a third of the view,
/// labelled with the distance). Labels: the robot, each part in contact ("in the way").
/// Seen from the overview's direction.
PictureView ClosestView(const Scene& scene, const Configuration& closest, const std::vector<std::size_t>& contacts,
                        const std::string& title, const ViewOptions& options = {});

/// "1.6 mm towards +x" (3 significant digits; units "units" for an OMPL.app problem).
std::string DisplacementText(const Eigen::Vector3d& displacement, Units units);

}  // namespace nudge::render
