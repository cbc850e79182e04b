#include "post/post_config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "post/named_points.hpp"

namespace hbm::post {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

/// A JSON object being read: every key must be read (or is refused by name at finish()).
class Obj {
 public:
  Obj(const json& j, std::string key, const fs::path& file) : j_(j), key_(std::move(key)), file_(file) {
    if (!j.is_object()) fail(key_, "must be an object");
  }
  [[noreturn]] void fail(const std::string& key, std::string_view why) const {
    throw std::invalid_argument(fmt::format("{}: {}: {}", file_.string(), key, why));
  }
  std::string at(std::string_view k) const { return key_.empty() ? std::string(k) : fmt::format("{}.{}", key_, k); }
  bool has(const std::string& k) {
    used_.insert(k);
    return j_.contains(k);
  }
  const json& raw(const std::string& k) {
    used_.insert(k);
    return j_.at(k);
  }
  std::string str(const std::string& k, std::string fallback = {}) {
    if (!has(k)) return fallback;
    if (!j_[k].is_string()) fail(at(k), "must be a string");
    return j_[k].get<std::string>();
  }
  double num(const std::string& k, double fallback) {
    if (!has(k)) return fallback;
    if (!j_[k].is_number()) fail(at(k), "must be a number");
    return j_[k].get<double>();
  }
  std::optional<double> opt_num(const std::string& k) {
    if (!has(k)) return std::nullopt;
    return num(k, 0);
  }
  int integer(const std::string& k) {
    if (!has(k) || !j_[k].is_number_integer()) fail(at(k), "must be an integer");
    return j_[k].get<int>();
  }
  void finish() const {
    for (const auto& [k, v] : j_.items())
      if (!used_.count(k)) fail(at(k), "unknown key");
  }
  const fs::path& file() const { return file_; }

