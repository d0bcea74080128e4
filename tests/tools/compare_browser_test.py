#!/usr/bin/env python3
"""The `pathlab compare` report in a real browser (headless Chromium over the DevTools pipe).

Renders a small closed box, runs `pathlab compare --integrators path,bdpt --ref`, opens
DIR/index.html from the file system and fails on: a console error, an uncaught exception or a
failed request while loading or using the page; an <img> that did not decode (naturalWidth 0)
or an <object>/<embed>/<svg> that did not render; a report image the page does not show; a blank
region (in a full-page screenshot) where an image element is (unless it or an ancestor has the
attribute data-blank-ok: an image that may rightly be uniform); a flip viewer whose real mouse
clicks (Input.dispatchMouseEvent) do not switch its image and label to B and back; an exposure
slider that does not act. Then (unless --no-self-check) it proves it can fail: a copy of the
report with a missing image, a blank image, an uncaught exception, a console.error and a flip
viewer that ignores clicks must be reported on each count.

Exit status: 0 passed, 1 failed, 77 skipped (no chromium, or it cannot start: ctest's
SKIP_RETURN_CODE). Usage: compare_browser_test.py --pathlab BUILD/pathlab [--keep]
"""

import argparse
import json
import os
import pathlib
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import headless_browser as hb  # noqa: E402

SKIP = 77
WIDTH, HEIGHT = 1280, 900
PAGE_BACKGROUND = (0xF6, 0xF6, 0xF6)  # body background in compare_report_template.cpp
MIN_STDDEV = 3.0      # 8-bit units: below this a region counts as blank (uniform)
MAX_BACKGROUND = 0.9  # and so does one that is this much page background

# A closed diffuse box with an area light facing into it (tests/support/box_scene.h), 64x48.
SCENE = """LookAt 0 0 -3.2  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 64 ] "integer yresolution" [ 48 ] "string filename" "box.exr"
Sampler "independent" "integer pixelsamples" [ 8 ]
PixelFilter "gaussian"
WorldBegin
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 6 6 6 ]
  Shape "trianglemesh" "point3 P" [ -0.4 0.99 -0.4  0.4 0.99 -0.4  0.4 0.99 0.4  -0.4 0.99 0.4 ]
    "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
Material "diffuse" "rgb reflectance" [ 0.7 0.6 0.5 ]
Shape "trianglemesh" "point3 P" [ -1 -1 -1  1 -1 -1  1 -1 1  -1 -1 1  -1 1 -1  1 1 -1  1 1 1  -1 1 1 ]
  "integer indices" [ 0 1 2  0 2 3  4 6 5  4 7 6  3 2 6  3 6 7  0 3 7  0 7 4  1 5 6  1 6 2 ]
"""


def log(msg):
    print(msg, flush=True)


class Failure(Exception):
    pass


# ---------------------------------------------------------------- PNG (stdlib zlib only)
def decode_png(data):
    """(width, height, channels, rows): 8-bit RGB or RGBA, non-interlaced; rows are bytearrays."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, ihdr = 8, [], None
    while pos < len(data):
        (length,), kind = struct.unpack(">I", data[pos:pos + 4]), data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in (2, 6) or interlace != 0:
        raise ValueError("unsupported PNG: depth %d, colour type %d, interlace %d"
                         % (depth, ctype, interlace))
    ch = 3 if ctype == 2 else 4
    raw = zlib.decompress(b"".join(idat))
    stride = w * ch
    rows, prev = [], bytearray(stride)
    low7, high1 = int.from_bytes(b"\x7f" * stride, "big"), int.from_bytes(b"\x80" * stride, "big")
    for y in range(h):
        ftype = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if ftype == 1:
            for i in range(ch, stride):
                line[i] = (line[i] + line[i - ch]) & 255
        elif ftype == 2:  # bytewise (line + prev) mod 256 on big integers, no carries across bytes
            a, b = int.from_bytes(line, "big"), int.from_bytes(prev, "big")
            line = bytearray((((a & low7) + (b & low7)) ^ ((a ^ b) & high1)).to_bytes(stride, "big"))
        elif ftype == 3:
            for i in range(stride):
                left = line[i - ch] if i >= ch else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif ftype == 4:
            for i in range(stride):
                a = line[i - ch] if i >= ch else 0
                b, c = prev[i], (prev[i - ch] if i >= ch else 0)
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        elif ftype != 0:
            raise ValueError("bad PNG filter type %d in row %d" % (ftype, y))
        rows.append(line)
        prev = line
    return w, h, ch, rows


def encode_png_rgb(w, h, rgb):
    """A uniform w x h RGB PNG (for the self-check's blank image)."""
    row = b"\0" + bytes(rgb) * w
    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(row * h)) + chunk(b"IEND", b""))


