#include "post/post_report.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "hbm/version.hpp"
#include "post/file_util.hpp"
#include "post/png_plot.hpp"
#include "post/svg_plot.hpp"

namespace hbm::post {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string file_stem(std::size_t i, const std::string& name) {
  std::string s = fmt::format("{:02d}_", i + 1);
  for (char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return s;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
  return o;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  o += '"';
  return o;
}

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("nan"); }

/// Plots, one per criterion: every run's curves, test and corridor curves of the first run.
struct PlotFile {
  std::string stem, svg, title;
  int width = 0, height = 0;  ///< px, of the SVG and of its PNG twin
};
std::vector<PlotFile> make_plots(const PostConfig& config, const std::vector<CriterionResult>& results) {
  std::vector<PlotFile> plots;
  for (std::size_t i = 0; i < config.criteria.size(); ++i) {
    PlotSpec p;
    bool first = true;
    std::string unit, quantity, value_unit;
    std::size_t runs = 0;
    const std::vector<double>* times = nullptr;
    double value = 0;
    for (const CriterionResult& r : results) {
      if (r.index != i) continue;
      unit = r.plot_unit, quantity = r.plot_quantity, times = &r.times, value = r.value, value_unit = r.unit;
      ++runs;
      for (const PlotCurve& c : r.curves) {
        if (c.kind != PlotCurve::Kind::run && !first) continue;
        const auto style = c.kind == PlotCurve::Kind::run    ? PlotSeries::Style::line
                           : c.kind == PlotCurve::Kind::test ? PlotSeries::Style::test
                                                             : PlotSeries::Style::corridor;
        p.series.push_back({c.label, c.t_ms, c.y, style});
      }
      if (first) p.title = fmt::format("{} ({})", r.name, r.criterion);
      first = false;
    }
    if (first) continue;
    p.x_label = "time [ms]";
    p.y_label = fmt::format("{} [{}]", quantity, unit);
    if (runs == 1 && times) {  // mark the peak time or the window / interval of the criterion
      for (double t : *times) p.markers.push_back(1e3 * t);
      p.title += fmt::format(" = {:.5g} {}", value, value_unit == "1" ? "" : value_unit);
    }
    p.id = file_stem(i, config.criteria[i].name);
    plots.push_back({p.id, render_svg(p), p.title, p.width, p.height});
  }
  return plots;
}

/// plot: the plot's file stem (empty: none).
json result_json(const CriterionResult& r, const std::string& plot) {
  json j{{"run", r.run},     {"name", r.name}, {"criterion", r.criterion},
         {"value", r.value}, {"unit", r.unit}, {"time_s", r.times}};
  if (r.rirv) j["rirv"] = *r.rirv;
  if (r.rating)
    j["iso18571"] = {{"total", r.rating->total},         {"grade", std::string(iso18571_grade(r.rating->total))},
                     {"corridor", r.rating->corridor},   {"phase", r.rating->phase},
                     {"magnitude", r.rating->magnitude}, {"slope", r.rating->slope},
                     {"shift_samples", r.rating->shift}};
  if (r.corridor_fraction) j["corridor_fraction"] = *r.corridor_fraction;
  for (const auto& [k, v] : r.extra) j["extra"][k] = v;
  if (!plot.empty()) j["plot"] = fmt::format("plots/{}.svg", plot), j["plot_png"] = fmt::format("plots/{}.png", plot);
  return j;
}

std::string results_csv(const std::vector<CriterionResult>& results) {
  std::string s = "run,name,criterion,value,unit,time_s,time2_s,rirv,iso18571,grade,corridor_fraction\n";
  for (const CriterionResult& r : results) {
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(r.run), csv_field(r.name), r.criterion,
                     num(r.value), csv_field(r.unit), r.times.empty() ? "" : num(r.times[0]),
                     r.times.size() > 1 ? num(r.times[1]) : "", r.rirv ? num(*r.rirv) : "",
                     r.rating ? num(r.rating->total) : "", r.rating ? iso18571_grade(r.rating->total) : "",
                     r.corridor_fraction ? num(*r.corridor_fraction) : "");
  }
  return s;
}

/// The further values of a result: Nij modes; head excursion components (report unit) at their times.
std::string details(const CriterionResult& r) {
  std::string d;
  for (std::size_t i = 0; i < r.extra.size(); ++i) {
    const auto& [k, v] = r.extra[i];
    if (k.rfind("t_", 0) == 0) continue;  // a time, shown with its value
    d += fmt::format("{}{} {}", d.empty() ? "" : "; ", html_escape(k), num(v));
    if (i + 1 < r.extra.size() && r.extra[i + 1].first == "t_" + k)
      d += fmt::format(" {} at {:.4g} ms", html_escape(r.unit), 1e3 * r.extra[i + 1].second);
  }
  return d;
}

