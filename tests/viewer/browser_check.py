#!/usr/bin/env python3
"""The 3D viewer in a real browser (docs/viewer.md, tests/CMakeLists.txt: the viewer.* tests).

Opens a page of `mrmha ... --html` in headless Chromium (one run with --dump-dom and --screenshot): reads
what the page reports it drew (<pre id="viewer-status">: footsteps=N frames=M ... errors=E ready=1) and
takes a screenshot.
Checks that the page finished (ready=1) with no JavaScript error, that its own forward kinematics agree with
the tool's (fk=ok when it has frames), that the counts equal those computed here from the plan's JSON
(independently of the tool: distinct (foot, pose) over the run's bipedal states and those of them in
non-executable segments; the waypoints of the tracked chains, ladder and crawl motions; distinct ladder contacts; crawl states;
transitions), that the page loads no other file (no src or href outside its inline scripts), and that the
screenshot is not blank where only WebGL draws (right of the HTML panel).

Usage: browser_check.py --html PAGE [--plan PLAN.json] [--run R] [--expect KEY=VALUE ...] [--title TEXT]
                        [--screenshot OUT.png] [--frame N] [--size W,H] [-- COMMAND...]
       browser_check.py --same-data A.html B.html [-- COMMAND...]
                        the two pages hold the same data but the expanded states (no browser)
COMMAND (the tool writing the page) runs first and must exit 0.
Chromium: $MRMHA_CHROMIUM, else chromium-headless-shell or chromium on PATH; none: exit 77 (CTest: skipped).
Only the Python standard library (the PNG is decoded with zlib).
"""
import argparse
import html
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77
PANEL_RIGHT = 460  # pixels: right of the page's panel (left 8 + max-width 420 + padding 20)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def find_chromium():
    given = os.environ.get("MRMHA_CHROMIUM")
    if given:
        return given if shutil.which(given) else None
    for name in ("chromium-headless-shell", "chromium"):
        path = shutil.which(name)
        if path:
            return path
    return None


def chromium_run(chromium, url, extra, size, budget_ms):
    profile = tempfile.mkdtemp(prefix="mrmha-chromium-")
    try:
        cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
               "--enable-unsafe-swiftshader", "--hide-scrollbars", "--no-first-run", "--mute-audio",
               "--user-data-dir=" + profile, "--window-size=%d,%d" % size,
               "--virtual-time-budget=%d" % budget_ms] + extra + [url]
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    if r.returncode != 0:
        fail("%s exited with %d: %s" % (cmd[0], r.returncode, r.stderr.decode(errors="replace")[-2000:]))
    return r.stdout.decode("utf-8", errors="replace"), r.stderr.decode("utf-8", errors="replace")


def read_png(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + ": not a PNG")
    pos, idat, width, height, ctype = 8, b"", 0, 0, 0
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace != 0:
                fail(path + ": PNG of depth %d colour type %d interlace %d not handled" % (depth, ctype, interlace))
        elif kind == b"IDAT":
            idat += body
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        filt = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if filt == 1:
                line[i] = (line[i] + a) & 255
            elif filt == 2:
                line[i] = (line[i] + b) & 255
            elif filt == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(width)])
        prev = line
    return width, height, rows


def expected_counts(plan_path, run):
    with open(plan_path, encoding="utf-8") as f:
        doc = json.load(f)
    r = doc["runs"][run]
    # A state's executable flag is its segment's: the segment with first < i <= last (a segment's first state
    # is the previous one's last); a foot placement takes the flag of the first state that has it.
    def executable(i):
        for seg in r["segments"]:
            if seg["first"] < i <= seg["last"]:
                return seg["executable"]
        return True
    feet, not_executable = set(), 0
    for i, s in enumerate(r["states"]):
        if s["rep"] == "bipedal":
            for foot in ("left", "right"):
                key = (foot,) + tuple(s[foot])
                if key not in feet:
                    feet.add(key)
                    not_executable += 0 if executable(i) else 1
    frames = 0
    tracking = r.get("tracking")
    if isinstance(tracking, dict):
        for c in tracking["chains"] + tracking.get("ladders", []) + tracking.get("crawls", []):
            if isinstance(c.get("trajectory"), dict):
                frames += len(c["trajectory"]["waypoints"])
    contacts = set()
    for s in r["states"]:
        for c in s.get("contact_points", []) if s["rep"] == "ladder" else []:
            contacts.add(tuple(c["point"]) + (c["arm"],))
    crawl = sum(1 for s in r["states"] if s["rep"] == "crawl")
    return {"footsteps": len(feet), "not_executable": not_executable, "frames": frames, "transitions": len(r.get("transitions", [])),
            "ladder": len(contacts), "crawl": crawl}


