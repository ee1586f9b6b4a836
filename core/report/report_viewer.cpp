#include "core/report/report_viewer.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <system_error>

#include "core/util/atomic_file.h"

#ifndef NUDGE_THREE_JS_DIR
#define NUDGE_THREE_JS_DIR ""
#endif

namespace nudge {
namespace {

namespace fs = std::filesystem;

constexpr const char* kGlbScript = "path-glb.js";

/// The libjs-three files (relative to NUDGE_THREE_JS_DIR) and their names beside the page.
struct ThreeFile {
  const char* source;
  const char* name;
};
constexpr ThreeFile kThreeFiles[] = {
    {"build/three.min.js", "three.min.js"},
    {"examples/js/loaders/GLTFLoader.js", "three-GLTFLoader.js"},
    {"examples/js/controls/OrbitControls.js", "three-OrbitControls.js"},
};

std::string Base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string ReadWhole(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw fs::filesystem_error("cannot read", file, std::make_error_code(std::errc::no_such_file_or_directory));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The viewer's script. Plain ES5 on the globals that three.min.js and the two example
// scripts define (THREE, THREE.GLTFLoader, THREE.OrbitControls of three.js r111).
constexpr const char* kViewerScript = R"js(
(function () {
  'use strict';
  var box = document.getElementById('nudge-viewer');
  var status = document.getElementById('nudge-viewer-status');
  function say(text) { status.textContent = text; }
  if (typeof THREE === 'undefined' || !THREE.GLTFLoader || !THREE.OrbitControls || !window.nudgePathGlb) {
    say('The 3D view needs three.min.js, three-GLTFLoader.js, three-OrbitControls.js and path-glb.js beside this page.');
    return;
  }
  var renderer;
  try {
    renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  } catch (e) {
    say('This browser cannot show the 3D view (no WebGL); path.glb opens in any glTF viewer.');
    return;
  }
  var width = box.clientWidth, height = box.clientHeight;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  box.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 0.9));
  var camera = new THREE.PerspectiveCamera(35, width / height, 0.01, 1000);
  var headlight = new THREE.DirectionalLight(0xffffff, 0.6);
  camera.add(headlight);
  scene.add(camera);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);

  var binary = atob(window.nudgePathGlb);
  var bytes = new Uint8Array(binary.length);
  for (var i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);

  var play = document.getElementById('nudge-play');
  var scrubber = document.getElementById('nudge-time');
  var timeText = document.getElementById('nudge-time-text');
  var partsBox = document.getElementById('nudge-viewer-parts');
  var mixer = null, duration = 0, time = 0, playing = false, keyTimes = [];
  var clock = new THREE.Clock();

  function showTime() {
    if (!mixer) return;
    mixer.setTime(time);
    scrubber.value = String(Math.round(1000 * time / duration));
    var k = 0;
    while (k + 1 < keyTimes.length && keyTimes[k + 1] <= time) ++k;
    timeText.textContent = time.toFixed(2) + ' s of ' + duration.toFixed(0) + ' s: ' +
        (k + 1 < keyTimes.length ? 'from configuration ' + k + ' to ' + (k + 1)
                                 : 'configuration ' + k + ' (the goal)');
  }
  function setPlaying(on) {
    playing = on && mixer !== null;
    play.textContent = playing ? 'Pause' : 'Play';
  }
  play.addEventListener('click', function () {
    if (!playing && time >= duration) time = 0;
    setPlaying(!playing);
  });
  scrubber.addEventListener('input', function () {
    setPlaying(false);
    time = duration * Number(scrubber.value) / 1000;
    showTime();
  });

  function addToggle(node) {
    var role = node.userData.nudge_role;
    var label = document.createElement('label');
    var check = document.createElement('input');
    check.type = 'checkbox';
    check.checked = true;
    check.addEventListener('change', function () { node.visible = check.checked; });
    label.appendChild(check);
    label.appendChild(document.createTextNode(' ' + node.name + ' (' + role +
        (role === 'active' ? ', play ' + node.userData.play : '') + ')'));
    label.className = 'nudge-toggle nudge-' + role;
    partsBox.appendChild(label);
  }

  new THREE.GLTFLoader().parse(bytes.buffer, '', function (gltf) {
    var root = gltf.scene;
    scene.add(root);
    root.traverse(function (node) {
      if (node.userData && node.userData.nudge_role) addToggle(node);
      if (node.isMesh && node.material.transparent) node.material.depthWrite = false;
    });
    // Framed on the whole motion: the bodies' box at five times along the path.
    var bounds = new THREE.Box3().setFromObject(root);
    if (gltf.animations.length > 0) {
      var framing = new THREE.AnimationMixer(root), d = gltf.animations[0].duration;
      framing.clipAction(gltf.animations[0]).play();
      for (var k = 0; k <= 4; ++k) {
        framing.setTime(d * k / 4);
        root.updateMatrixWorld(true);
        bounds.expandByObject(root);
      }
      framing.stopAllAction();
      framing.uncacheRoot(root);
    }
    var centre = bounds.getCenter(new THREE.Vector3());
    var radius = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 1e-9);
    camera.near = radius / 100;
    camera.far = radius * 100;
    camera.position.copy(centre).add(new THREE.Vector3(1.0, 0.7, 1.3).normalize().multiplyScalar(radius * 2.4));
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
    if (gltf.animations.length > 0) {
      var clip = gltf.animations[0];
      mixer = new THREE.AnimationMixer(root);
      mixer.clipAction(clip).play();
      duration = clip.duration;
      keyTimes = clip.tracks.length > 0 ? Array.prototype.slice.call(clip.tracks[0].times) : [];
      showTime();
      setPlaying(true);
      say('');
    } else {
      play.disabled = true;
      scrubber.disabled = true;
      say('No path: the scene at the robot\'s start pose.');
    }
    box.setAttribute('data-ready', 'yes');
  }, function (error) {
    say('path.glb could not be read: ' + error);
    console.error('nudge viewer: ' + error);
  });

