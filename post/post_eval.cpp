#include "post/post_eval.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "post/excursion_eval.hpp"
#include "post/injury_criteria.hpp"
#include "post/recorded.hpp"

namespace hbm::post {

namespace {

namespace fs = std::filesystem;

/// Recorded files read once per evaluation.
class RecordedCache {
 public:
  const RecordedData& get(const fs::path& p) {
    auto it = files_.find(p.string());
    if (it == files_.end()) it = files_.emplace(p.string(), read_recorded(p)).first;
    return it->second;
  }

 private:
  std::map<std::string, RecordedData> files_;
};

std::string quantity_name(Quantity q) {
  switch (q) {
    case Quantity::time:
      return "time";
    case Quantity::length:
      return "length";
    case Quantity::velocity:
      return "velocity";
    case Quantity::acceleration:
      return "acceleration";
    case Quantity::force:
      return "force";
    case Quantity::moment:
      return "moment";
    case Quantity::pressure:
      return "pressure";
    case Quantity::volume:
      return "volume";
    case Quantity::angular_velocity:
      return "angular velocity";
    case Quantity::mass:
      return "mass";
    case Quantity::mass_flow:
      return "mass flow";
    case Quantity::temperature:
      return "temperature";
    case Quantity::dimensionless:
      return "dimensionless";
  }
  return "?";
}

/// The report unit of a quantity: the criterion's own when it measures that quantity.
std::pair<std::string, double> report_unit(const CriterionConfig& c, Quantity q, bool strict) {
  if (q == Quantity::dimensionless) return {"1", 1.0};  // HIC, Nij, BrIC: "unit" is then the plot's
  if (!c.unit.empty()) {
    const Unit u = parse_unit(c.unit);
    if (u.quantity == q) return {c.unit, u.factor};
    if (strict)
      throw std::invalid_argument(fmt::format("{}.unit: '{}' is not a unit of {}", c.key, c.unit, quantity_name(q)));
  }
  const std::string d(default_report_unit(q));
  return {d, parse_unit(d).factor};
}

Channel load(const CriterionConfig& c, const std::string& which, const RunRef& run, const PostConfig& cfg,
             RecordedCache& files) {
  const ChannelRef& ref = c.channels.at(which);
  try {
    if (ref.from_file()) return filter_channel(files.get(ref.file).channel(ref.name), c.cfc);
    return finish_signal(read_run_signal(run.dir, ref.run, cfg.units), c.cfc);
  } catch (const std::invalid_argument& e) {
    const std::string where = c.channels.size() == 1 ? "channel" : fmt::format("channels.{}", which);
    throw std::invalid_argument(fmt::format("{} ({}).{}: {}", c.key, c.name, where, e.what()));
  }
}

void require_quantity(const CriterionConfig& c, const Channel& ch, Quantity q) {
  if (ch.quantity != q)
    throw std::invalid_argument(fmt::format("{} ({}): {} needs a channel of {}; '{}' is {}", c.key, c.name, c.criterion,
                                            quantity_name(q), ch.name, quantity_name(ch.quantity)));
}

PlotCurve curve(const std::string& label, const Channel& ch, double factor, PlotCurve::Kind kind) {
  PlotCurve p{label, {}, {}, kind};
  p.t_ms.reserve(ch.t.size());
  for (double t : ch.t) p.t_ms.push_back(t * 1e3);
  for (double y : ch.y) p.y.push_back(y / factor);
  return p;
}

std::size_t arg_best(const std::vector<double>& y, const std::string& how) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < y.size(); ++i) {
    const bool better = how == "max" ? y[i] > y[k] : how == "min" ? y[i] < y[k] : std::abs(y[i]) > std::abs(y[k]);
    if (better) k = i;
  }
  return k;
}

/// Same time axis for channels of one criterion (nij, bric).
void same_axis(const CriterionConfig& c, const std::vector<const Channel*>& chans) {
  for (const Channel* ch : chans) {
    bool same = ch->t.size() == chans[0]->t.size();
    for (std::size_t i = 0; same && i < ch->t.size(); ++i)
      same = std::abs(ch->t[i] - chans[0]->t[i]) <= 1e-9 * std::max(1.0, std::abs(chans[0]->t[i]));
    if (!same)
      throw std::invalid_argument(fmt::format("{} ({}): channels '{}' and '{}' are on different time axes", c.key,
                                              c.name, chans[0]->name, ch->name));
  }
}