def region_stats(png, x0, y0, x1, y1):
    """(stddev of the luma, fraction of page-background pixels) in [x0,x1) x [y0,y1)."""
    w, h, ch, rows = png
    x0, y0, x1, y1 = max(0, x0), max(0, y0), min(w, x1), min(h, y1)
    n = s = s2 = bg = 0
    for y in range(y0, y1):
        line = rows[y]
        for x in range(x0, x1):
            r, g, b = line[x * ch], line[x * ch + 1], line[x * ch + 2]
            v = 0.299 * r + 0.587 * g + 0.114 * b
            n += 1
            s += v
            s2 += v * v
            if abs(r - PAGE_BACKGROUND[0]) + abs(g - PAGE_BACKGROUND[1]) + abs(b - PAGE_BACKGROUND[2]) <= 6:
                bg += 1
    if n == 0:
        return 0.0, 1.0
    mean = s / n
    return max(0.0, s2 / n - mean * mean) ** 0.5, bg / n


# ---------------------------------------------------------------- the report
def make_report(pathlab, work):
    scene = work / "box.pbrt"
    scene.write_text(SCENE)
    t0 = time.monotonic()
    for cmd in ([pathlab, "render", str(scene), "--spp", "64", "-o", str(work / "ref.exr"),
                 "--quiet"],
                [pathlab, "compare", str(scene), "--integrators", "path,bdpt", "--spp", "8",
                 "--ref", str(work / "ref.exr"), "-o", str(work / "report"), "--quiet"]):
        try:
            r = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=120)
        except OSError as e:
            raise Failure("cannot run %s: %s (build the pathlab target first)" % (pathlab, e))
        if r.returncode != 0:
            raise Failure("%s exited with %d:\n%s" % (" ".join(cmd), r.returncode,
                                                      r.stdout.decode(errors="replace")))
    index = work / "report" / "index.html"
    if not index.exists():
        raise Failure("pathlab compare wrote no %s" % index)
    log("rendered the reference and ran pathlab compare in %.1f s: %s"
        % (time.monotonic() - t0, index))
    return index


# JS: everything the checks need about the page's elements, in viewport CSS pixels.
ELEMENTS_JS = r"""(() => {
  const rect = e => { const r = e.getBoundingClientRect();
                      return [r.left, r.top, r.right, r.bottom]; };
  const visible = e => { const s = getComputedStyle(e);
                         return e.getClientRects().length > 0 && s.visibility !== "hidden"; };
  const describe = e => e.id ? "#" + e.id : e.tagName.toLowerCase() +
      (e.getAttribute("src") ? "[src=" + e.getAttribute("src") + "]" :
       e.getAttribute("data") ? "[data=" + e.getAttribute("data") + "]" : "");
  const out = [];
  for (const e of document.querySelectorAll("img, object, embed, svg, canvas, video")) {
    if (e.tagName.toLowerCase() === "svg" && e.parentElement.closest("svg")) continue;
    const o = {tag: e.tagName.toLowerCase(), what: describe(e), rect: rect(e), visible: visible(e),
               blankOk: e.closest("[data-blank-ok]") !== null,
               parentShown: !!e.parentElement && e.parentElement.getClientRects().length > 0};
    if (o.tag === "img") {
      o.src = e.currentSrc || e.src; o.complete = e.complete; o.naturalWidth = e.naturalWidth;
    } else if (o.tag === "object" || o.tag === "embed") {
      // Whether these loaded shows in the network events (from file:// their content documents
      // are cross-origin, so null either way); a failed one without fallback content has no size.
      o.src = o.tag === "object" ? e.data : e.src;
    } else if (o.tag === "svg") {
      o.children = e.childElementCount;
    }
    out.push(o);
  }
  return {dpr: window.devicePixelRatio, innerWidth: window.innerWidth,
          base: document.baseURI, elements: out,
          data: JSON.parse(document.getElementById("data").textContent)};
})()"""


