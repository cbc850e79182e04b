#include "post/channels.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "post/cfc_filter.hpp"
#include "post/h5_util.hpp"
#include "solver/sym_eigen.hpp"
#include "post/injury_criteria.hpp"

namespace hbm::post {

namespace {

namespace fs = std::filesystem;

/// history.h5 opened read-only; datasets read whole as doubles or ints.
class HistoryFile {
 public:
  explicit HistoryFile(const fs::path& run_dir) : path_(run_dir / "history.h5"), run_(run_dir.string()) {
    if (!fs::exists(path_)) throw std::invalid_argument(fmt::format("run {}: no history.h5", run_));
    h5::ErrorSilencer quiet;
    file_ = h5::Hid(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file_.valid()) throw std::invalid_argument(fmt::format("run {}: cannot open {}", run_, path_.string()));
  }
  const std::string& run() const { return run_; }
  bool has(const std::string& name) const {
    h5::ErrorSilencer quiet;
    std::size_t pos = 0;
    while (true) {  // every link on the way must exist (H5Lexists does not check parents)
      pos = name.find('/', pos + 1);
      const std::string part = name.substr(0, pos);
      if (H5Lexists(file_.get(), part.c_str(), H5P_DEFAULT) <= 0) return false;
      if (pos == std::string::npos) return true;
    }
  }
  /// The dataset's values and its shape.
  template <class T>
  std::vector<T> read(const std::string& name, std::vector<hsize_t>* dims = nullptr) const {
    if (!has(name)) throw std::invalid_argument(fmt::format("run {}: history.h5 has no /{}", run_, name));
    h5::ErrorSilencer quiet;
    h5::Hid d(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    h5::Hid s(H5Dget_space(d.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(s.get());
    std::vector<hsize_t> shape(static_cast<std::size_t>(std::max(rank, 0)));
    H5Sget_simple_extent_dims(s.get(), shape.data(), nullptr);
    std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s.get())));
    if (!v.empty())
      h5::check_status(H5Dread(d.get(), std::is_same_v<T, int> ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                               H5P_DEFAULT, v.data()),
                       fmt::format("reading /{}", name), path_);
    if (dims) *dims = shape;
    return v;
  }

