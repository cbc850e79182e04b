#include "post/recorded.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "post/cfc_filter.hpp"

namespace hbm::post {

namespace {

namespace fs = std::filesystem;

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool parse_double(std::string_view s, double& v) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto pos = line.find(sep, start);
    out.push_back(trim(line.substr(start, pos == std::string_view::npos ? std::string_view::npos : pos - start)));
    if (pos == std::string_view::npos) return out;
    start = pos + 1;
  }
}

std::vector<std::string> read_lines(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::invalid_argument(fmt::format("{}: cannot open", p.string()));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(std::move(l));
  return lines;
}

/// "name [unit]" -> name, unit.
void split_header(const fs::path& p, std::size_t line, std::size_t field, std::string_view h, std::string& name,
                  std::string& unit) {
  const auto open = h.rfind('[');
  if (open == std::string_view::npos || h.back() != ']')
    throw std::invalid_argument(
        fmt::format("{}:{}: field {} '{}': header needs 'name [unit]'", p.string(), line, field, h));
  name = std::string(trim(h.substr(0, open)));
  unit = std::string(trim(h.substr(open + 1, h.size() - open - 2)));
  if (name.empty())
    throw std::invalid_argument(fmt::format("{}:{}: field {} '{}': empty channel name", p.string(), line, field, h));
}

void check_time(const fs::path& p, const std::vector<double>& t, const std::vector<std::size_t>& lines) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw std::invalid_argument(fmt::format("{}:{}: field 1 (time) {} is not after the previous sample's {}",
                                              p.string(), lines[i], t[i], t[i - 1]));
}

}  // namespace

const Channel& RecordedData::channel(std::string_view name) const {
  for (const Channel& c : channels)
    if (c.name == name) return c;
  std::string have;
  for (const Channel& c : channels) have += fmt::format("{}{}", have.empty() ? "" : ", ", c.name);
  throw std::invalid_argument(fmt::format("{}: no channel '{}' (there: {})", path.string(), name, have));
}

RecordedData read_csv(const fs::path& path) {
  const auto lines = read_lines(path);
  RecordedData d{path, {}};
  std::vector<double> scale;
  std::vector<std::size_t> row_lines;
  std::size_t fields = 0;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::string_view l = trim(lines[li]);
    const std::size_t line = li + 1;
    if (l.empty() || l.front() == '#') continue;
    const auto f = split(l, ',');
    if (fields == 0) {  // header row
      fields = f.size();
      if (fields < 2)
        throw std::invalid_argument(
            fmt::format("{}:{}: header needs time and at least one channel", path.string(), line));
      for (std::size_t k = 0; k < fields; ++k) {
        std::string name, unit;
        split_header(path, line, k + 1, f[k], name, unit);
        Unit u;
        try {
          u = parse_unit(unit);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(
              fmt::format("{}:{}: field {} '{}': {}", path.string(), line, k + 1, f[k], e.what()));
        }
        if (k == 0 && u.quantity != Quantity::time)
          throw std::invalid_argument(fmt::format("{}:{}: field 1 '{}': the first column must be time (unit s or ms)",
                                                  path.string(), line, f[0]));
        if (k > 0) d.channels.push_back({name, u.quantity, {}, {}, 0});
        scale.push_back(u.factor);
      }
      continue;
    }
    if (f.size() != fields)
      throw std::invalid_argument(
          fmt::format("{}:{}: {} fields, the header has {}", path.string(), line, f.size(), fields));
    double t = 0;
    for (std::size_t k = 0; k < fields; ++k) {
      double v = 0;
      if (!parse_double(f[k], v))
        throw std::invalid_argument(
            fmt::format("{}:{}: field {} '{}' is not a number", path.string(), line, k + 1, f[k]));
      if (k == 0)
        t = v * scale[0];
      else
        d.channels[k - 1].y.push_back(v * scale[k]);
    }
    for (Channel& c : d.channels)
      if (c.t.size() < c.y.size()) c.t.push_back(t);
    row_lines.push_back(line);
  }
  if (fields == 0) throw std::invalid_argument(fmt::format("{}: no header row", path.string()));
  if (row_lines.size() < 2) throw std::invalid_argument(fmt::format("{}: fewer than 2 samples", path.string()));
  check_time(path, d.channels.front().t, row_lines);
  return d;
}

namespace {

/// "Key :value" lines of an ISO-MME header; values by key, with their line numbers.
struct MmeHeader {
  fs::path path;
  std::map<std::string, std::pair<std::string, std::size_t>, std::less<>> values;
  std::size_t data_start = 0;  ///< first line (0-based) that is not "Key :value"