def report_files(data):
    """The image files the report's JSON says the page shows (relative to index.html)."""
    files = []
    for it in data.get("integrators", []):
        files += [it.get("png"), it.get("errorMapPng")] + list(it.get("crops", []))
    files += [data.get("referencePng"), data.get("plot")]
    files += [c.get("reference") for c in data.get("crops", [])]
    return [f for f in files if f]


def check_flip(page, failures, checked):
    """Real mouse events on #flip: hover shows B, a click A, a second click B again."""
    def state():
        return page.evaluate("[document.getElementById('flip').getAttribute('src'),"
                             " document.getElementById('flipLabel').textContent]")

    def wait_change(old, what, timeout=1.0):
        deadline = time.monotonic() + timeout
        while True:
            s = state()
            if s != old or time.monotonic() > deadline:
                return s
            page.browser.pump(0.05)

    if not page.evaluate("!!document.getElementById('flip') && "
                         "!!document.getElementById('flipLabel')"):
        failures.append("flip: the page has no #flip image or #flipLabel")
        return
    page.mouse("mouseMoved", 1, 1)  # away from the viewer
    page.evaluate("document.getElementById('flip').scrollIntoView({block: 'center'})")
    page.browser.pump(0.05)
    x0, y0, x1, y1 = page.evaluate(
        "(r => [r.left, r.top, r.right, r.bottom])"
        "(document.getElementById('flip').getBoundingClientRect())")
    if x1 - x0 < 2 or y1 - y0 < 2:
        failures.append("flip: #flip has no size on the page (%r)" % ([x0, y0, x1, y1],))
        return
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    hit = page.evaluate("(e => e ? e.id : null)(document.elementFromPoint(%f, %f))" % (cx, cy))
    if hit != "flip":
        failures.append("flip: the element at #flip's centre is %r, not #flip" % hit)
    before = state()
    page.mouse("mouseMoved", cx, cy)
    hover = wait_change(before, "hover")
    page.click(cx, cy)
    first = wait_change(hover, "click")
    page.click(cx, cy)
    second = wait_change(first, "second click")
    page.mouse("mouseMoved", 1, 1)
    checked.append("flip: no hover %s | hover %s | click %s | click again %s" % (
        "/".join(before), "/".join(hover), "/".join(first), "/".join(second)))
    if first[0] == hover[0]:
        failures.append("flip: a click on #flip did not change its src (%s)" % hover[0])
    if first[1] == hover[1]:
        failures.append("flip: a click on #flip did not change #flipLabel (%r)" % hover[1])
    if second != hover:
        failures.append("flip: a second click did not switch #flip back: %r, expected %r"
                        % (second, hover))
    if not hover[1] or not first[1]:
        failures.append("flip: #flipLabel is empty")


def check_exposure(page, failures, checked):
    r = page.evaluate(r"""(() => {
      const x = document.getElementById("exposure");
      if (!x) return null;
      const set = v => { x.value = v; x.dispatchEvent(new Event("input", {bubbles: true})); };
      const filters = () => Array.from(document.querySelectorAll("img.tm")).map(i => i.style.filter);
      set("2");
      const up = [document.getElementById("exposureValue").textContent, filters()];
      set("0");
      const back = [document.getElementById("exposureValue").textContent, filters()];
      return {up, back};
    })()""")
    if r is None:
        failures.append("exposure: the page has no #exposure slider")
        return
    (up_text, up_f), (back_text, back_f) = r["up"], r["back"]
    checked.append("exposure: +2 stops shows %r, filter %r on %d images; 0 shows %r"
                   % (up_text, up_f[0] if up_f else None, len(up_f), back_text))
    if up_text != "2.0" or not up_f or not all("brightness" in f for f in up_f):
        failures.append("exposure: +2 stops did not show 2.0 and brighten every img.tm: %r %r"
                        % (up_text, up_f))
    if back_text != "0.0" or any(back_f):
        failures.append("exposure: 0 stops did not restore the images: %r %r"
                        % (back_text, back_f))


