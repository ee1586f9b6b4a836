#pragma once
// The removal goal's region drawn in the pictures (core/scene/removal_goal.h): what a
// designer needs to see is where "out" begins.
// - `remove: {direction: d}`: the boundary plane (the robot's box lies beyond it in the
//   region: its least d.x is the parts' highest d.x plus the margin) as a rectangle that
//   spans the assembly's box seen along d, and an arrow from its centre along d;
// - `remove: {}`: the assembly's box grown by the margin on every side as a box outline
//   (a robot whose box lies outside it is in the region; the region holds more: a box
//   clear of every part's own box on some axis).

#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "render/render_scene.h"

namespace nudge::render {

struct RegionOutline {
  std::vector<Polyline> lines;  ///< closed loops and edges, tubes of radius `radius`
  std::vector<Arrow> arrows;    ///< with a direction: one, along it
  std::string legend;           ///< what the outline shows, for the legend
};

/// The outline of scene.removal's region; empty (no lines) for a pose goal. `radius` is
/// the tubes' radius and `arrow_length` the direction arrow's length (world units).
RegionOutline RemovalRegionOutline(const Scene& scene, double radius, double arrow_length);

}  // namespace nudge::render