 private:
  const json& j_;
  std::string key_;
  const fs::path& file_;
  std::set<std::string> used_;
};

fs::path resolve(const fs::path& config, const std::string& p) {
  const fs::path f(p);
  return f.is_absolute() || config.empty() ? f : config.parent_path() / f;
}

/// elout "point": "max", "min", a point index (an integer from 0) or a shell strain surface
/// ("inner", "mid", "outer"); stored as text.
std::string read_point(Obj& o) {
  if (!o.has("point")) return "max";
  const json& v = o.raw("point");
  if (v.is_number_integer() && v.get<int>() >= 0) return std::to_string(v.get<int>());
  if (v.is_string() && (v == "max" || v == "min" || v == "inner" || v == "mid" || v == "outer"))
    return v.get<std::string>();
  o.fail(o.at("point"), "must be \"max\", \"min\", a point index (integer from 0) or \"inner\", \"mid\", \"outer\"");
}

ChannelRef read_channel(const json& j, const std::string& key, const fs::path& file) {
  Obj o(j, key, file);
  ChannelRef c;
  c.run.source = o.str("source");
  if (c.run.source.empty())
    o.fail(o.at("source"),
           "missing (node, node_pair, rigid_body, contact, joint, section, belt, "
           "retractor, slipring, airbag, elout or file)");
  if (c.run.source == "file") {
    c.file = resolve(file, o.str("file"));
    c.name = o.str("name");
    if (c.file.empty() || c.name.empty()) o.fail(key, "source file needs 'file' and 'name'");
  } else if (c.run.source == "node_pair") {
    if (!o.has("ids") || !o.raw("ids").is_array() || o.raw("ids").size() != 2)
      o.fail(o.at("ids"), "node_pair needs two node ids");
    for (const auto& v : o.raw("ids")) {
      if (!v.is_number_integer()) o.fail(o.at("ids"), "must be integers");
      c.run.ids.push_back(v.get<int>());
    }
    c.run.quantity = o.str("quantity");
  } else {
    c.run.ids.push_back(o.integer("id"));
    c.run.quantity = o.str("quantity");
    c.run.component = o.str("component");
    if (c.run.source == "elout") {
      c.run.kind = o.str("kind");
      if (c.run.kind != "solid" && c.run.kind != "shell") o.fail(o.at("kind"), "must be \"solid\" or \"shell\"");
      c.run.point = read_point(o);
    } else {
      c.run.side = o.str("side", "slave");
    }
  }
  o.finish();
  return c;
}

CurveRef read_curve(const json& j, const std::string& key, const fs::path& file) {
  Obj o(j, key, file);
  CurveRef c{resolve(file, o.str("file")), o.str("channel")};
  if (c.file.empty() || c.channel.empty()) o.fail(key, "needs 'file' and 'channel'");
  o.finish();
  return c;
}

/// Channels each criterion takes: one "channel", or the named set.
std::vector<std::string> channel_names(const std::string& criterion) {
  if (criterion == "nij") return {"fx", "fz", "my"};
  if (criterion == "bric") return {"wx", "wy", "wz"};
  if (criterion == "head_excursion") return {"head", "reference"};  // reference optional
  if (criterion == "rmax") return {"reference"};                     // and the chest points, any names
  return {};
}

/// head_excursion's keys: frame {forward, lateral, vertical}, frame_from_reference, component.
void read_excursion(Obj& o, CriterionConfig& c) {
  for (const auto& [n, ch] : c.channels) {
    if (ch.from_file() || (ch.run.source != "node" && ch.run.source != "rigid_body"))
      o.fail(o.at(fmt::format("channels.{}.source", n)), "head_excursion takes a node or a rigid_body");
    if (!ch.run.quantity.empty() && ch.run.quantity != "coordinates" && ch.run.quantity != "position")
      o.fail(o.at(fmt::format("channels.{}.quantity", n)), "head_excursion reads positions (leave quantity out)");
  }
  if (o.has("frame")) {
    Obj f(o.raw("frame"), o.at("frame"), o.file());
    auto axis = [&](const std::string& k, Vec3& v) {
      if (!f.has(k)) return;
      const json& a = f.raw(k);
      if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
        f.fail(f.at(k), "must be [x, y, z] (global components)");
      v = {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
    };
    axis("forward", c.frame.forward), axis("lateral", c.frame.lateral), axis("vertical", c.frame.vertical);
    f.finish();
    try {
      c.frame = checked_excursion_frame(c.frame);
    } catch (const std::invalid_argument& e) {
      o.fail(o.at("frame"), e.what());
    }
  }
  if (o.has("frame_from_reference")) {
    if (!o.raw("frame_from_reference").is_boolean()) o.fail(o.at("frame_from_reference"), "must be true or false");
    c.frame_from_reference = o.raw("frame_from_reference").get<bool>();
    if (c.frame_from_reference &&
        (!c.channels.count("reference") || c.channels["reference"].run.source != "rigid_body"))
      o.fail(o.at("frame_from_reference"), "needs a rigid_body reference (its /rbdout rotation)");
  }
  c.component = o.str("component", "forward");
  if (c.component != "forward" && c.component != "lateral" && c.component != "vertical" && c.component != "resultant")
    o.fail(o.at("component"), fmt::format("'{}' (forward, lateral, vertical or resultant)", c.component));
}

CriterionConfig read_criterion(const json& j, const std::string& key, const fs::path& file) {
  Obj o(j, key, file);
  CriterionConfig c;
  c.key = key;
  c.criterion = o.str("criterion");
  const auto& known = known_criteria();
  if (std::find(known.begin(), known.end(), c.criterion) == known.end()) {
    std::string list;
    for (const auto& k : known) list += fmt::format("{}{}", list.empty() ? "" : ", ", k);
    o.fail(o.at("criterion"), fmt::format("unknown criterion '{}' (known: {})", c.criterion, list));
  }
  c.name = o.str("name", c.criterion);
  const auto names = channel_names(c.criterion);
  if (c.criterion == "rib_strain") {
    // The element quantity (default: largest principal strain, the largest over the points) and the ribs.
    c.elements.source = "elout";
    c.elements.kind = o.str("kind", "shell");
    if (c.elements.kind != "solid" && c.elements.kind != "shell") o.fail(o.at("kind"), "must be \"solid\" or \"shell\"");
    c.elements.quantity = o.str("quantity", "strain");
    c.elements.component = o.str("component", c.elements.quantity == "plastic_strain" ? "" : "max_principal");
    c.elements.point = read_point(o);
    if (!o.has("ribs") || !o.raw("ribs").is_array() || o.raw("ribs").empty())
      o.fail(o.at("ribs"), "must be a non-empty list of {\"name\": ..., \"ids\": [element ids]}");
    const json& ribs = o.raw("ribs");
    for (std::size_t i = 0; i < ribs.size(); ++i) {
      Obj r(ribs[i], o.at(fmt::format("ribs[{}]", i)), file);
      ElementGroup g;
      g.name = r.str("name", fmt::format("rib{}", i + 1));
      if (!r.has("ids") || !r.raw("ids").is_array() || r.raw("ids").empty())
        r.fail(r.at("ids"), "must be a non-empty list of element ids");
      for (const auto& v : r.raw("ids")) {
        if (!v.is_number_integer()) r.fail(r.at("ids"), "must be integers");
        g.ids.push_back(v.get<int>());
      }
      r.finish();
      c.ribs.push_back(std::move(g));
    }
  } else if (names.empty()) {
    if (!o.has("channel")) o.fail(o.at("channel"), "missing");
    c.channels["signal"] = read_channel(o.raw("channel"), o.at("channel"), file);
  } else {
    if (!o.has("channels"))
      o.fail(o.at("channels"), fmt::format("missing ({} needs {})", c.criterion, fmt::join(names, ", ")));
    Obj ch(o.raw("channels"), o.at("channels"), file);
    if (c.criterion == "rmax") {  // the chest points: every channel but the reference
      for (const auto& [n, v] : o.raw("channels").items())
        if (n != "reference") c.channels[n] = read_channel(ch.raw(n), ch.at(n), file);
      if (c.channels.empty()) ch.fail(o.at("channels"), "rmax needs one or more chest points besides the reference");
    }
    for (const auto& n : names) {
      if (!ch.has(n) && c.criterion == "head_excursion" && n == "reference") continue;  // the global origin
      if (!ch.has(n)) ch.fail(ch.at(n), "missing");
      c.channels[n] = read_channel(ch.raw(n), ch.at(n), file);
    }
    ch.finish();
  }
  if (o.has("cfc")) {
    const json& v = o.raw("cfc");
    if (v.is_string() && v.get<std::string>() == "none")
      c.cfc = 0;
    else if (v.is_number_integer() && (v == 0 || v == 60 || v == 180 || v == 600 || v == 1000))
      c.cfc = v.get<int>();
    else
      o.fail(o.at("cfc"), "must be 60, 180, 600, 1000, 0 or \"none\"");
  }
  c.unit = o.str("unit");
  if (!c.unit.empty()) {
    try {
      parse_unit(c.unit);
    } catch (const std::invalid_argument& e) {
      o.fail(o.at("unit"), e.what());
    }
  }
  if (o.has("irv")) {
    const json& v = o.raw("irv");
    if (v.is_number()) {
      c.irv = v.get<double>();
    } else {
      Obj irv(v, o.at("irv"), file);
      c.irv_table = irv.str("table");
      c.irv_key = irv.str("key");
      if (c.irv_table != "3yo") irv.fail(irv.at("table"), fmt::format("unknown table '{}' (known: 3yo)", c.irv_table));
      if (c.irv_key.empty()) irv.fail(irv.at("key"), "missing");
      irv.finish();
    }
  }
  if (o.has("test")) c.test = read_curve(o.raw("test"), o.at("test"), file);
  if (o.has("corridor")) {
    Obj co(o.raw("corridor"), o.at("corridor"), file);
    const fs::path f = resolve(file, co.str("file"));
    const std::string lo = co.str("lower"), hi = co.str("upper");
    if (f.empty() || lo.empty() || hi.empty()) co.fail(o.at("corridor"), "needs 'file', 'lower' and 'upper'");
    co.finish();
    c.corridor_lower = CurveRef{f, lo};
    c.corridor_upper = CurveRef{f, hi};
  }
  if (o.has("rating_window")) {
    const json& w = o.raw("rating_window");
    if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number() || !(w[0] < w[1]))
      o.fail(o.at("rating_window"), "must be [t_begin, t_end] in s, t_begin < t_end");
    c.rating_window = std::pair{w[0].get<double>(), w[1].get<double>()};
  }
  if (c.criterion == "vc") {
    c.dummy = o.str("dummy");
    c.vc_scale = o.opt_num("scale");
    c.vc_dc = o.opt_num("deformation_constant");
    if (c.dummy.empty() == !(c.vc_scale && c.vc_dc))
      o.fail(key, "vc needs either 'dummy' (H3, HF, ...) or 'scale' and 'deformation_constant' (m)");
  }
  if (c.criterion == "nij") {
    c.dummy = o.str("intercepts", "hybrid3_50m");
    c.condyle_offset = o.num("condyle_offset", 0.0);
  }
  if (c.criterion == "clip3ms" || c.criterion == "clip3ms_single") c.duration = o.num("duration", 0.003);
  if (c.criterion == "head_excursion") read_excursion(o, c);
  if (c.criterion == "rmax") {  // each point's displacement relative to the reference, in its frame
    const bool given = o.has("component");
    read_excursion(o, c);
    if (given && c.component != "resultant") o.fail(o.at("component"), "rmax is the resultant (leave component out)");
    c.component = "resultant";
  }
  o.finish();
  return c;
}

}  // namespace

