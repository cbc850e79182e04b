#include "post/excursion_eval.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>

#include "post/injury_criteria.hpp"

namespace hbm::post {

namespace {

/// A point's three position components on its (uniform after finish_signal) axis, in m.
struct Track {
  std::string name;
  std::vector<double> t;
  std::array<std::vector<double>, 3> x;
};

Track read_track(const RunChannelSpec& spec_in, const RunRef& run, const RunUnits& units, int cfc) {
  RunChannelSpec spec = spec_in;
  spec.quantity = spec.source == "rigid_body" ? "position" : "coordinates";
  Track tr;
  for (int k = 0; k < 3; ++k) {
    spec.component = std::string(1, static_cast<char>('x' + k));
    Channel ch = finish_signal(read_run_signal(run.dir, spec, units), cfc);
    if (k == 0) tr.t = std::move(ch.t), tr.name = fmt::format("{} {}", spec.source, spec.ids.at(0));
    tr.x[static_cast<std::size_t>(k)] = std::move(ch.y);
  }
  return tr;
}

/// y(tq) by linear interpolation of (t, y); tq within [t.front(), t.back()].
double at(const std::vector<double>& t, const std::vector<double>& y, double tq) {
  if (t.size() == 1) return y[0];
  const auto it = std::upper_bound(t.begin(), t.end(), tq);
  const std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(it - t.begin()), 1, t.size() - 1);
  const double w = (tq - t[j - 1]) / (t[j] - t[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

}  // namespace

double evaluate_head_excursion(const CriterionConfig& c, const RunRef& run, const RunUnits& units, double report_factor,
                               CriterionResult& r) {
  auto where = [&](const std::string& ch, const std::invalid_argument& e) {
    return std::invalid_argument(fmt::format("{} ({}).channels.{}: {}", c.key, c.name, ch, e.what()));
  };
  Track head;
  try {
    head = read_track(c.channels.at("head").run, run, units, c.cfc);
  } catch (const std::invalid_argument& e) {
    throw where("head", e);
  }
  std::optional<Track> ref;
  RawSignal rot;
  const bool has_ref = c.channels.count("reference") > 0;
  try {
    if (has_ref) ref = read_track(c.channels.at("reference").run, run, units, c.cfc);
    if (c.frame_from_reference) rot = read_run_rotation(run.dir, c.channels.at("reference").run.ids.at(0), units);
  } catch (const std::invalid_argument& e) {
    throw where("reference", e);
  }
  // The head's samples inside the reference's (and the rotation's) time range, to round-off:
  // /nodout and /rbdout may have other output steps; the reference is interpolated linearly.
  double lo = head.t.front(), hi = head.t.back();
  const double eps = 1e-9 * std::max(1e-3, std::abs(hi));
  if (ref) lo = std::max(lo, ref->t.front()), hi = std::min(hi, ref->t.back());
  if (!rot.t.empty()) lo = std::max(lo, rot.t.front()), hi = std::min(hi, rot.t.back());
  std::vector<double> t;
  std::vector<Vec3> h, rp;
  std::vector<std::array<double, 9>> q;
  for (std::size_t i = 0; i < head.t.size(); ++i) {
    const double ti = head.t[i];
    if (ti < lo - eps || ti > hi + eps) continue;
    t.push_back(ti);
    h.push_back({head.x[0][i], head.x[1][i], head.x[2][i]});
    if (ref) {
      const double tc = std::clamp(ti, ref->t.front(), ref->t.back());
      rp.push_back({at(ref->t, ref->x[0], tc), at(ref->t, ref->x[1], tc), at(ref->t, ref->x[2], tc)});
    }
    if (!rot.t.empty()) {
      const double tc = std::clamp(ti, rot.t.front(), rot.t.back());
      std::array<double, 9> m{};
      for (std::size_t k = 0; k < 9; ++k) m[k] = at(rot.t, rot.components[k], tc);  // per entry [approx.]
      q.push_back(m);
    }
  }
  if (t.empty())
    throw std::invalid_argument(
        fmt::format("{} ({}): the head's and the reference's histories do not overlap in time", c.key, c.name));
  ExcursionResult e;
  try {
    e = head_excursion(t, h, rp, q, c.frame);
  } catch (const std::invalid_argument& ex) {
    throw std::invalid_argument(fmt::format("{} ({}): {}", c.key, c.name, ex.what()));
  }
  const std::pair<const char*, const ExcursionPeak*> peaks[4] = {
      {"forward", &e.forward}, {"lateral", &e.lateral}, {"vertical", &e.vertical}, {"resultant", &e.resultant}};
  double value = 0;
  for (int k = 0; k < 4; ++k) {
    const auto& [name, p] = peaks[k];
    r.extra.push_back({name, p->value / report_factor});
    r.extra.push_back({fmt::format("t_{}", name), p->t});
    if (c.component == name) value = p->value, r.times = {p->t};
    PlotCurve curve{fmt::format("{}: {} {}{}", run.label, head.name, name,
                                ref ? fmt::format(" rel. {}", ref->name) : std::string()),
                    {},
                    {},
                    PlotCurve::Kind::run};
    for (std::size_t i = 0; i < t.size(); ++i)
      curve.t_ms.push_back(1e3 * t[i]), curve.y.push_back(e.series[static_cast<std::size_t>(k)][i] / report_factor);
    r.curves.push_back(std::move(curve));
  }
  r.plot_quantity = "head excursion";
  return value;
}

}  // namespace hbm::post