CriterionResult evaluate_one(const CriterionConfig& c, const RunRef& run, const PostConfig& cfg, RecordedCache& files) {
  CriterionResult r;
  r.run = run.label;
  r.name = c.name;
  r.criterion = c.criterion;
  const std::string& k = c.criterion;
  double value_si = 0;
  Quantity q = Quantity::dimensionless;
  std::optional<Channel> signal;  // the single channel a test curve is compared with
  auto label = [&](const Channel& ch) { return fmt::format("{}: {}", run.label, ch.name); };

  if (k == "head_excursion") {
    const auto [pu, pf] = report_unit(c, Quantity::length, true);
    value_si = evaluate_head_excursion(c, run, cfg.units, pf, r);
    q = Quantity::length, r.plot_unit = pu;
  } else if (k == "rmax") {
    // THOR-like Rmax (§7.4): the largest displacement of any chest point relative to the spine
    // reference, in the reference's frame (head_excursion's resultant, point by point).
    const auto [pu, pf] = report_unit(c, Quantity::length, true);
    double best = -1;
    for (const auto& [n, ch] : c.channels) {
      if (n == "reference") continue;
      CriterionConfig one = c;
      one.channels = {{"head", ch}, {"reference", c.channels.at("reference")}};
      one.key = fmt::format("{}.channels.{}", c.key, n);
      CriterionResult part;
      const double v = evaluate_head_excursion(one, run, cfg.units, pf, part);
      r.extra.push_back({n, v / pf});
      r.extra.push_back({fmt::format("t_{}", n), part.times.at(0)});
      PlotCurve curve = std::move(part.curves.back());  // the resultant
      curve.label = fmt::format("{}: {}", run.label, n);
      r.curves.push_back(std::move(curve));
      if (v > best) best = v, r.times = part.times;
    }
    value_si = best, q = Quantity::length, r.plot_unit = pu;
    r.plot_quantity = "chest point displacement";
  } else if (k == "rib_strain") {
    // Per rib: the peak over time of the element quantity (default the largest principal strain,
    // largest over the points), largest over the rib's elements; the value is the largest rib peak.
    double best = -std::numeric_limits<double>::infinity(), best_t = 0;
    for (const ElementGroup& g : c.ribs) {
      std::vector<RawSignal> raws;
      try {
        raws = read_elout_signals(run.dir, c.elements, g.ids, cfg.units);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("{} ({}).ribs '{}': {}", c.key, c.name, g.name, e.what()));
      }
      double peak = -std::numeric_limits<double>::infinity(), peak_t = 0;
      int peak_id = 0;
      Channel envelope;  // the rib's largest element value at each time (plotted)
      for (std::size_t j = 0; j < raws.size(); ++j) {
        const Channel ch = finish_signal(raws[j], c.cfc);
        q = ch.quantity;
        if (j == 0) envelope = Channel{g.name, ch.quantity, ch.t, ch.y, c.cfc};
        for (std::size_t i = 0; i < ch.y.size(); ++i) {
          if (i < envelope.y.size() && (std::isnan(envelope.y[i]) || ch.y[i] > envelope.y[i])) envelope.y[i] = ch.y[i];
          if (ch.y[i] > peak) peak = ch.y[i], peak_t = ch.t[i], peak_id = g.ids[j];
        }
      }
      if (!std::isfinite(peak))
        throw std::invalid_argument(fmt::format("{} ({}).ribs '{}': no finite values", c.key, c.name, g.name));
      const double f = report_unit(c, q, true).second;
      r.extra.push_back({g.name, peak / f});
      r.extra.push_back({g.name + ".time_s", peak_t});
      r.extra.push_back({g.name + ".element", static_cast<double>(peak_id)});
      r.curves.push_back(curve(fmt::format("{}: {}", run.label, g.name), envelope, report_unit(c, q, false).second,
                               PlotCurve::Kind::run));
      if (peak > best) best = peak, best_t = peak_t;
    }
    value_si = best, r.times = {best_t};
    r.plot_unit = report_unit(c, q, false).first;
    r.plot_quantity = c.elements.quantity == "stress" ? quantity_name(q) : c.elements.quantity;
  } else if (k == "nij" || k == "bric") {
    const auto names =
        k == "nij" ? std::vector<std::string>{"fx", "fz", "my"} : std::vector<std::string>{"wx", "wy", "wz"};
    std::vector<Channel> ch;
    for (const auto& n : names) ch.push_back(load(c, n, run, cfg, files));
    same_axis(c, {&ch[0], &ch[1], &ch[2]});
    if (k == "nij") {
      require_quantity(c, ch[0], Quantity::force), require_quantity(c, ch[1], Quantity::force),
          require_quantity(c, ch[2], Quantity::moment);
      NijIntercepts in;
      try {
        in = nij_intercepts(c.dummy);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("{}.intercepts: {}", c.key, e.what()));
      }
      const NijResult n = nij(ch[0].t, ch[0].y, ch[1].y, ch[2].y, in, c.condyle_offset);
      value_si = n.max.value;
      r.times = {n.max.t};
      r.extra = {{"NTE", n.nte.value}, {"NTF", n.ntf.value}, {"NCE", n.nce.value}, {"NCF", n.ncf.value}};
      r.plot_unit = si_unit(Quantity::dimensionless);  // "1"
      r.plot_quantity = "Nij";
      r.curves.push_back(
          curve(fmt::format("{}: Nij", run.label), Channel{"Nij", q, ch[0].t, n.series, 0}, 1, PlotCurve::Kind::run));
    } else {
      for (const Channel& x : ch) require_quantity(c, x, Quantity::angular_velocity);
      value_si = bric(ch[0].y, ch[1].y, ch[2].y);
      r.plot_unit = si_unit(Quantity::angular_velocity);
      r.plot_quantity = quantity_name(Quantity::angular_velocity);
      for (const Channel& x : ch) r.curves.push_back(curve(label(x), x, 1, PlotCurve::Kind::run));
    }
  } else {
    Channel ch = load(c, "signal", run, cfg, files);
    if (k == "peak" || k == "max" || k == "min") {
      const std::size_t i = arg_best(ch.y, k);
      value_si = ch.y[i], q = ch.quantity, r.times = {ch.t[i]};
    } else if (k == "deflection") {
      require_quantity(c, ch, Quantity::length);
      const std::size_t i = arg_best(ch.y, "max");
      value_si = ch.y[i], q = Quantity::length, r.times = {ch.t[i]};
    } else if (k == "hic15" || k == "hic36") {
      require_quantity(c, ch, Quantity::acceleration);
      std::vector<double> ag(ch.y);
      for (double& a : ag) a /= kStandardGravity;
      const HicResult h = hic(ch.t, ag, k == "hic15" ? kHic15Window : kHic36Window);
      value_si = h.value, r.times = {h.t1, h.t2};
    } else if (k == "clip3ms" || k == "clip3ms_single") {
      require_quantity(c, ch, Quantity::acceleration);
      const ClipResult cl =
          k == "clip3ms" ? clip_cumulative(ch.t, ch.y, c.duration) : clip_single(ch.t, ch.y, c.duration);
      value_si = cl.level, q = Quantity::acceleration, r.times = {cl.t1, cl.t2};
    } else if (k == "vc") {
      require_quantity(c, ch, Quantity::length);
      VcConstants vc{};
      if (!c.dummy.empty()) {
        try {
          vc = vc_constants(c.dummy);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(fmt::format("{}.dummy: {}", c.key, e.what()));
        }
      } else {
        vc = {*c.vc_scale, *c.vc_dc};
      }
      const VcResult v = viscous_criterion(ch.t, ch.y, vc, 0);  // the channel's own filter (cfc) is applied
      value_si = v.value, q = Quantity::velocity, r.times = {v.t};
    }
    const auto [pu, pf] = report_unit(c, ch.quantity, false);
    r.plot_unit = pu;
    r.plot_quantity = c.criterion == "vc" || c.criterion == "deflection" ? "deflection" : quantity_name(ch.quantity);
    r.curves.push_back(curve(label(ch), ch, pf, PlotCurve::Kind::run));
    signal = std::move(ch);
  }

  const auto [unit, factor] = report_unit(c, q, true);
  r.unit = unit;
  r.value = value_si / factor;
  if (c.irv) r.rirv = r.value / *c.irv;
  if (!c.irv_table.empty()) {
    try {
      r.rirv = rirv(irv_table_3yo(), c.irv_key, value_si);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}.irv.key: {}", c.key, e.what()));
    }
  }

  if ((c.test || c.corridor_lower) && !signal)
    throw std::invalid_argument(
        fmt::format("{}: a test curve or corridor needs a one-channel criterion, not {}", c.key, c.criterion));
  const double pf = parse_unit(r.plot_unit).factor;
  auto recorded = [&](const CurveRef& ref, const std::string& key) -> const Channel& {
    try {
      const Channel& t = files.get(ref.file).channel(ref.channel);
      if (t.quantity != signal->quantity)
        throw std::invalid_argument(fmt::format("'{}' is {}, the criterion's channel is {}", ref.channel,
                                                quantity_name(t.quantity), quantity_name(signal->quantity)));
      return t;
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}.{}: {}", c.key, key, e.what()));
    }
  };
  if (c.test) {
    const Channel& t = recorded(*c.test, "test");
    double tb = std::max(t.t.front(), signal->t.front()), te = std::min(t.t.back(), signal->t.back());
    if (c.rating_window) tb = c.rating_window->first, te = c.rating_window->second;
    try {
      r.rating = iso18571_rate(t.t, t.y, signal->t, signal->y, tb, te);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}.test: ISO 18571 over [{}, {}] s: {}", c.key, tb, te, e.what()));
    }
    r.curves.push_back(curve(fmt::format("test: {}", t.name), t, pf, PlotCurve::Kind::test));
  }
  if (c.corridor_lower) {
    const Channel& lo = recorded(*c.corridor_lower, "corridor.lower");
    const Channel& hi = recorded(*c.corridor_upper, "corridor.upper");
    r.corridor_fraction = corridor_fraction(signal->t, signal->y, lo.t, lo.y, hi.t, hi.y);
    r.curves.push_back(curve(fmt::format("corridor: {}", lo.name), lo, pf, PlotCurve::Kind::corridor));
    r.curves.push_back(curve(fmt::format("corridor: {}", hi.name), hi, pf, PlotCurve::Kind::corridor));
  }
  return r;
}

}  // namespace

std::vector<CriterionResult> evaluate(const PostConfig& config, const std::vector<RunRef>& runs) {
  RecordedCache files;
  std::vector<CriterionResult> out;
  for (std::size_t i = 0; i < config.criteria.size(); ++i)
    for (const RunRef& run : runs) {
      out.push_back(evaluate_one(config.criteria[i], run, config, files));
      out.back().index = i;
    }
  return out;
}

}  // namespace hbm::post