def page_data(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r'<script type="application/json" id="mrmha-data">(.*?)</script>', text, re.S)
    if not m:
        fail(path + ": no mrmha-data element")
    return json.loads(m.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--html")
    ap.add_argument("--plan")
    ap.add_argument("--run", type=int, default=0)
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--title")
    ap.add_argument("--screenshot")
    ap.add_argument("--frame", type=int)
    ap.add_argument("--size", default="640,480")
    ap.add_argument("--budget-ms", type=int, default=500)
    ap.add_argument("--same-data", nargs=2)
    argv = sys.argv[1:]
    command = []
    if "--" in argv:  # a command to run first (the tool making the page), which must exit 0
        command = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    a = ap.parse_args(argv)

    chromium = None if a.same_data else find_chromium()
    if not a.same_data and chromium is None:
        print("SKIP: no Chromium found (chromium-headless-shell or chromium; scripts/setup.sh installs it, or set "
              "MRMHA_CHROMIUM)")
        return SKIP
    if command:
        r = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
        out = r.stdout.decode("utf-8", errors="replace")
        print("\n".join(l for l in out.splitlines() if l.startswith(("status", "tracking ", "html", "route"))))
        if r.returncode != 0:
            fail("%s exited with %d:\n%s" % (" ".join(command), r.returncode, out[-3000:]))
    if a.same_data:  # no browser needed
        x, y = (page_data(p) for p in a.same_data)
        for d in (x, y):
            d.pop("expanded", None)
            d.pop("expanded_total", None)
        if x != y:
            keys = [k for k in set(x) | set(y) if x.get(k) != y.get(k)]
            fail("the pages' data differ in %s" % sorted(keys))
        print("ok: %s and %s hold the same data (expanded states aside)" % tuple(a.same_data))
        return 0

    # Self-contained: outside its inline scripts the page names no file or address to load.
    with open(a.html, encoding="utf-8") as f:
        markup = re.sub(r"(<script[^>]*>).*?</script>", r"\1</script>", f.read(), flags=re.S)
    loads = re.findall(r"""<[^>]*\b(?:src|href|srcset|data)\s*=[^>]*>""", markup)
    if loads:
        fail("the page loads other files: %s" % loads[:3])
    size = tuple(int(v) for v in a.size.split(","))
    if size[0] < PANEL_RIGHT + 100:
        fail("--size: at least %d pixels wide (the 3D view right of the panel is checked)" % (PANEL_RIGHT + 100))
    url = "file://" + os.path.abspath(a.html) + ("#frame=%d" % a.frame if a.frame is not None else "")
    shot = a.screenshot or os.path.join(tempfile.gettempdir(), "mrmha-viewer-%d.png" % os.getpid())
    if os.path.exists(shot):
        os.remove(shot)
    # One run: the DOM once the page has drawn, and the screenshot.
    dom, log = chromium_run(chromium, url, ["--dump-dom", "--screenshot=" + os.path.abspath(shot)], size,
                            a.budget_ms)
    head = dom[:dom.find("<script")]
    dom = dom[dom.rfind("</script>"):]  # the page's own elements come after its scripts
    m = re.search(r'<pre id="viewer-status">([^<]*)</pre>', dom)
    if not m:
        fail("the page reported nothing (no viewer-status); browser log:\n" + log[-3000:])
    status = dict(kv.split("=", 1) for kv in m.group(1).split())
    errors = re.search(r'<pre id="viewer-errors">([^<]*)</pre>', dom)
    print("page: " + m.group(1))
    if status.get("ready") != "1":
        fail("the page did not finish drawing")
    if status.get("errors") != "0":
        fail("JavaScript errors: " + html.unescape(errors.group(1) if errors else "?"))
    if "Uncaught" in log:
        fail("the browser logged an uncaught exception:\n" + log[-3000:])
    expect = {}
    if a.plan:
        expect.update(expected_counts(a.plan, a.run))
    for kv in a.expect:
        k, v = kv.split("=", 1)
        expect[k] = int(v) if v.isdigit() else v
    for k, v in sorted(expect.items()):
        if str(status.get(k)) != str(v):
            fail("%s: the page drew %s, expected %s" % (k, status.get(k), v))
    if int(status.get("frames", "0")) > 0 and status.get("fk") != "ok":
        fail("the page's forward kinematics differ from the tool's: fk=" + status.get("fk", "?"))
    if a.title is not None:
        t = re.search(r"<title>([^<]*)</title>", head)
        h = re.search(r"<h1>([^<]*)</h1>", dom)
        for what, got in (("title", t), ("heading", h)):
            if not got or html.unescape(got.group(1)) != a.title:
                fail("%s: %r, expected %r" % (what, html.unescape(got.group(1)) if got else None, a.title))

    if not os.path.exists(shot):
        fail("no screenshot written")
    w, h, rows = read_png(shot)
    if (w, h) != size:
        fail("screenshot %dx%d, expected %dx%d" % (w, h, size[0], size[1]))
    # Only WebGL draws right of the HTML panel (at the top left, at most 448 px wide: viewer.js).
    region = [rows[y][x] for y in range(0, h, 2) for x in range(PANEL_RIGHT, w, 2)]
    background = max(set(region), key=region.count)
    other = sum(1 for p in region if p != background) / len(region)
    colours = len(set(region))
    print("screenshot %s: %dx%d, %.1f %% of the WebGL region not background %s, %d colours" %
          (shot, w, h, 100 * other, background, colours))
    if other < 0.05 or colours < 20:
        fail("the screenshot is blank where the 3D view is")
    if not a.screenshot:
        os.remove(shot)
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