std::string report_html(const std::vector<RunRef>& runs, const PostConfig& config,
                        const std::vector<CriterionResult>& results, const std::vector<PlotFile>& plots) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>hbm post report</title>\n"
      "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse;margin:1em 0}"
      "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}th{background:#eee}td.n{text-align:right}"
      "figure{margin:1.5em 0}figcaption{font-size:90%;color:#444}</style>\n</head>\n<body>\n";
  h += fmt::format("<h1>hbm post report</h1>\n<p>hbm {}; configuration: {}</p>\n<h2>Runs</h2>\n<ul>\n", version_string,
                   html_escape(config.path.empty() ? std::string("(defaults)") : config.path.string()));
  for (const RunRef& r : runs)
    h += fmt::format("<li><b>{}</b>: {}</li>\n", html_escape(r.label), html_escape(r.dir.string()));
  h += "</ul>\n<h2>Results</h2>\n<table>\n<tr><th>run</th><th>name</th><th>criterion</th><th>value</th><th>unit</th>"
       "<th>time [ms]</th><th>rIRV</th><th>ISO 18571</th><th>corridor</th><th>details</th></tr>\n";
  for (const CriterionResult& r : results) {
    std::string times;
    for (double t : r.times) times += fmt::format("{}{:.4g}", times.empty() ? "" : " – ", t * 1e3);
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"n\">{}</td><td>{}</td><td>{}</td><td class=\"n\">{}</td>"
        "<td>{}</td><td class=\"n\">{}</td><td>{}</td></tr>\n",
        html_escape(r.run), html_escape(r.name), r.criterion, num(r.value), html_escape(r.unit), times,
        r.rirv ? num(*r.rirv) : "",
        r.rating
            ? fmt::format("{:.3f} ({}; Z {:.3f}, E<sub>P</sub> {:.3f}, E<sub>M</sub> {:.3f}, E<sub>S</sub> {:.3f})",
                          r.rating->total, iso18571_grade(r.rating->total), r.rating->corridor, r.rating->phase,
                          r.rating->magnitude, r.rating->slope)
            : std::string(),
        r.corridor_fraction ? fmt::format("{:.1f} %", 100 * *r.corridor_fraction) : std::string(), details(r));
  }
  h += "</table>\n<h2>Plots</h2>\n";
  for (const PlotFile& p : plots)
    h += fmt::format("<figure>\n{}<figcaption>{} (plots/{}.svg, plots/{}.png)</figcaption>\n</figure>\n", p.svg,
                     html_escape(p.title), p.stem, p.stem);
  h += "</body>\n</html>\n";
  return h;
}

void write_text(const fs::path& p, const std::string& s) { write_file_atomically(p, s); }

}  // namespace

std::size_t write_post_outputs(const fs::path& out_in, const std::vector<RunRef>& runs, const PostConfig& config,
                               const std::vector<CriterionResult>& results) {
  const fs::path out = fs::absolute(out_in).lexically_normal();
  const fs::path target = out.filename().empty() ? out.parent_path() : out;
  if (fs::exists(target) &&
      !(fs::is_directory(target) && (fs::is_empty(target) || fs::exists(target / "results.json"))))
    throw std::invalid_argument(fmt::format(
        "--out {}: exists and is not an earlier hbm post output (no results.json); not replaced", target.string()));
  ensure_directory(target.parent_path());
  const fs::path tmp = target.parent_path() / fmt::format(".{}.partial-{}", target.filename().string(), getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  try {
    ensure_directory(tmp / "plots");
    const auto plots = make_plots(config, results);
    json j{{"program", "hbm post"}, {"hbm_version", version_string}, {"config", config.path.string()}};
    j["runs"] = json::array();
    for (const RunRef& r : runs) j["runs"].push_back({{"label", r.label}, {"dir", r.dir.string()}});
    j["results"] = json::array();
    for (const CriterionResult& r : results) {
      std::string plot;
      for (const PlotFile& p : plots)
        if (p.stem == file_stem(r.index, config.criteria[r.index].name)) plot = p.stem;
      j["results"].push_back(result_json(r, plot));
    }
    for (const PlotFile& p : plots) {
      write_text(tmp / "plots" / fmt::format("{}.svg", p.stem), p.svg);
      write_png_from_svg(p.svg, p.width, p.height, tmp / "plots" / fmt::format("{}.png", p.stem));
    }
    write_text(tmp / "results.csv", results_csv(results));
    write_text(tmp / "report.html", report_html(runs, config, results, plots));
    write_text(tmp / "results.json", fmt::format("{}\n", j.dump(2)));  // last: its presence marks a whole output
    if (fs::exists(target)) fs::remove_all(target);
    fs::rename(tmp, target);
    return plots.size();
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace hbm::post
