/// \file reproduce_index.cpp
/// \brief index.html of `episervo reproduce`: the report, the figures, and every case with its
///        outcome and links to its run page (when it has images), plots and summary.

#include <filesystem>
#include <string>

#include "episervo/common/units.h"
#include "reproduce_cases.h"
#include "text_format.h"

namespace episervo {
namespace app {

namespace fs = std::filesystem;

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string link(const std::string& href, const std::string& text) {
  return "<a href=\"" + escape(href) + "\">" + escape(text) + "</a>";
}

}  // namespace

std::string reproduceIndexHtml(const Reproduction& r, const std::string& dir) {
  const fs::path root(dir);
  std::string h =
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>episervo reproduce</title>\n"
      "<style>body{font:14px/1.4 system-ui,sans-serif;max-width:1200px;margin:0 auto;padding:12px 20px}"
      "table{border-collapse:collapse}td,th{border:1px solid #ddd;padding:2px 8px;text-align:left}"
      "td.ok{color:#171}td.bad{color:#b22}img{max-width:48%;border:1px solid #eee;margin:2px}</style>\n"
      "</head>\n<body>\n<h1>episervo reproduce</h1>\n<p>";
  h += std::string(r.quick ? "Quick mode (dt = 20 ms; estimated cases at a 10 Hz camera). " : "") +
       "The report: " + link("report.md", "report.md") + " (the paper's claims, decided from the summaries). " +
       std::to_string(r.cases.size()) + " runs, " + fixed(r.total_s, 1) + " s.</p>\n<h2>Figures</h2>\n<p>";
  for (const ReproduceFigure& g : reproduceFigures())
    for (const char* kind : {"_paths.png", "_epipoles.png"}) {
      const std::string f = "figures/" + g.prefix + kind;
      if (fs::exists(root / f))
        h += "<a href=\"" + f + "\"><img src=\"" + f + "\" alt=\"" + escape(g.title) + "\"></a>";
    }
  for (const FovComparison& f : fovComparisons()) {
    const std::string file = "figures/" + f.prefix + ".png";
    if (fs::exists(root / file))
      h += "<a href=\"" + file + "\"><img src=\"" + file + "\" alt=\"" + escape(f.title) + "\"></a>";
  }
  h += "</p>\n<h2>Cases</h2>\n<table>\n<tr><th>case</th><th>scenario</th><th>outcome</th><th>final x [cm]</th>"
       "<th>final &phi; [deg]</th><th>links</th></tr>\n";
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    const ReproduceCase& c = r.cases[i];
    const ReproduceCaseResult& res = r.results[i];
    const std::string run = "runs/" + c.name + "/";
    h += "<tr><td>" + escape(c.name) + "</td><td>" + escape(c.file) + ".yaml" +
         (c.estimated_override ? " (estimated)" : "") + (c.depth == 1 ? " (step 2)" : "") +
         (c.fov == 0   ? " (room, fov_aware: false)"
          : c.fov == 1 ? " (room, fov_aware: true)"
                       : "") +
         "</td>";
    if (!res.ran) {
      h += "<td class=\"bad\">did not run (exit status " + std::to_string(res.status) + ")</td><td></td><td></td>";
    } else {
      h += std::string("<td class=\"") + (res.summary.converged ? "ok\">converged" : "bad\">did not converge") +
           "</td><td>" + fixed(100.0 * res.summary.final_pose.x, 2) + "</td><td>" +
           fixed(res.summary.final_pose.phi * common::kRadToDeg, 3) + "</td>";
    }
    h += "<td>";
    const std::pair<const char*, const char*> links[] = {
        {"index.html", "run page"}, {"plots/path.png", "path"}, {"summary.json", "summary"}, {"log.csv", "log"}};
    for (const auto& [file, text] : links)
      if (fs::exists(root / (run + file))) h += link(run + file, text) + " ";
    h += "</td></tr>\n";
  }
  h += "</table>\n";
  if (r.quick) h += "<p>Quick mode writes no images, hence no run pages; run without --quick for them.</p>\n";
  h += "</body>\n</html>\n";
  return h;
}

}  // namespace app
}  // namespace episervo
