#!/usr/bin/env python3
"""The report page's 3D viewer in a real browser: headless Chromium opens report.html from
disk (file://, as a designer would), the test fails on any console error, exception or
failed load, and a screenshot of the viewer must show the model: not blank, and the robot's
blue (render/colour.h's Palette::kRobot) and an active part's orange present.

Chromium is driven over the DevTools protocol on a pipe (--remote-debugging-pipe: requests
and events as NUL-terminated JSON on file descriptors 3 and 4), so only Python's standard
library is needed. Skips (exit code 77, ctest's SKIP_RETURN_CODE) when chromium is absent.

With COMMAND min-play, the page is `nudge min-play`'s (iteration-capped, no time limit):
its witness path's pictures (overview, the needed part's close-up) must be on the page and
beside it, and its path.glb must pass tests/tools/glb_structure.py's check.

usage: viewer_browser_test.py NUDGE_BINARY SCENE SCRATCH_DIR [plan|min-play]
"""

import base64
import fcntl
import json
import os
import shutil
import struct
import subprocess
import sys
import time
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from glb_structure import glb_problems  # noqa: E402

SKIP = 77


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


class DevTools:
    """A minimal DevTools protocol client over --remote-debugging-pipe."""

    def __init__(self, chromium, user_dir):
        # The browser reads fd 3 and writes fd 4: the pipe ends are first moved above them
        # so that putting one in place cannot overwrite another.
        def high(fd):
            moved = fcntl.fcntl(fd, fcntl.F_DUPFD, 10)
            os.close(fd)
            return moved
        to_browser_r, self.to_browser = map(high, os.pipe())
        self.from_browser, from_browser_w = map(high, os.pipe())
        self.process = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--remote-debugging-pipe",
             "--user-data-dir=" + user_dir, "--no-first-run", "--no-default-browser-check",
             "--disable-extensions", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
             "--window-size=1000,900", "--hide-scrollbars", "about:blank"],
            pass_fds=(3, 4), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            preexec_fn=lambda: (os.dup2(to_browser_r, 3), os.dup2(from_browser_w, 4)))
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.next_id = 0
        self.buffer = b""
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                fail("the browser did not answer in time")
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                fail("the browser closed the pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout=30.0):
        self.next_id += 1
        request = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            request["sessionId"] = session
        os.write(self.to_browser, json.dumps(request).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            message = self._read_message(deadline)
            if message.get("id") == self.next_id:
                if "error" in message:
                    fail(method + ": " + json.dumps(message["error"]))
                return message.get("result", {})
            self.events.append(message)

    def close(self):
        try:
            os.write(self.to_browser, json.dumps({"id": 0, "method": "Browser.close"}).encode() + b"\0")
            self.process.wait(timeout=10)
        except Exception:
            self.process.kill()
            self.process.wait()


def console_errors(events):
    """Console errors, uncaught exceptions and failed loads among the events."""
    errors = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            errors.append("console." + params["type"] + ": " +
                          " ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            errors.append("exception: " + details.get("exception", {}).get("description", details.get("text", "")))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            entry = params["entry"]
            errors.append("log: " + entry.get("text", "") + " " + entry.get("url", ""))
    return errors


def decode_png(data):
    """RGBA or RGB rows of an 8-bit PNG (what Chromium's screenshots are)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("the screenshot is not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6) or body[12] != 0:
                fail("unexpected PNG layout (depth %d, colour type %d)" % (depth, colour))
            channels = 4 if colour == 6 else 3
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(line)
        previous = line
    return width, height, channels, rows


def hue_saturation(r, g, b):
    mx, mn = max(r, g, b), min(r, g, b)
    if mx == 0 or mx == mn:
        return 0.0, 0.0, mx / 255.0
    d = mx - mn
    if mx == r:
        h = 60.0 * (((g - b) / d) % 6)
    elif mx == g:
        h = 60.0 * ((b - r) / d + 2)
    else:
        h = 60.0 * ((r - g) / d + 4)
    return h, d / mx, mx / 255.0


def main():
    if len(sys.argv) not in (4, 5):
        print(__doc__)
        return 2
    nudge, scene, scratch = sys.argv[1:4]
    command = sys.argv[4] if len(sys.argv) == 5 else "plan"
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("SKIP: chromium is not installed (Debian package chromium; CI installs it)")
        return SKIP
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    out = os.path.join(scratch, "report")
    if command == "plan":
        args = [nudge, "plan", scene, "-o", out, "--seed", "1", "--max-iterations", "100000",
                "--time-limit", "0", "--no-penetration-depth"]
    else:
        args = [nudge, "min-play", scene, "-o", out, "--seed", "1", "--trials", "1", "--precision", "0.2",
                "--max-iterations", "4000", "--time-limit", "0"]
    run = subprocess.run(args, capture_output=True, text=True)
    if run.returncode not in (0, 1) or (command == "plan" and run.returncode != 0):
        fail("nudge %s exited %d:\n%s%s" % (command, run.returncode, run.stdout, run.stderr))
    for name in ("path.glb", "path-glb.js", "three.min.js", "three-GLTFLoader.js", "three-OrbitControls.js",
                 "overview.png"):
        if not os.path.isfile(os.path.join(out, name)):
            fail(name + " is not in the report folder:\n" + run.stdout + run.stderr)
    if command == "min-play":
        with open(os.path.join(out, "report.html"), encoding="utf-8") as f:
            page = f.read()
        closeups = [n for n in os.listdir(out) if n.startswith("closeup-") and n.endswith(".png")]
        if not closeups:
            fail("min-play drew no close-up of a needed part:\n" + run.stdout)
        for name in ["overview.png"] + closeups:
            if '<img src="%s"' % name not in page:
                fail(name + " is not on the min-play page")
        with open(os.path.join(out, "path.glb"), "rb") as f:
            problems = glb_problems(f.read())
        if problems:
            fail("min-play's path.glb breaks the glTF rules:\n  " + "\n  ".join(problems))

    began = time.time()
    tools = DevTools(chromium, os.path.join(scratch, "browser-profile"))
    try:
        target = tools.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = tools.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime.enable", "Log.enable", "Page.enable"):
            tools.call(domain, session=session)
        tools.call("Emulation.setDeviceMetricsOverride",
                   {"width": 1000, "height": 900, "deviceScaleFactor": 1, "mobile": False}, session=session)
        tools.call("Page.navigate", {"url": "file://" + os.path.abspath(os.path.join(out, "report.html"))},
                   session=session)
        # Ready when the model is loaded (under a heavy load, starting the renderer and
        # parsing three.js take seconds; a free machine needs about one).
        ready, deadline = False, time.time() + 60.0
        while time.time() < deadline:
            answer = tools.call("Runtime.evaluate", {
                "expression": "(function(){var v=document.getElementById('nudge-viewer');"
                              "return v&&v.getAttribute('data-ready')==='yes';})()",
                "returnByValue": True}, session=session)
            if answer.get("result", {}).get("value") is True:
                ready = True
                break
            if console_errors(tools.events):
                break
            time.sleep(0.05)
        errors = console_errors(tools.events)
        if errors:
            fail("the page logged errors:\n  " + "\n  ".join(errors))
        if not ready:
            status = tools.call("Runtime.evaluate", {
                "expression": "document.getElementById('nudge-viewer-status').textContent",
                "returnByValue": True}, session=session)
            fail("the viewer did not get ready: " + str(status.get("result", {}).get("value")))
        # Half way along the path, paused, after two frames; the clip in page coordinates.
        tools.call("Runtime.evaluate", {
            "expression": "window.nudgeViewer.show(window.nudgeViewer.duration()/2);"
                          "new Promise(function(r){requestAnimationFrame(function(){requestAnimationFrame(r);});})",
            "awaitPromise": True}, session=session)
        box = tools.call("Runtime.evaluate", {
            "expression": "(function(){var r=document.getElementById('nudge-viewer').getBoundingClientRect();"
                          "return [r.left+window.scrollX,r.top+window.scrollY,r.width,r.height];})()",
            "returnByValue": True}, session=session)["result"]["value"]
        shot = tools.call("Page.captureScreenshot", {
            "format": "png", "captureBeyondViewport": True,
            "clip": {"x": box[0], "y": box[1], "width": box[2], "height": box[3], "scale": 1}}, session=session)
        errors = console_errors(tools.events)
        if errors:
            fail("the page logged errors:\n  " + "\n  ".join(errors))
    finally:
        tools.close()
    png = base64.b64decode(shot["data"])
    with open(os.path.join(scratch, "viewer.png"), "wb") as f:
        f.write(png)
    width, height, channels, rows = decode_png(png)
    counts = {"background": 0, "robot": 0, "active": 0, "other": 0}
    for row in rows:
        for x in range(0, width * channels, channels):
            r, g, b = row[x], row[x + 1], row[x + 2]
            if r >= 250 and g >= 250 and b >= 250:
                counts["background"] += 1
                continue
            h, s, v = hue_saturation(r, g, b)
            if 200 <= h <= 240 and s >= 0.4 and v >= 0.3:
                counts["robot"] += 1
            elif 15 <= h <= 45 and s >= 0.5 and v >= 0.3:
                counts["active"] += 1
            else:
                counts["other"] += 1
    total = width * height
    print("viewer %dx%d: %s; browser %.1f s; screenshot %s" %
          (width, height, counts, time.time() - began, os.path.join(scratch, "viewer.png")))
    if counts["background"] > 0.99 * total:
        fail("the viewer is blank")
    if counts["robot"] < 0.001 * total:
        fail("the robot's blue is not in the viewer")
    if counts["active"] < 0.0005 * total:
        fail("no active part's orange in the viewer")
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
