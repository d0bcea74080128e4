#include "tools/compare_report.h"

#include <fmt/format.h>

#include <filesystem>

#include "film/image_metrics.h"

namespace pathlab {

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (c == '<') {
      q += "\\u003c";  // never "</script>" inside the page's <script> element
    } else if (static_cast<unsigned char>(c) < 0x20) {
      q += fmt::format("\\u{:04x}", int(c));
    } else {
      q += c;
    }
  }
  return q + "\"";
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : "null"; }

std::string htmlEscaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fileList(const std::vector<std::string>& files) {
  std::string j = "[";
  for (size_t i = 0; i < files.size(); ++i) j += (i ? ", " : "") + quoted(files[i]);
  return j + "]";
}

std::string sceneName(const std::string& scenePath) {
  // Shared scenes are DIR/scene.pbrt: the directory names the scene there.
  std::filesystem::path p(scenePath);
  std::string name = p.stem().string();
  if (name == "scene" && !p.parent_path().filename().empty())
    name = p.parent_path().filename().string();
  return name;
}

}  // namespace

std::string compareReportJson(const CompareResult& r, const CompareOptions& o) {
  std::string j = "{\n";
  j += fmt::format("\"scene\": {},\n\"scenePath\": {},\n", quoted(sceneName(o.scenePath)),
                   quoted(o.scenePath));
  j += fmt::format("\"width\": {}, \"height\": {},\n", r.width, r.height);
  j += fmt::format("\"budget\": {},\n", quoted(o.timeBudget > 0
                                                   ? fmt::format("{:g} s each", o.timeBudget)
                                                   : fmt::format("{} spp each", o.spp)));
  j += fmt::format("\"reference\": {},\n\"referencePng\": {},\n", quoted(o.refPath),
                   quoted(r.referencePngFile));
  j += fmt::format("\"filter\": {},\n\"relMseEpsilon\": {},\n", quoted(r.filterName),
                   number(RelMseEpsilon));
  j += fmt::format("\"plot\": {},\n\"skipped\": {},\n\"techniquesSkipped\": {},\n",
                   quoted(r.plotFile), fileList(r.skipped), quoted(r.techniquesSkipped));
  j += "\"errorMap\": {\"min\": " + number(ErrorMapMin) + ", \"max\": " + number(ErrorMapMax) +
       ", \"stops\": [";
  const auto& stops = errorMapStops();
  for (size_t i = 0; i < stops.size(); ++i)
    j += fmt::format("{}[{}, {}, {}]", i ? ", " : "", stops[i][0], stops[i][1], stops[i][2]);
  j += "]},\n";
  j += fmt::format("\"cropsAutomatic\": {},\n\"crops\": [", r.cropsChosenAutomatically);
  for (size_t c = 0; c < r.crops.size(); ++c)
    j += fmt::format("{}{{\"x0\": {}, \"y0\": {}, \"x1\": {}, \"y1\": {}, \"reference\": {}}}",
                     c ? ", " : "", r.crops[c].x0, r.crops[c].y0, r.crops[c].x1, r.crops[c].y1,
                     quoted(c < r.referenceCropFiles.size() ? r.referenceCropFiles[c] : ""));
  j += "],\n\"integrators\": [\n";
  for (size_t i = 0; i < r.entries.size(); ++i) {
    const CompareEntry& e = r.entries[i];
    const RenderStats& s = e.job.stats;
    double t = s.renderSeconds;
    j += fmt::format(
        "{{\"name\": {}, \"params\": {}, \"exr\": {}, \"png\": {}, \"errorMapPng\": {}, "
        "\"spp\": {}, \"renderSeconds\": {}, \"samplesPerSecond\": {}, \"raysPerSecond\": {}, "
        "\"peakMemoryMiB\": {}, \"nanSamples\": {}, \"negativeSamples\": {}, \"crops\": {}, "
        "\"interrupted\": {}",
        quoted(e.name), e.job.integratorParams.empty() ? "{}" : e.job.integratorParams,
        quoted(e.exrFile), quoted(e.pngFile), quoted(e.errorMapFile), s.sppDone, number(t),
        number(t > 0 ? s.cameraSamples / t : 0), number(t > 0 ? s.rays / t : 0),
        number(e.job.peakMemoryMiB), s.nanSamples, s.negativeSamples, fileList(e.cropFiles),
        s.interrupted);
    if (e.diff)
      j += fmt::format(", \"rmse\": {}, \"relMse\": {}, \"meanRatio\": [{}, {}, {}]",
                       number(e.diff->rmse), number(e.diff->relMse), number(e.diff->meanRatio.r),
                       number(e.diff->meanRatio.g), number(e.diff->meanRatio.b));
    if (e.rmseVsTime) j += ", \"slope\": " + number(e.rmseVsTime->slope);
    if (!e.techniques.directory.empty())
      j += fmt::format(", \"techniques\": {{\"directory\": {}, \"grids\": {}, \"seconds\": {}, "
                       "\"identical\": {}}}",
                       quoted(e.techniques.directory), fileList(e.techniques.grids),
                       number(e.techniques.seconds), e.techniques.identical);
    j += ", \"convergence\": [";
    for (size_t k = 0; k < e.convergence.size(); ++k) {
      const ConvergencePoint& p = e.convergence[k];
      j += fmt::format("{}{{\"spp\": {}, \"seconds\": {}, \"rmse\": {}, \"relMse\": {}}}",
                       k ? ", " : "", p.spp, number(p.seconds), number(p.rmse), number(p.relMse));
    }
    j += std::string("]}") + (i + 1 < r.entries.size() ? ",\n" : "\n");
  }
  j += "]\n}";
  return j;
}