const std::vector<std::string>& known_criteria() {
  static const std::vector<std::string> k{"peak", "max", "min",  "hic15", "hic36", "clip3ms", "clip3ms_single",
                                          "deflection", "vc", "nij", "bric", "head_excursion", "rib_strain", "rmax"};
  return k;
}

PostConfig parse_post_config(const std::string& text, const fs::path& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}: not valid JSON: {}", path.string(), e.what()));
  }
  PostConfig c;
  c.path = path;
  Obj o(j, "", path);
  if (o.has("units")) {
    Obj u(o.raw("units"), "units", path);
    try {
      c.units = run_units(u.str("length", "mm"), u.str("time", "ms"), u.str("mass", "kg"));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: {}", path.string(), e.what()));
    }
    u.finish();
  }
  if (!o.has("criteria") || !o.raw("criteria").is_array() || o.raw("criteria").empty())
    o.fail("criteria", "must be a non-empty list");
  const json& list = o.raw("criteria");
  for (std::size_t i = 0; i < list.size(); ++i)
    c.criteria.push_back(read_criterion(list[i], fmt::format("criteria[{}]", i), path));
  o.finish();
  return c;
}

PostConfig read_post_config(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot open the config", path.string()));
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  return parse_post_config(text, path);
}

PostConfig default_post_config(const fs::path& run_dir) {
  PostConfig c;
  auto add = [&](const std::string& source, int id, const std::string& quantity, const std::string& name) {
    CriterionConfig k;
    k.key = fmt::format("default {}", name);
    k.name = name;
    k.criterion = "peak";
    k.channels["signal"].run = RunChannelSpec{source, {id}, quantity, "", "slave"};
    c.criteria.push_back(std::move(k));
  };
  // Named points first (post/named_points.hpp); the other nodes' peaks are labelled by name or id.
  const std::vector<int> named = add_named_point_criteria(run_dir, c);
  const std::vector<int> node_ids = run_ids(run_dir, "nodout", "ids");
  const std::vector<std::string> node_names = run_node_names(run_dir);
  for (std::size_t i = 0; i < node_ids.size(); ++i) {
    const int id = node_ids[i];
    if (std::find(named.begin(), named.end(), id) != named.end()) continue;
    std::string label = point_name(node_names[i]);
    std::transform(label.begin(), label.end(), label.begin(), [](unsigned char ch) { return std::tolower(ch); });
    std::string name = label.empty() ? fmt::format("node_{}_accel", id) : fmt::format("{}_accel", label);
    for (const auto& k : c.criteria)
      if (k.name == name) name = fmt::format("{}_{}_accel", label, id);  // two nodes of one name
    add("node", id, "acceleration", name);
  }
  for (int id : run_ids(run_dir, "rbdout", "ids"))
    add("rigid_body", id, "acceleration", fmt::format("rigid_body_{}_accel", id));
  for (int id : run_ids(run_dir, "rcforc", "ids")) add("contact", id, "force", fmt::format("contact_{}_force", id));
  for (int id : run_ids(run_dir, "abstat", "ids")) add("airbag", id, "pressure", fmt::format("airbag_{}_pressure", id));
  for (int id : run_ids(run_dir, "sbtout", "belt_ids")) add("belt", id, "force", fmt::format("belt_{}_force", id));
  if (c.criteria.empty())
    throw std::invalid_argument(
        fmt::format("run {}: no nodout, rbdout, rcforc, abstat or sbtout channels for the "
                    "default criteria; give --config",
                    run_dir.string()));
  return c;
}

}  // namespace hbm::post