 private:
  fs::path path_;
  std::string run_;
  h5::Hid file_;
};

std::string id_list(const std::vector<int>& ids) {
  std::string s;
  for (std::size_t i = 0; i < ids.size() && i < 20; ++i) s += fmt::format("{}{}", i ? ", " : "", ids[i]);
  if (ids.size() > 20) s += ", ...";
  return s.empty() ? "none" : s;
}

/// What a source reads: group, id dataset, and per quantity the dataset and physical quantity.
struct SourceTable {
  std::string_view source, group, ids, why;
  struct Entry {
    std::string_view quantity, dataset;
    Quantity q;
    bool vector;
  };
  std::vector<Entry> entries;
};

const std::vector<SourceTable>& sources() {
  using Q = Quantity;
  static const std::vector<SourceTable> kSources{
      {"node",
       "nodout",
       "ids",
       "*DATABASE_HISTORY_NODE",
       {{"acceleration", "acceleration", Q::acceleration, true},
        {"velocity", "velocity", Q::velocity, true},
        {"displacement", "displacement", Q::length, true},
        {"coordinates", "coordinates", Q::length, true}}},
      {"rigid_body",
       "rbdout",
       "ids",
       "*DATABASE_RBDOUT",
       {{"acceleration", "acceleration", Q::acceleration, true},
        {"velocity", "velocity", Q::velocity, true},
        {"position", "position", Q::length, true},
        {"angular_velocity", "angular_velocity", Q::angular_velocity, true}}},
      {"contact", "rcforc", "ids", "contact interfaces", {{"force", "", Q::force, true}}},
      {"joint",
       "jntforc",
       "ids",
       "*DATABASE_JNTFORC",
       {{"force", "force", Q::force, true}, {"moment", "moment", Q::moment, true}}},
      {"section",
       "secforc",
       "ids",
       "*DATABASE_CROSS_SECTION_PLANE / _SET",
       {{"force", "force", Q::force, true}, {"moment", "moment", Q::moment, true}}},
      {"belt",
       "sbtout",
       "belt_ids",
       "seat belt elements",
       {{"force", "belt_force", Q::force, false}, {"length", "belt_length", Q::length, false}}},
      {"retractor",
       "sbtout",
       "retractor_ids",
       "seat belt retractors",
       {{"pullout", "retractor_pullout", Q::length, false}, {"force", "retractor_force", Q::force, false}}},
      {"slipring", "sbtout", "slipring_ids", "seat belt sliprings", {{"slip", "slipring_slip", Q::length, false}}},
      {"airbag",
       "abstat",
       "ids",
       "control-volume airbags",
       {{"pressure", "pressure", Q::pressure, false},
        {"volume", "volume", Q::volume, false},
        {"temperature", "temperature", Q::temperature, false},
        {"gas_mass", "gas_mass", Q::mass, false},
        {"inflow", "inflow", Q::mass_flow, false},
        {"outflow", "outflow", Q::mass_flow, false}}},
  };
  return kSources;
}

template <class T>
std::string names_of(const std::vector<T>& v) {
  std::string s;
  for (const auto& e : v) s += fmt::format("{}{}", s.empty() ? "" : ", ", e);
  return s;
}

std::size_t index_of(const HistoryFile& h, const std::string& group, const std::string& ids_name, int id,
                     std::string_view what) {
  const std::string name = fmt::format("{}/{}", group, ids_name);
  if (!h.has(name))
    throw std::invalid_argument(fmt::format("run {}: {} {} is not in /{} (the run has none)", h.run(), what, id, name));
  const auto ids = h.read<int>(name);
  const auto it = std::find(ids.begin(), ids.end(), id);
  if (it == ids.end())
    throw std::invalid_argument(
        fmt::format("run {}: {} {} is not in /{}/{} (there: {})", h.run(), what, id, group, ids_name, id_list(ids)));
  return static_cast<std::size_t>(it - ids.begin());
}

/// Column `col` of a (T, n, 3) or (T, n) dataset: k = component (0..2) or -1 for (T, n).
std::vector<double> column(const std::vector<double>& data, const std::vector<hsize_t>& dims, std::size_t col, int k,
                           std::size_t rows) {
  const std::size_t n = dims.size() > 1 ? static_cast<std::size_t>(dims[1]) : 1;
  const std::size_t w = k < 0 ? 1 : 3;
  std::vector<double> v(rows);
  for (std::size_t i = 0; i < rows; ++i) v[i] = data[(i * n + col) * w + static_cast<std::size_t>(std::max(k, 0))];
  return v;
}

}  // namespace

std::array<double, 3> principal_values(const double* s) {
  return sym_eigenvalues(Sym6{s[0], s[1], s[2], s[3], s[4], s[5]});  // solver/sym_eigen.hpp: the one implementation
}

namespace {

/// /elout/beam: a resultant (T, E, 6) or a section-point value (T, E, P) reduced over the points.
std::vector<RawSignal> read_elout_beam_signals(HistoryFile& h, const RunChannelSpec& spec, const std::vector<int>& ids,
                                               const RunUnits& units) {
  if (!h.has("elout/beam"))
    throw std::invalid_argument(
        fmt::format("run {}: history.h5 has no /elout/beam (the deck has no *DATABASE_HISTORY_BEAM beams)", h.run()));
  static constexpr std::string_view kResultants[] = {"axial_force", "shear_force_s", "shear_force_t",
                                                     "moment_s",    "moment_t",      "torque"};
  const std::string quantity = spec.quantity.empty() ? std::string("axial_force") : spec.quantity;
  const auto res = std::find(std::begin(kResultants), std::end(kResultants), quantity);
  const bool resultant = res != std::end(kResultants);
  if (!resultant && quantity != "axial_stress" && quantity != "plastic_strain")
    throw std::invalid_argument(fmt::format("channel.quantity: elout beam has no '{}' (known: axial_force, "
                                            "shear_force_s, shear_force_t, moment_s, moment_t, torque, "
                                            "axial_stress, plastic_strain)",
                                            quantity));
  if (!spec.component.empty())
    throw std::invalid_argument(fmt::format("channel.component: elout beam {} is a scalar", quantity));
  const std::string point = spec.point.empty() ? std::string("max") : spec.point;
  int index = -1;  // -1 max, -2 min
  if (point == "min") {
    index = -2;
  } else if (point != "max") {
    char* end = nullptr;
    const long v = std::strtol(point.c_str(), &end, 10);
    if (*end != '\0' || v < 0)
      throw std::invalid_argument(fmt::format("channel.point: '{}' (max, min or a section point index from 0)", point));
    index = static_cast<int>(v);
  }
  if (resultant && point != "max")
    throw std::invalid_argument(fmt::format("channel.point: elout beam {} is a resultant (no points)", quantity));
  const auto all_ids = h.read<int>("elout/beam/ids");
  const auto points = h.read<int>("elout/beam/points");
  std::vector<hsize_t> dims;
  const auto data = h.read<double>(fmt::format("elout/beam/{}", resultant ? "resultants" : quantity), &dims);
  auto t = h.read<double>("elout/beam/time");
  const std::size_t rows = std::min(t.size(), dims.empty() ? std::size_t{0} : static_cast<std::size_t>(dims[0]));
  t.resize(rows);
  for (double& x : t) x *= units.factor(Quantity::time);
  const std::size_t E = all_ids.size(), W = dims.size() > 2 ? static_cast<std::size_t>(dims[2]) : 1;
  const Quantity q = quantity == "axial_force" || quantity.starts_with("shear") ? Quantity::force
                     : resultant                                                ? Quantity::moment
                     : quantity == "axial_stress"                               ? Quantity::pressure
                                                                                : Quantity::dimensionless;
  const double f = units.factor(q);
  std::vector<RawSignal> out;
  for (int id : ids) {
    const auto it = std::find(all_ids.begin(), all_ids.end(), id);
    if (it == all_ids.end())
      throw std::invalid_argument(fmt::format("run {}: beam element {} is not in /elout/beam/ids (there: {})", h.run(),
                                              id, id_list(all_ids)));
    const std::size_t e = static_cast<std::size_t>(it - all_ids.begin());
    const std::size_t np = static_cast<std::size_t>(points[e]);
    if (!resultant && np == 0)
      throw std::invalid_argument(fmt::format(
          "channel.quantity: beam element {} has no section points (resultant beam or truss): no {}", id, quantity));
    if (index >= 0 && static_cast<std::size_t>(index) >= np)
      throw std::invalid_argument(
          fmt::format("channel.point: beam element {} has {} section points (0 to {})", id, np, np - 1));
    RawSignal r;
    r.name = resultant ? fmt::format("beam {} {}", id, quantity) : fmt::format("beam {} {} point {}", id, quantity, point);
    r.quantity = q;
    r.t = t;
    std::vector<double> y(rows);
    for (std::size_t i = 0; i < rows; ++i) {
      if (resultant) {
        y[i] = data[(i * E + e) * 6 + static_cast<std::size_t>(res - std::begin(kResultants))] * f;
        continue;
      }
      double best = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t p = 0; p < np; ++p) {
        if (index >= 0 && p != static_cast<std::size_t>(index)) continue;
        const double x = data[(i * E + e) * W + p];
        if (std::isnan(best) || (index == -2 ? x < best : x > best)) best = x;
      }
      y[i] = best * f;
    }
    r.components.push_back(std::move(y));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

std::vector<RawSignal> read_elout_signals(const fs::path& run_dir, const RunChannelSpec& spec,
                                          const std::vector<int>& ids, const RunUnits& units) {
  HistoryFile h(run_dir);
  if (spec.kind == "beam") return read_elout_beam_signals(h, spec, ids, units);
  if (spec.kind != "solid" && spec.kind != "shell")
    throw std::invalid_argument(fmt::format("channel.kind: '{}' (solid, shell or beam)", spec.kind));
  const std::string group = fmt::format("elout/{}", spec.kind);
  if (!h.has(group))
    throw std::invalid_argument(fmt::format("run {}: history.h5 has no /{} (the deck has no *DATABASE_HISTORY_{})",
                                            h.run(), group, spec.kind == "solid" ? "SOLID" : "SHELL"));
  const std::string quantity = spec.quantity.empty() ? std::string("stress") : spec.quantity;
  if (quantity != "stress" && quantity != "strain" && quantity != "plastic_strain")
    throw std::invalid_argument(
        fmt::format("channel.quantity: elout has no '{}' (known: stress, strain, plastic_strain)", quantity));
  const bool scalar = quantity == "plastic_strain";
  const std::string comp = !spec.component.empty() ? spec.component
                           : scalar                ? std::string()
                           : quantity == "stress"  ? std::string("von_mises")
                                                   : std::string("max_principal");
  static constexpr std::string_view kComponents[] = {"xx", "yy", "zz", "xy", "yz", "zx"};
  int k = -1;  // Voigt component, or -1 max principal, -2 min principal, -3 von Mises
  if (scalar) {
    if (!comp.empty()) throw std::invalid_argument("channel.component: elout plastic_strain is a scalar");
  } else if (comp == "max_principal") {
    k = -1;
  } else if (comp == "min_principal") {
    k = -2;
  } else if (comp == "von_mises" && quantity == "stress") {
    k = -3;
  } else {
    const auto it = std::find(std::begin(kComponents), std::end(kComponents), comp);
    if (it == std::end(kComponents))
      throw std::invalid_argument(fmt::format("channel.component: '{}' (xx, yy, zz, xy, yz, zx, max_principal, "
                                              "min_principal{})",
                                              comp, quantity == "stress" ? ", von_mises" : ""));
    k = static_cast<int>(it - std::begin(kComponents));
  }
  const std::string point = spec.point.empty() ? std::string("max") : spec.point;
  int index = -1;  // -1 max, -2 min
  const bool surfaces = quantity == "strain" && spec.kind == "shell";  // shell strain: inner, mid, outer surface
  static constexpr std::string_view kSurfaces[] = {"inner", "mid", "outer"};
  const auto surface = std::find(std::begin(kSurfaces), std::end(kSurfaces), point);
  if (point == "min") {
    index = -2;
  } else if (surface != std::end(kSurfaces)) {
    if (!surfaces)
      throw std::invalid_argument(fmt::format("channel.point: '{}' names a shell strain surface; {} {} has points "
                                              "(max, min or a point index from 0)",
                                              point, spec.kind, quantity));
    index = static_cast<int>(surface - std::begin(kSurfaces));
  } else if (point != "max") {
    char* end = nullptr;
    const long v = std::strtol(point.c_str(), &end, 10);
    if (point.empty() || *end != '\0' || v < 0)
      throw std::invalid_argument(fmt::format("channel.point: '{}' (max, min or a point index from 0)", point));
    index = static_cast<int>(v);
  }
  const auto all_ids = h.read<int>(fmt::format("{}/ids", group));
  const auto points = h.read<int>(fmt::format("{}/points", group));
  std::vector<hsize_t> dims;
  const auto data = h.read<double>(fmt::format("{}/{}", group, quantity), &dims);
  auto t = h.read<double>(fmt::format("{}/time", group));
  const std::size_t rows = std::min(t.size(), dims.empty() ? std::size_t{0} : static_cast<std::size_t>(dims[0]));
  t.resize(rows);
  const double tf = units.factor(Quantity::time);
  for (double& x : t) x *= tf;
  const std::size_t E = all_ids.size();
  // Shell strain is per element and surface (inner, mid, outer): (T, E, 3, 6); the rest (T, E, P[, 6]).
  const bool per_element = surfaces;
  const std::size_t P = dims.size() < 3 ? 1 : static_cast<std::size_t>(dims[2]);
  if (per_element && dims.size() != 4)
    throw std::invalid_argument(fmt::format("run {}: /{}/strain has no surfaces (a history.h5 older than the inner, "
                                            "mid and outer shell strains): rerun",
                                            h.run(), group));
  const std::size_t w = scalar ? 1 : 6;
  const Quantity q = quantity == "stress" ? Quantity::pressure : Quantity::dimensionless;
  const double f = units.factor(q);
  std::vector<RawSignal> out;
  for (int id : ids) {
    const auto it = std::find(all_ids.begin(), all_ids.end(), id);
    if (it == all_ids.end())
      throw std::invalid_argument(fmt::format("run {}: {} element {} is not in /{}/ids (there: {})", h.run(),
                                              spec.kind, id, group, id_list(all_ids)));
    const std::size_t e = static_cast<std::size_t>(it - all_ids.begin());
    const std::size_t np = per_element ? P : static_cast<std::size_t>(points[e]);
    if (index >= 0 && per_element && index > 2)
      throw std::invalid_argument(fmt::format(
          "channel.point: shell strain has the surfaces inner, mid, outer (0 to 2); point {} does not exist", index));
    if (index >= 0 && !per_element && static_cast<std::size_t>(index) >= np)
      throw std::invalid_argument(
          fmt::format("channel.point: {} element {} has {} points (0 to {})", spec.kind, id, np, np - 1));
    RawSignal r;
    r.name = fmt::format("{} {} {}{}{} point {}", spec.kind, id, quantity, comp.empty() ? "" : " ", comp, point);
    r.quantity = q;
    r.t = t;
    std::vector<double> y(rows);
    for (std::size_t i = 0; i < rows; ++i) {
      double best = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t p = 0; p < np; ++p) {
        if (index >= 0 && p != static_cast<std::size_t>(index)) continue;
        const double* v = &data[((i * E + e) * P + p) * w];
        double x = 0;
        if (scalar) {
          x = v[0];
        } else if (k >= 0) {
          x = v[k];
        } else if (k == -3) {
          const double a = v[0] - v[1], b = v[1] - v[2], c = v[2] - v[0];
          x = std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (v[3] * v[3] + v[4] * v[4] + v[5] * v[5]));
        } else {
          const auto ev = principal_values(v);
          x = k == -1 ? ev[2] : ev[0];
        }
        if (std::isnan(best) || (index == -2 ? x < best : x > best)) best = x;
      }
      y[i] = best * f;
    }
    r.components.push_back(std::move(y));
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<int> run_ids(const fs::path& run_dir, const std::string& group, const std::string& ids) {
  HistoryFile h(run_dir);
  const std::string name = fmt::format("{}/{}", group, ids);
  return h.has(name) ? h.read<int>(name) : std::vector<int>{};
}

RawSignal read_run_signal(const fs::path& run_dir, const RunChannelSpec& spec, const RunUnits& units) {
  if (spec.source == "elout") {
    if (spec.ids.size() != 1) throw std::invalid_argument("channel: source elout takes 1 id");
    return read_elout_signals(run_dir, spec, spec.ids, units).front();
  }
  HistoryFile h(run_dir);
  const std::string_view src = spec.source == "node_pair" ? std::string_view("node") : std::string_view(spec.source);
  const auto& table = sources();
  const auto st = std::find_if(table.begin(), table.end(), [&](const SourceTable& s) { return s.source == src; });
  if (st == table.end()) {
    std::vector<std::string_view> known{"node_pair", "elout"};
    for (const auto& s : table) known.push_back(s.source);
    throw std::invalid_argument(fmt::format("channel.source: unknown '{}' (known: {})", spec.source, names_of(known)));
  }
  const std::string group(st->group);
  if (!h.has(group))
    throw std::invalid_argument(
        fmt::format("run {}: history.h5 has no /{} (the deck has no {})", h.run(), group, st->why));
  const std::size_t need = spec.source == "node_pair" ? 2 : 1;
  if (spec.ids.size() != need)
    throw std::invalid_argument(
        fmt::format("channel: source {} takes {} id{}", spec.source, need, need > 1 ? "s" : ""));

  RawSignal r;
  const double tf = units.factor(Quantity::time);
  r.t = h.read<double>(fmt::format("{}/time", group));
  for (double& x : r.t) x *= tf;
  // A run killed during a flush may leave a group's datasets with different row counts
  // (docs/hdf5-schema.md, "When a run is killed"): the shortest is used.
  std::size_t rows = r.t.size();
  auto common_rows = [&](const std::vector<hsize_t>& dims) {
    rows = std::min(rows, dims.empty() ? std::size_t{0} : static_cast<std::size_t>(dims[0]));
    r.t.resize(rows);
  };

  if (spec.source == "node_pair") {  // distance change |a(0) - b(0)| - |a(t) - b(t)| (compression > 0)
    std::vector<hsize_t> dims;
    const auto x = h.read<double>("nodout/coordinates", &dims);
    common_rows(dims);
    std::vector<Vec3> a(rows), b(rows);
    const std::size_t ia = index_of(h, group, "ids", spec.ids[0], "node");
    const std::size_t ib = index_of(h, group, "ids", spec.ids[1], "node");
    for (int k = 0; k < 3; ++k) {
      const auto ca = column(x, dims, ia, k, rows), cb = column(x, dims, ib, k, rows);
      for (std::size_t i = 0; i < rows; ++i) a[i][k] = ca[i], b[i][k] = cb[i];
    }
    if (!spec.quantity.empty() && spec.quantity != "distance_change")
      throw std::invalid_argument(
          fmt::format("channel.quantity: node_pair reads 'distance_change', not '{}'", spec.quantity));
    r.name = fmt::format("node pair {}-{} distance change", spec.ids[0], spec.ids[1]);
    r.quantity = Quantity::length;
    r.components.push_back(deflection_distance(a, b));
    for (double& v : r.components[0]) v *= units.factor(Quantity::length);
    return r;
  }

  const std::string quantity = spec.quantity.empty() ? std::string(st->entries.front().quantity) : spec.quantity;
  const auto e = std::find_if(st->entries.begin(), st->entries.end(),
                              [&](const SourceTable::Entry& x) { return x.quantity == quantity; });
  if (e == st->entries.end()) {
    std::vector<std::string_view> known;
    for (const auto& x : st->entries) known.push_back(x.quantity);
    throw std::invalid_argument(
        fmt::format("channel.quantity: {} has no '{}' (known: {})", spec.source, quantity, names_of(known)));
  }
  std::string dataset(e->dataset);
  if (spec.source == "contact") {
    if (spec.side != "slave" && spec.side != "master")
      throw std::invalid_argument(fmt::format("channel.side: '{}' (slave or master)", spec.side));
    dataset = fmt::format("{}_force", spec.side);
  }
  const std::size_t col = index_of(h, group, std::string(st->ids), spec.ids[0], spec.source);
  std::vector<hsize_t> dims;
  const auto data = h.read<double>(fmt::format("{}/{}", group, dataset), &dims);
  common_rows(dims);
  r.quantity = e->q;
  const double f = units.factor(e->q);
  if (!e->vector) {
    if (!spec.component.empty())
      throw std::invalid_argument(fmt::format("channel.component: {} {} is a scalar", spec.source, quantity));
    r.components.push_back(column(data, dims, col, -1, rows));
    r.name = fmt::format("{} {} {}", spec.source, spec.ids[0], quantity);
  } else {
    const std::string comp = spec.component.empty() ? "resultant" : spec.component;
    r.name = fmt::format("{} {} {} {}", spec.source, spec.ids[0], quantity, comp);
    if (comp == "resultant") {
      r.resultant = true;
      for (int k = 0; k < 3; ++k) r.components.push_back(column(data, dims, col, k, rows));
    } else if (comp == "x" || comp == "y" || comp == "z") {
      r.components.push_back(column(data, dims, col, comp[0] - 'x', rows));
    } else {
      throw std::invalid_argument(fmt::format("channel.component: '{}' (x, y, z or resultant)", comp));
    }
  }
  for (auto& c : r.components)
    for (double& v : c) v *= f;
  return r;
}

RawSignal read_run_rotation(const fs::path& run_dir, int id, const RunUnits& units) {
  HistoryFile h(run_dir);
  if (!h.has("rbdout"))
    throw std::invalid_argument(
        fmt::format("run {}: history.h5 has no /rbdout (the deck has no *DATABASE_RBDOUT)", h.run()));
  const std::size_t col = index_of(h, "rbdout", "ids", id, "rigid_body");
  RawSignal r;
  r.name = fmt::format("rigid_body {} rotation", id);
  r.t = h.read<double>("rbdout/time");
  for (double& x : r.t) x *= units.factor(Quantity::time);
  std::vector<hsize_t> dims;
  const auto q = h.read<double>("rbdout/rotation", &dims);
  const std::size_t rows = std::min(r.t.size(), dims.empty() ? std::size_t{0} : static_cast<std::size_t>(dims[0]));
  const std::size_t n = dims.size() > 1 ? static_cast<std::size_t>(dims[1]) : 1;
  r.t.resize(rows);
  r.components.assign(9, std::vector<double>(rows));
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t k = 0; k < 9; ++k) r.components[k][i] = q[(i * n + col) * 9 + k];
  return r;
}

namespace {

/// Uniform within 0.1 % of the mean step (cfc_filter's own test)?
bool is_uniform(const std::vector<double>& t) {
  if (t.size() < 3) return true;
  const double mean = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::abs(t[i] - t[i - 1] - mean) > 1e-3 * mean) return false;
  return true;
}

/// Step for resampling an uneven axis: the median step (an hbm history is written at the first
/// cycle past each multiple of the output interval DT, so steps are DT ± one cycle, and the last
/// row at the end time may be closer), rounded to two significant digits when that moves it by
/// less than 2 %: DT is usually a round number (0.05 ms), and a grid on it keeps the HIC windows
/// (15 ms, 36 ms) whole numbers of steps.
double resampling_step(const std::vector<double>& t) {
  std::vector<double> steps(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) steps[i - 1] = t[i] - t[i - 1];
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  const double median = steps[steps.size() / 2];
  const double p = std::pow(10.0, std::floor(std::log10(median)) - 1);
  const double round = std::round(median / p) * p;
  return std::abs(round - median) < 0.02 * median ? round : median;
}

}  // namespace

Channel finish_signal(const RawSignal& raw, int cfc) {
  Channel c;
  c.name = raw.name;
  c.quantity = raw.quantity;
  c.cfc = cfc;
  require_time_axis(raw.t, raw.name);
  std::vector<std::vector<double>> comps = raw.components;
  std::vector<double> t = raw.t;
  if (!is_uniform(t)) {  // solver histories are written at the first cycle past each output time
    const double dt = resampling_step(t);
    std::vector<double> nt;
    for (auto& y : comps) {
      UniformSeries u = resample_uniform(raw.t, y, dt);
      y = std::move(u.y);
      nt = std::move(u.t);
    }
    t = std::move(nt);
  }
  if (cfc != 0)
    for (auto& y : comps) y = cfc_filter(t, y, cfc);
  c.t = std::move(t);
  c.y = raw.resultant ? resultant(comps[0], comps[1], comps[2]) : std::move(comps[0]);
  return c;
}

Channel filter_channel(const Channel& in, int cfc) {
  RawSignal r{in.name, in.quantity, in.t, {in.y}, false};
  Channel c = finish_signal(r, cfc);
  if (cfc == 0) c.cfc = in.cfc;
  return c;
}

}  // namespace hbm::post