std::string compareSummaryMarkdown(const CompareResult& r, const CompareOptions& o) {
  std::string md = fmt::format("{} at {}x{}, {}", sceneName(o.scenePath), r.width, r.height,
                               o.timeBudget > 0 ? fmt::format("{:g} s each", o.timeBudget)
                                                : fmt::format("{} spp each", o.spp));
  md += o.refPath.empty() ? ", no reference\n\n" : ", reference " + o.refPath + "\n\n";
  md += "| integrator | spp | render s | samples/s | rays/s | peak MiB |";
  md += o.refPath.empty() ? "\n|---|---|---|---|---|---|\n"
                          : " RMSE | relMSE | mean ratio R G B | RMSE-vs-time slope |\n"
                            "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CompareEntry& e : r.entries) {
    const RenderStats& s = e.job.stats;
    const double t = s.renderSeconds;
    md += fmt::format("| {}{} | {} | {:.2f} | {:.3g} | {:.3g} | {:.1f} |", e.name,
                      s.interrupted ? " (interrupted)" : "", s.sppDone, t,
                      t > 0 ? s.cameraSamples / t : 0.0, t > 0 ? s.rays / t : 0.0,
                      e.job.peakMemoryMiB);
    if (e.diff)
      md += fmt::format(" {:.5g} | {:.5g} | {:.4f} {:.4f} {:.4f} | {} |", e.diff->rmse,
                        e.diff->relMse, e.diff->meanRatio.r, e.diff->meanRatio.g,
                        e.diff->meanRatio.b,
                        e.rmseVsTime ? fmt::format("{:.2f}", e.rmseVsTime->slope) : "-");
    md += "\n";
  }
  for (const std::string& name : r.skipped) md += "| " + name + " (not rendered) |\n";
  return md;
}

std::string compareReportHtml(const CompareResult& r, const CompareOptions& o) {
  std::string html = compareReportTemplate();
  auto fill = [&html](const std::string& key, const std::string& value) {
    for (size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + value.size()))
      html.replace(at, key.size(), value);
  };
  fill("@TITLE@", htmlEscaped("pathlab compare: " + sceneName(o.scenePath)));
  fill("@DATA_JSON@", compareReportJson(r, o));
  return html;
}

}  // namespace pathlab