def check_page(browser, index, shot_path=None):
    """Every check on one report page; returns (failures, what was checked)."""
    failures, checked = [], []
    page = browser.new_page()
    try:
        url = hb.file_url(index)
        try:
            page.navigate(url)
        except hb.BrowserError as e:
            return ["load: %s" % e], checked
        settled = page.wait_for_images()
        page.wait_network_idle(timeout=5)
        if not settled:
            failures.append("load: not every <img> finished loading within the timeout")
        info = page.evaluate(ELEMENTS_JS)
        els = info["elements"]
        imgs = [e for e in els if e["tag"] == "img"]
        checked.append("loaded %s: %d <img>, %d other image elements" % (
            index.name, len(imgs), len(els) - len(imgs)))

        # Elements that must have loaded.
        for e in els:
            if e["tag"] == "img" and (not e["complete"] or e["naturalWidth"] == 0):
                failures.append("image: %s did not load (naturalWidth %s)"
                                % (e["what"], e["naturalWidth"]))
            if e["tag"] in ("object", "embed"):
                status = page.responses.get(e["src"])
                if status is None or status >= 400:
                    failures.append("image: <%s> %s did not load (%s)" % (
                        e["tag"], e["what"], "no response" if status is None else status))
            if e["tag"] == "svg" and e.get("children", 0) == 0:
                failures.append("image: inline %s is empty" % e["what"])
        shown = {e.get("src") for e in els}
        for f in report_files(info["data"]):
            if not (index.parent / f).exists():
                failures.append("report: %s names %s, which compare did not write" % (index.name, f))
            if (index.parent / f).resolve().as_uri() not in shown:
                failures.append("report: the page shows no image element for %s" % f)

        # Interaction (with real input events), then the screenshot of the page as it is then.
        check_flip(page, failures, checked)
        check_exposure(page, failures, checked)
        page.wait_network_idle(timeout=5)
        page.wait_for_images()

        png_bytes = page.full_page_screenshot()
        if shot_path:
            shot_path.write_bytes(png_bytes)
        png = decode_png(png_bytes)
        info = page.evaluate(ELEMENTS_JS)  # rectangles in the full-height viewport of the shot
        scale = png[0] / info["innerWidth"]
        if abs(scale - info["dpr"]) > 0.01:
            failures.append("screenshot: %d px wide for %d CSS px at devicePixelRatio %s"
                            % (png[0], info["innerWidth"], info["dpr"]))
        n_regions = hidden = 0
        worst = None
        for e in info["elements"]:
            x0, y0, x1, y1 = e["rect"]
            if not e["visible"] or x1 - x0 < 1 or y1 - y0 < 1:
                if e["parentShown"]:  # on the page, but with no size
                    failures.append("layout: %s has no size on the page (rect %r)"
                                    % (e["what"], e["rect"]))
                else:  # in a hidden part of the page (display: none, a closed <details>)
                    hidden += 1
                continue
            # Inside the element, 2 CSS px in from its edges (borders, anti-aliasing).
            box = [int(round((x0 + 2) * scale)), int(round((y0 + 2) * scale)),
                   int(round((x1 - 2) * scale)), int(round((y1 - 2) * scale))]
            if box[2] <= box[0] or box[3] <= box[1] or box[3] > png[1] or box[2] > png[0]:
                failures.append("layout: %s at %r is outside the %dx%d screenshot"
                                % (e["what"], e["rect"], png[0], png[1]))
                continue
            sd, bg = region_stats(png, *box)
            n_regions += 1
            if worst is None or sd < worst[0]:
                worst = (sd, e["what"])
            if (sd < MIN_STDDEV or bg > MAX_BACKGROUND) and not e["blankOk"]:
                failures.append("screenshot: the region of %s (%dx%d px at %d,%d) is blank: "
                                "luma stddev %.2f, %.0f%% page background"
                                % (e["what"], box[2] - box[0], box[3] - box[1], box[0], box[1],
                                   sd, 100 * bg))
        checked.append("screenshot %dx%d: %d image regions non-blank (lowest luma stddev %.1f, %s)%s"
                       % (png[0], png[1], n_regions, worst[0] if worst else 0,
                          worst[1] if worst else "-",
                          ", %d in hidden parts not checked" % hidden if hidden else ""))

        # Anything that went wrong at any time since the navigation.
        page.wait_network_idle(timeout=5)
        for m in page.console_errors:
            failures.append("console: %s" % m)
        for m in page.failed_requests:
            failures.append("request failed: %s" % m)
        for u in page.pending_requests():
            failures.append("request never finished: %s" % u)
        checked.append("console: %d errors (%d other messages); requests: %d failed"
                       % (len(page.console_errors), len(page.console_other),
                          len(page.failed_requests)))
    finally:
        page.close()
    return failures, checked