  const std::pair<std::string, std::size_t>& need(std::string_view key) const {
    const auto it = values.find(key);
    if (it == values.end()) throw std::invalid_argument(fmt::format("{}: no '{}' line", path.string(), key));
    return it->second;
  }
  double number(std::string_view key) const {
    const auto& [v, line] = need(key);
    double x = 0;
    if (!parse_double(v, x))
      throw std::invalid_argument(fmt::format("{}:{}: '{}' value '{}' is not a number", path.string(), line, key, v));
    return x;
  }
  std::string text(std::string_view key, std::string_view fallback = {}) const {
    const auto it = values.find(key);
    return it == values.end() ? std::string(fallback) : it->second.first;
  }
};

MmeHeader parse_mme(const fs::path& p, const std::vector<std::string>& lines, bool stop_at_number) {
  MmeHeader h{p, {}, lines.size()};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view l = trim(lines[i]);
    if (l.empty()) continue;
    double x = 0;
    if (stop_at_number && parse_double(l, x)) {
      h.data_start = i;
      return h;
    }
    const auto colon = l.find(':');
    if (colon == std::string_view::npos)
      throw std::invalid_argument(
          fmt::format("{}:{}: '{}' is neither 'Key :value' nor a number", p.string(), i + 1, l));
    h.values.emplace(std::string(trim(l.substr(0, colon))), std::pair{std::string(trim(l.substr(colon + 1))), i + 1});
  }
  return h;
}

Channel read_mme_channel(const fs::path& p) {
  const auto lines = read_lines(p);
  const MmeHeader h = parse_mme(p, lines, true);
  const double t0 = h.number("Time of first sample");
  const double dt = h.number("Sampling interval");
  const double n_declared = h.number("Number of samples");
  if (!(dt > 0))
    throw std::invalid_argument(
        fmt::format("{}:{}: 'Sampling interval' must be > 0", p.string(), h.need("Sampling interval").second));
  const auto& [unit_text, unit_line] = h.need("Unit");
  Unit u;
  try {
    u = parse_unit(unit_text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}:{}: 'Unit': {}", p.string(), unit_line, e.what()));
  }
  Channel c;
  c.name = h.text("Channel code");
  if (c.name.empty()) c.name = h.text("Name of the channel");
  if (c.name.empty()) throw std::invalid_argument(fmt::format("{}: no 'Channel code' line", p.string()));
  c.quantity = u.quantity;
  if (c.name.size() == 16) {  // last character of the channel code: filter class A-D, 0 = unfiltered
    const char f = c.name.back();
    if (f >= 'A' && f <= 'D') c.cfc = cfc_from_letter(f);
  }
  for (std::size_t i = h.data_start; i < lines.size(); ++i) {
    const std::string_view l = trim(lines[i]);
    if (l.empty()) continue;
    double v = 0;
    if (!parse_double(l, v))
      throw std::invalid_argument(fmt::format("{}:{}: sample '{}' is not a number", p.string(), i + 1, l));
    c.y.push_back(v * u.factor);
  }
  if (static_cast<double>(c.y.size()) != n_declared)
    throw std::invalid_argument(fmt::format("{}:{}: 'Number of samples' is {} but the file has {}", p.string(),
                                            h.need("Number of samples").second, h.need("Number of samples").first,
                                            c.y.size()));
  if (c.y.size() < 2) throw std::invalid_argument(fmt::format("{}: fewer than 2 samples", p.string()));
  c.t.resize(c.y.size());
  for (std::size_t i = 0; i < c.t.size(); ++i) c.t[i] = t0 + static_cast<double>(i) * dt;  // ISO-MME time is in s
  return c;
}

}  // namespace

RecordedData read_iso_mme(const fs::path& path) {
  fs::path dir = path, mme;
  if (fs::is_directory(path)) {
    for (const auto& e : fs::directory_iterator(path))
      if (e.path().extension() == ".mme" || e.path().extension() == ".MME") mme = e.path();
    if (mme.empty()) throw std::invalid_argument(fmt::format("{}: ISO-MME folder without a .mme file", path.string()));
  } else {
    mme = path;
    dir = path.parent_path();
  }
  parse_mme(mme, read_lines(mme), false);  // the test header: checked for form only
  const fs::path chn = dir / "Channel" / fmt::format("{}.chn", mme.stem().string());
  if (!fs::exists(chn)) throw std::invalid_argument(fmt::format("{}: missing (ISO-MME channel list)", chn.string()));
  const MmeHeader list = parse_mme(chn, read_lines(chn), false);
  const double n = list.number("Number of channels");
  if (!(n >= 1) || n != static_cast<double>(static_cast<long>(n)))
    throw std::invalid_argument(fmt::format("{}:{}: 'Number of channels' must be a positive integer", chn.string(),
                                            list.need("Number of channels").second));
  RecordedData d{path, {}};
  for (long i = 1; i <= static_cast<long>(n); ++i) {
    const fs::path f = dir / "Channel" / fmt::format("{}.{:03d}", mme.stem().string(), i);
    if (!fs::exists(f))
      throw std::invalid_argument(
          fmt::format("{}: channel {} of {} is missing ({})", chn.string(), i, static_cast<long>(n), f.string()));
    d.channels.push_back(read_mme_channel(f));
  }
  return d;
}

RecordedData read_recorded(const fs::path& path) {
  if (!fs::exists(path)) throw std::invalid_argument(fmt::format("{}: no such file or folder", path.string()));
  if (fs::is_directory(path) || path.extension() == ".mme" || path.extension() == ".MME") return read_iso_mme(path);
  return read_csv(path);
}

}  // namespace hbm::post
