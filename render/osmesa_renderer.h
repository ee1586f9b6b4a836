#pragma once
// Internal to render/: the OSMesa backend of Renderer (Mesa's off-screen software
// rendering, llvmpipe; Debian's libosmesa6). It creates an OpenGL 3.3 core context with
// no window and no display and draws into framebuffer objects (render/gl_scene_drawer.h).
// Callers use MakeRenderer(RenderBackend::kOsmesa) (render/renderer.h).

#include <memory>

#include "render/renderer.h"

namespace nudge::render {

/// Throws std::runtime_error when OSMesa cannot create or bind a GL 3.3 core context, or
/// lacks a function the drawer needs.
std::unique_ptr<Renderer> MakeOsmesaRenderer();

}  // namespace nudge::render
