#pragma once
// The report page's 3D viewer: path.glb (render/gltf_export.h) shown with three.js, playing
// the path, with play/pause, a time scrubber, a visibility box per body (grouped by role,
// from the nodes' extras) and camera orbit, zoom and pan (three.js's OrbitControls).
//
// Everything is beside the page, nothing is fetched from the network: three.js and its
// GLTFLoader and OrbitControls come from Debian's libjs-three, copied into the report folder
// (NUDGE_THREE_JS_DIR, found when nudge was configured). A page opened from disk (file://)
// may not fetch() or XMLHttpRequest the glb next to it (browsers refuse file:// requests),
// but it may run a <script src> beside it: the glb's bytes are written, base64-encoded, into
// path-glb.js (a script that sets window.nudgePathGlb), which the viewer decodes and hands
// to GLTFLoader.parse. A script file rather than the page itself keeps report.html small
// and readable however large the meshes are, and path.glb stays the file for other viewers.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace nudge {

/// The viewer's files beside the page: path-glb.js and the three.js scripts.
std::vector<std::string> ViewerFileNames();

/// The text of path-glb.js for these glb bytes.
std::string ViewerGlbScript(std::string_view glb);

/// Empty when the three.js files are where the build found them, else why the viewer
/// cannot be shown ("three.js (Debian package libjs-three) not found in DIR").
std::string ViewerUnavailableReason();

/// Writes path-glb.js and copies the three.js scripts into `dir` (each atomically,
/// `before_write` called with each file first), unless ViewerUnavailableReason() is not
/// empty; returns the files written. Throws std::filesystem::filesystem_error when one
/// cannot be read or written.
std::vector<std::filesystem::path> WriteViewerFiles(
    const std::filesystem::path& dir, std::string_view glb,
    const std::function<void(const std::filesystem::path&)>& before_write = {});

/// The page's section for the viewer (HTML with its script), or, when `unavailable` is
/// not empty, a paragraph saying so and pointing to path.glb.
std::string ViewerSection(const std::string& unavailable);

}  // namespace nudge