# ---------------------------------------------------------------- the self-check
def break_report(report, broken):
    """A copy of the report with one defect of each kind the test must catch."""
    shutil.copytree(report, broken)
    index = broken / "index.html"
    html = index.read_text()
    data = json.loads(html.split('<script type="application/json" id="data">', 1)[1]
                      .split("</script>", 1)[0])
    missing = data["integrators"][0]["errorMapPng"]          # a missing file
    (broken / missing).unlink()
    blank = data["integrators"][-1]["crops"][0]               # a blank image
    (broken / blank).write_bytes(encode_png_rgb(data["width"], data["height"], (128, 128, 128)))
    sabotage = """<script>
console.error("self-check: deliberate console error");
window.addEventListener("click", e => { if (e.target.id === "flip") e.stopPropagation(); }, true);
setTimeout(() => { throw new Error("self-check: deliberate exception"); }, 0);
</script>
</body>"""
    assert "</body>" in html
    index.write_text(html.replace("</body>", sabotage, 1))
    expected = {
        "the missing image's failed request": lambda f: f.startswith("request failed:") and missing in f,
        "the missing image's naturalWidth 0": lambda f: f.startswith("image:") and missing in f,
        "the blank image": lambda f: f.startswith("screenshot:") and blank in f and "blank" in f,
        "the uncaught exception": lambda f: "uncaught exception" in f and "deliberate exception" in f,
        "the console.error": lambda f: f.startswith("console:") and "deliberate console error" in f,
        "the flip viewer that ignores clicks": lambda f: f.startswith("flip:") and "click" in f,
    }
    return index, expected


def self_check(browser, report, work):
    index, expected = break_report(report, work / "broken-report")
    failures, _ = check_page(browser, index)
    missed = [what for what, test in expected.items() if not any(test(f) for f in failures)]
    log("self-check: a deliberately broken copy of the report gives %d failures:" % len(failures))
    for f in failures:
        log("  (expected) " + f)
    return missed


# ---------------------------------------------------------------- main
def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pathlab", required=True, help="the pathlab binary")
    ap.add_argument("--keep", action="store_true", help="keep the work directory")
    ap.add_argument("--no-self-check", action="store_true",
                    help="skip the check that a broken report fails")
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds for each browser wait")
    a = ap.parse_args()
    hb.install_signal_handlers()
    t0 = time.monotonic()
    if not hb.find_chromium():
        log("SKIP: no chromium binary (Debian package chromium; scripts/install-deps.sh "
            "installs it; or set PATHLAB_CHROMIUM)")
        return SKIP
    work = pathlib.Path(tempfile.mkdtemp(prefix="pathlab-compare-browser-"))
    keep = a.keep  # and on a failure, for a look at the report and the screenshot
    try:
        index = make_report(os.path.abspath(a.pathlab), work)
        try:
            browser = hb.Browser(width=WIDTH, height=HEIGHT, timeout=a.timeout).start()
        except hb.BrowserUnavailable as e:
            log("SKIP: chromium cannot start here: %s" % e)
            return SKIP
        try:
            log("browser: %s (%s), started in %.1f s" % (browser.version, browser.binary,
                                                          time.monotonic() - t0))
            failures, checked = check_page(browser, index, shot_path=work / "screenshot.png")
            for c in checked:
                log("checked " + c)
            if failures:
                log("FAIL: %d problems in %s (screenshot: %s):" % (
                    len(failures), index, work / "screenshot.png"))
                for f in failures:
                    log("  " + f)
                keep = True
                return 1
            if not a.no_self_check:
                missed = self_check(browser, index.parent, work)
                if missed:
                    log("FAIL: self-check: the test did not report " + ", ".join(missed) +
                        " in the broken copy of the report")
                    keep = True
                    return 1
                log("self-check: every deliberate defect was reported")
        finally:
            browser.close()
        log("PASS in %.1f s" % (time.monotonic() - t0))
        return 0
    except (Failure, hb.BrowserError, subprocess.TimeoutExpired) as e:
        log("FAIL: %s" % e)
        keep = True
        return 1
    finally:
        if keep:
            log("work directory kept: %s" % work)
        else:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