  // For a test or a script: window.nudgeViewer.show(t) pauses at t seconds.
  window.nudgeViewer = {
    show: function (t) { setPlaying(false); time = Math.min(Math.max(t, 0), duration); showTime(); },
    duration: function () { return duration; }
  };

  function frame() {
    requestAnimationFrame(frame);
    var dt = clock.getDelta();
    if (playing) {
      time += dt;
      if (time >= duration) { time = duration; setPlaying(false); }
      showTime();
    }
    renderer.render(scene, camera);
  }
  frame();
})();
)js";

}  // namespace

std::vector<std::string> ViewerFileNames() {
  std::vector<std::string> names = {kGlbScript};
  for (const ThreeFile& f : kThreeFiles) names.push_back(f.name);
  return names;
}

std::string ViewerGlbScript(std::string_view glb) {
  return "// The bytes of path.glb for report.html's 3D viewer (a page opened from disk may not\n"
         "// fetch the file itself). Written by nudge.\nwindow.nudgePathGlb = '" +
         Base64(glb) + "';\n";
}

std::string ViewerUnavailableReason() {
  const fs::path dir(NUDGE_THREE_JS_DIR);
  for (const ThreeFile& f : kThreeFiles)
    if (dir.empty() || !fs::is_regular_file(dir / f.source))
      return "three.js (Debian package libjs-three) not found" +
             (dir.empty() ? std::string(" when nudge was built") : " in " + dir.string());
  return "";
}

std::vector<fs::path> WriteViewerFiles(const fs::path& dir, std::string_view glb,
                                       const std::function<void(const fs::path&)>& before_write) {
  if (!ViewerUnavailableReason().empty()) return {};
  std::vector<fs::path> written;
  const auto write = [&](const std::string& name, std::string_view text) {
    if (before_write) before_write(dir / name);
    WriteFileAtomically(dir / name, text);
    written.push_back(dir / name);
  };
  for (const ThreeFile& f : kThreeFiles) write(f.name, ReadWhole(fs::path(NUDGE_THREE_JS_DIR) / f.source));
  write(kGlbScript, ViewerGlbScript(glb));
  return written;
}

std::string ViewerSection(const std::string& unavailable) {
  std::string o = "<h2>3D view</h2>\n";
  if (!unavailable.empty())
    return o + "<p>No 3D view here: " + unavailable +
           ". The model and its motion are in <a href=\"path.glb\">path.glb</a> (glTF 2.0: Blender, or any "
           "glTF viewer).</p>\n";
  o += "<style>\n"
       "#nudge-viewer{position:relative;width:100%;height:540px;border:1px solid #ccc;background:#fff}\n"
       "#nudge-viewer canvas{display:block}\n"
       "#nudge-viewer-status{position:absolute;left:.8em;top:.5em;color:#444}\n"
       "#nudge-viewer-controls{margin:.4em 0;display:flex;gap:.8em;align-items:center}\n"
       "#nudge-time{flex:1}\n"
       ".nudge-toggle{margin-right:1.2em;white-space:nowrap}\n"
       ".nudge-robot{color:#2661e6}.nudge-active{color:#d96a00}.nudge-passive{color:#666}\n"
       "</style>\n"
       "<div id=\"nudge-viewer\"><span id=\"nudge-viewer-status\">Loading the 3D view...</span></div>\n"
       "<div id=\"nudge-viewer-controls\"><button id=\"nudge-play\" type=\"button\">Play</button>"
       "<input id=\"nudge-time\" type=\"range\" min=\"0\" max=\"1000\" value=\"0\" aria-label=\"time along the "
       "path\"><span id=\"nudge-time-text\"></span></div>\n"
       "<div id=\"nudge-viewer-parts\"></div>\n"
       "<p><small>Drag to orbit, scroll to zoom, right-drag to pan. The robot moves at constant speed (the "
       "whole path in 10 s); with teleportation the parts jump at the start of a segment. The same model: "
       "<a href=\"path.glb\">path.glb</a> (glTF 2.0, for Blender or any glTF viewer).</small></p>\n"
       "<script src=\"three.min.js\"></script>\n<script src=\"three-GLTFLoader.js\"></script>\n"
       "<script src=\"three-OrbitControls.js\"></script>\n<script src=\"path-glb.js\"></script>\n<script>";
  o += kViewerScript;
  o += "</script>\n";
  return o;
}

}  // namespace nudge
