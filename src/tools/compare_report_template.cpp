// The page template of `pathlab compare` (tools/compare_report.h): plain HTML, CSS and JS, no
// external resources, so it opens from the file system. compareReportHtml replaces @TITLE@ and
// @DATA_JSON@; everything on the page is built from that JSON object by the script below, with
// textContent (never innerHTML), so names cannot inject markup.
#include "tools/compare_report.h"

namespace pathlab {

const char* compareReportTemplate() {
  return R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>@TITLE@</title>
<style>
  body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; background: #f6f6f6; color: #222; }
  h1 { font-size: 1.4em; margin: 0 0 .2em; } h2 { font-size: 1.1em; margin: 1.4em 0 .4em; }
  .row { display: flex; flex-wrap: wrap; gap: 12px; align-items: flex-start; }
  figure { margin: 0; background: #fff; padding: 6px; border: 1px solid #ddd; }
  figure img { display: block; image-rendering: pixelated; max-width: 100%; }
  #images figure img, #maps figure img { max-width: 280px; }  /* full size: click, or the flip */
  figcaption { font-size: 12px; margin-top: 4px; } figcaption b { font-size: 13px; }
  table { border-collapse: collapse; background: #fff; }
  th, td { border: 1px solid #ddd; padding: 3px 8px; text-align: right; }
  th:first-child, td:first-child { text-align: left; }
  td.best { font-weight: bold; background: #e8f4e8; }
  #flip { cursor: pointer; border: 1px solid #999; image-rendering: pixelated; }
  .legend { width: 320px; height: 14px; border: 1px solid #999; }
  .note { color: #555; font-size: 12px; } code { background: #eee; padding: 0 3px; }
</style>
</head>
<body>
<h1 id="title"></h1>
<div id="summary" class="note"></div>
<p><label>exposure <input id="exposure" type="range" min="-6" max="6" step="0.1" value="0">
  <span id="exposureValue">0.0</span> stops</label>
  <span class="note">(a display adjustment of the 8-bit PNGs: highlights clipped in the PNG stay
  clipped; the EXRs hold the full range)</span></p>

<h2>Images</h2>
<div id="images" class="row"></div>

<h2>Error against the reference</h2>
<div id="errors"></div>

<h2 id="mapsTitle">Relative error maps</h2>
<div id="maps"></div>

<h2>Crops</h2>
<div id="crops"></div>

<h2 id="plotTitle">Convergence</h2>
<div id="plot"></div>

<h2>Flip</h2>
<p><label>A <select id="flipA"></select></label> <label>B <select id="flipB"></select></label>
  <span class="note">hover the image to see B, click to keep it, key <code>f</code> flips</span></p>
<img id="flip" class="tm" alt="flip viewer">
<div id="flipLabel" class="note"></div>

<h2 id="techniquesTitle">Techniques</h2>
<div id="techniques"></div>

<script type="application/json" id="data">
@DATA_JSON@
</script>
<script>
"use strict";
const data = JSON.parse(document.getElementById("data").textContent);
const hasRef = data.reference !== "";
function el(tag, text, cls) {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (cls) e.className = cls;
  return e;
}
function fmt(v, digits) { return v === null || v === undefined ? "-" : Number(v).toPrecision(digits || 4); }
function si(v) {
  const units = [[1e9, "G"], [1e6, "M"], [1e3, "k"]];
  for (const [s, u] of units) if (v >= s) return (v / s).toPrecision(3) + " " + u;
  return v.toPrecision(3) + " ";
}
function figure(src, lines, cls) {
  const f = el("figure"), img = el("img"), a = el("a");
  img.src = src; img.alt = lines[0];
  if (cls) img.className = cls;
  a.href = src; a.title = "open " + src + " at full size";
  a.appendChild(img);
  f.appendChild(a);
  const c = el("figcaption");
  lines.forEach((l, i) => { c.appendChild(i === 0 ? el("b", l) : el("span", l)); c.appendChild(el("br")); });
  f.appendChild(c);
  return f;
}

document.getElementById("title").textContent =
  "pathlab compare: " + data.scene + " at " + data.width + "x" + data.height;
document.getElementById("summary").textContent =
  data.scenePath + "; " + data.budget + ", one integrator after the other on all cores; " +
  (hasRef ? "reference " + data.reference + " (resampled with the scene's " + data.filter +
            " filter, as `pathlab diff --scene` does)" : "no reference given") +
  (data.integrators.some(it => it.interrupted) || data.skipped.length
     ? ". INTERRUPTED: " + data.integrators.filter(it => it.interrupted).map(it => it.name)
         .concat(data.skipped.map(n => n + " (not rendered)")).join(", ") +
       " did not get the whole budget, so this is not an equal-budget comparison"
     : "");

// Images with their throughput.
const images = document.getElementById("images");
for (const it of data.integrators)
  images.appendChild(figure(it.png, [it.name + (it.interrupted ? " (interrupted)" : ""),
    it.spp + " spp in " + fmt(it.renderSeconds, 3) + " s",
    si(it.samplesPerSecond) + "samples/s, " + si(it.raysPerSecond) + "rays/s",
    "peak memory " + fmt(it.peakMemoryMiB, 4) + " MiB"], "tm"));
if (hasRef) images.appendChild(figure(data.referencePng, ["reference", data.reference], "tm"));

// Flip viewer.
const sources = data.integrators.map(it => [it.name, it.png]);
if (hasRef) sources.push(["reference", data.referencePng]);
const flipA = document.getElementById("flipA"), flipB = document.getElementById("flipB");
for (const sel of [flipA, flipB])
  sources.forEach(([name, src], i) => { const o = el("option", name); o.value = i; sel.appendChild(o); });
flipA.value = 0;
flipB.value = hasRef ? sources.length - 1 : Math.min(1, sources.length - 1);
const flip = document.getElementById("flip");
let pinned = false, hovering = false;
function showFlip() {
  const s = sources[Number((hovering !== pinned) ? flipB.value : flipA.value)];
  flip.src = s[1];
  flip.width = Math.min(Math.max(data.width, Math.min(768, 3 * data.width)), 1024);
  document.getElementById("flipLabel").textContent = "showing " + s[0];
}
flip.addEventListener("mouseenter", () => { hovering = true; showFlip(); });
flip.addEventListener("mouseleave", () => { hovering = false; showFlip(); });
flip.addEventListener("click", () => { pinned = !pinned; showFlip(); });
document.addEventListener("keydown", e => { if (e.key === "f") { pinned = !pinned; showFlip(); } });
flipA.addEventListener("change", showFlip); flipB.addEventListener("change", showFlip);
showFlip();

// Error table.
const errors = document.getElementById("errors");
if (!hasRef) {
  errors.appendChild(el("p", "No reference was given (--ref), so the errors are unknown and no " +
                            "image is named the most accurate."));
} else {
  const table = el("table"), head = el("tr");
  for (const h of ["integrator", "spp", "render s", "RMSE", "relMSE", "mean ratio R G B",
                   "RMSE vs time slope"]) head.appendChild(el("th", h));
  table.appendChild(head);
  const best = key => Math.min(...data.integrators.map(it => it[key]));
  for (const it of data.integrators) {
    const tr = el("tr");
    tr.appendChild(el("td", it.name));
    tr.appendChild(el("td", String(it.spp)));
    tr.appendChild(el("td", fmt(it.renderSeconds, 3)));
    tr.appendChild(el("td", fmt(it.rmse), it.rmse === best("rmse") ? "best" : ""));
    tr.appendChild(el("td", fmt(it.relMse), it.relMse === best("relMse") ? "best" : ""));
    tr.appendChild(el("td", it.meanRatio.map(v => v === null ? "-" : Number(v).toFixed(4)).join(" ")));
    tr.appendChild(el("td", it.slope === undefined ? "-" : Number(it.slope).toFixed(2)));
    table.appendChild(tr);
  }
  errors.appendChild(table);
  const byRelMse = data.integrators.reduce((a, b) => (b.relMse < a.relMse ? b : a));
  errors.appendChild(el("p", "Lowest relMSE: " + byRelMse.name + " (bold: the lowest value of " +
    "each column). relMSE = mean (t - r)^2 / (r^2 + " + data.relMseEpsilon + "). The same numbers: " +
    "pathlab diff NAME.exr " + data.reference + " --scene " + data.scenePath, "note"));
}

// Error maps with their shared scale.
const maps = document.getElementById("maps");
if (!hasRef) {
  document.getElementById("mapsTitle").style.display = "none";
} else {
  const row = el("div", undefined, "row");
  for (const it of data.integrators)
    row.appendChild(figure(it.errorMapPng, [it.name, "relMSE " + fmt(it.relMse)]));
  maps.appendChild(row);
  const legend = el("div", undefined, "legend");
  const css = data.errorMap.stops.map(s => "rgb(" + s.map(v => Math.round(255 * v)).join(",") + ")");
  legend.style.background = "linear-gradient(to right," + css.join(",") + ")";
  maps.appendChild(legend);
  maps.appendChild(el("div", "per-pixel sqrt((t - r)^2 / (r^2 + " + data.relMseEpsilon +
    ")), log scale from " + data.errorMap.min + " (left) to " + data.errorMap.max + " (right)", "note"));
}

// Crops, enlarged with nearest neighbour.
const crops = document.getElementById("crops");
if (data.crops.length === 0)
  crops.appendChild(el("p", "No crops: give --crop x0,y0,x1,y1 (or a reference, or two integrators, to choose them).", "note"));
data.crops.forEach((c, i) => {
  crops.appendChild(el("p", "pixels x " + c.x0 + ".." + c.x1 + ", y " + c.y0 + ".." + c.y1 +
    (data.cropsAutomatic ? (hasRef ? " (chosen automatically: the integrators' summed error is largest here)"
                                   : " (chosen automatically: the integrators differ most from their mean here)")
                         : ""), "note"));
  const row = el("div", undefined, "row");
  for (const it of data.integrators) row.appendChild(figure(it.crops[i], [it.name], "tm"));
  if (c.reference) row.appendChild(figure(c.reference, ["reference"], "tm"));
  crops.appendChild(row);
});

// Convergence plot.
if (data.plot) {
  const img = el("img"); img.src = data.plot; img.alt = "RMSE against render time";
  document.getElementById("plot").appendChild(img);
  document.getElementById("plot").appendChild(el("p", "RMSE of the film at every doubling of spp " +
    "during the render, and of the final image; dashed: least-squares fits, slopes in the legend " +
    "(-0.5 is Monte Carlo's rate).", "note"));
} else {
  document.getElementById("plotTitle").style.display = "none";
}

// Technique grids (bdpt, vcm): rows by path length k, columns by technique; see the note.
const withTechniques = data.integrators.filter(it => it.techniques && it.techniques.grids.length);
const techniques = document.getElementById("techniques");
if (withTechniques.length === 0 && data.techniquesSkipped === "")
  document.getElementById("techniquesTitle").style.display = "none";
if (data.techniquesSkipped !== "") techniques.appendChild(el("p", data.techniquesSkipped, "note"));
for (const it of withTechniques) {
  const t = it.techniques;
  techniques.appendChild(el("p", it.name + ": every technique's contribution, rows by path " +
    "length k (k = 1 at the top), columns by the number of light vertices s (for merges: the " +
    "merge at vertex x_(s-1)); each row is exposed for its own length. Weighted images add up to " +
    "the " + it.name + " image; unweighted ones are each technique's own estimate. Recorded in a " +
    "second render with the same seed and " + it.spp + " spp (" + fmt(t.seconds, 3) + " s), so " +
    "recording did not slow the timed render; its image is " +
    (t.identical ? "bit for bit the one above" : "NOT the one above (a determinism bug)") +
    ". The EXR of every technique is in " + t.directory + "/.", "note"));
  const row = el("div", undefined, "row");
  for (const g of t.grids) row.appendChild(figure(g, [g.replace(/^.*\//, "")], "tm"));
  techniques.appendChild(row);
}

// Exposure: CSS brightness scales the sRGB-encoded values; 2^(E/2.2) approximates 2^E in linear.
const exposure = document.getElementById("exposure");
exposure.addEventListener("input", () => {
  const e = Number(exposure.value);
  document.getElementById("exposureValue").textContent = e.toFixed(1);
  for (const img of document.querySelectorAll("img.tm"))
    img.style.filter = e === 0 ? "" : "brightness(" + Math.pow(2, e / 2.2) + ")";
});
</script>
</body>
</html>
)html";
}

}  // namespace pathlab
