#include "post/named_points.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cctype>

#include "post/cfc_filter.hpp"
#include "post/h5_util.hpp"

namespace hbm::post {

namespace fs = std::filesystem;

std::string point_name(const std::string& heading) {
  std::size_t b = 0;
  while (b < heading.size() && std::isspace(static_cast<unsigned char>(heading[b]))) ++b;
  std::string n;
  for (std::size_t i = b;
       i < heading.size() && heading[i] != ',' && !std::isspace(static_cast<unsigned char>(heading[i])); ++i)
    n += static_cast<char>(std::toupper(static_cast<unsigned char>(heading[i])));
  return n;
}

std::vector<std::string> run_node_names(const fs::path& run_dir) {
  const std::vector<int> ids = run_ids(run_dir, "nodout", "ids");  // also: history.h5 exists
  std::vector<std::string> names(ids.size());
  h5::ErrorSilencer quiet;
  const fs::path p = run_dir / "history.h5";
  h5::Hid f(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.valid() || ids.empty() || H5Aexists_by_name(f.get(), "nodout", "names", H5P_DEFAULT) <= 0) return names;
  h5::Hid a(H5Aopen_by_name(f.get(), "nodout", "names", H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  h5::Hid space(H5Aget_space(a.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n != static_cast<hssize_t>(ids.size()))
    throw std::invalid_argument(
        fmt::format("run {}: /nodout@names has {} entries for {} nodes", run_dir.string(), n, ids.size()));
  h5::Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  std::vector<char*> raw(ids.size(), nullptr);
  h5::check_status(H5Aread(a.get(), type.get(), raw.data()), "reading /nodout@names", p);
  for (std::size_t i = 0; i < raw.size(); ++i) names[i] = raw[i] ? raw[i] : "";
  H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, raw.data());
  return names;
}

std::map<std::string, int> run_named_nodes(const fs::path& run_dir) {
  const std::vector<int> ids = run_ids(run_dir, "nodout", "ids");
  const std::vector<std::string> names = run_node_names(run_dir);
  std::map<std::string, int> m;
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (const std::string n = point_name(names[i]); !n.empty()) m.emplace(n, ids[i]);  // first of a name wins
  return m;
}

std::vector<int> add_named_point_criteria(const fs::path& run_dir, PostConfig& c) {
  const auto named = run_named_nodes(run_dir);
  if (named.empty()) return {};
  // The filter classes need 10 x CFC samples per second (cfc_filter.hpp): a class the /nodout
  // step does not allow is left out (no filter), and the criterion's name says "unfiltered".
  const Channel probe = finish_signal(
      read_run_signal(run_dir, {"node", {named.begin()->second}, "coordinates", "x", "slave"}, c.units), 0);
  const double rate = probe.t.size() > 1 ? (probe.t.size() - 1) / (probe.t.back() - probe.t.front()) : 0.0;
  auto cfc_or_none = [&](int cfc) { return cfc != 0 && rate >= cfc_min_sample_rate(cfc) * (1 - 1e-9) ? cfc : 0; };
  std::vector<int> used;
  auto node = [](int id, const char* quantity) { return RunChannelSpec{"node", {id}, quantity, "", "slave"}; };
  auto add = [&](std::string name, const std::string& criterion, int cfc, std::map<std::string, ChannelRef> channels) {
    CriterionConfig k;
    const int f = cfc_or_none(cfc);
    if (cfc != 0 && f == 0) name += "_unfiltered";
    k.key = fmt::format("default {}", name);
    k.name = std::move(name);
    k.criterion = criterion;
    k.cfc = f;
    k.channels = std::move(channels);
    c.criteria.push_back(std::move(k));
  };
  auto one = [&](const RunChannelSpec& s) {
    return std::map<std::string, ChannelRef>{{"signal", ChannelRef{s, {}, {}}}};
  };
  auto has = [&](const char* n) { return named.count(n) > 0; };
  if (has("HEAD_CG")) {
    const int h = named.at("HEAD_CG");
    used.push_back(h);
    add("head_accel", "peak", 1000, one(node(h, "acceleration")));
    add("head_hic15", "hic15", 1000, one(node(h, "acceleration")));
    add("head_hic36", "hic36", 1000, one(node(h, "acceleration")));
    add("head_clip3ms", "clip3ms", 1000, one(node(h, "acceleration")));
  }
  for (const char* p : {"HEAD_CG", "T1"})
    if (has(p) && has("H_POINT")) {
      std::map<std::string, ChannelRef> ch{{"head", ChannelRef{node(named.at(p), ""), {}, {}}},
                                           {"reference", ChannelRef{node(named.at("H_POINT"), ""), {}, {}}}};
      add(std::string(p) == "T1" ? "t1_excursion" : "head_excursion", "head_excursion", 0, std::move(ch));
    }
  for (const char* p : {"T1", "T8", "T12"})
    if (has(p)) {
      used.push_back(named.at(p));
      std::string n = fmt::format("{}_accel", p);
      std::transform(n.begin(), n.end(), n.begin(), [](unsigned char ch) { return std::tolower(ch); });
      add(n, "peak", 180, one(node(named.at(p), "acceleration")));
    }
  for (const auto& [name, id] : named) {
    if (name.rfind("STERNUM_", 0) != 0) continue;
    const std::string x = name.substr(8);
    const auto spine = named.find(fmt::format("SPINE_{}", x));
    if (x.empty() || spine == named.end()) continue;
    std::string n = fmt::format("chest_deflection_{}", x);
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char ch) { return std::tolower(ch); });
    add(n, "deflection", 180, one(RunChannelSpec{"node_pair", {id, spine->second}, "", "", "slave"}));
  }
  return used;
}

}  // namespace hbm::post
