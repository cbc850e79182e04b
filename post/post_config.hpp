#pragma once
// The configuration of hbm post (docs/user-guide.md, "hbm post"): deck units, and a list
// of criteria, each with its channel(s), filter class, optional IRV, test curve and corridor.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "post/channels.hpp"
#include "post/injury_criteria.hpp"
#include "post/units.hpp"

namespace hbm::post {

/// A channel of a criterion: from the run (RunChannelSpec) or from recorded data (file + name).
struct ChannelRef {
  RunChannelSpec run;
  std::filesystem::path file;  ///< set for source "file" (resolved against the config's folder)
  std::string name;            ///< channel name in that file
  bool from_file() const { return !file.empty(); }
};

/// A curve in recorded data.
struct CurveRef {
  std::filesystem::path file;
  std::string channel;
};

/// A group of elements (a rib) of the rib_strain criterion.
struct ElementGroup {
  std::string name;
  std::vector<int> ids;
};

struct CriterionConfig {
  std::string key;        ///< where it is in the config, for messages: "criteria[2]"
  std::string name;       ///< label (default: the criterion)
  std::string criterion;  ///< peak, max, min, hic15, hic36, clip3ms, clip3ms_single, deflection, vc, nij, bric,
                          ///< head_excursion, rib_strain
  std::map<std::string, ChannelRef> channels;  ///< "signal" for one-channel criteria; nij fx fz my; bric wx wy wz;
                                               ///< head_excursion head (and reference)
  int cfc = 0;                                 ///< 0 = no filter
  std::string unit;                            ///< report unit (default by quantity)
  std::optional<double> irv;                   ///< in the report unit
  std::string irv_table, irv_key;              ///< or from a named table (SI)
  std::optional<CurveRef> test;
  std::optional<CurveRef> corridor_lower, corridor_upper;
  std::optional<std::pair<double, double>> rating_window;  ///< s
  // criterion parameters
  std::string dummy;                      ///< vc: dummy code (H3 ...); nij: intercepts name
  std::optional<double> vc_scale, vc_dc;  ///< vc constants (DC in m) instead of a dummy
  double condyle_offset = 0;              ///< nij (m)
  double duration = 0.003;                ///< clip (s)
  ExcursionFrame frame;                   ///< head_excursion: vehicle axes (global at t = 0)
  bool frame_from_reference = false;      ///< head_excursion: the axes turn with the reference rigid body
  std::string component = "forward";      ///< head_excursion: forward, lateral, vertical or resultant
  /// rib_strain: the element quantity (source elout: kind, quantity, component, point) and the ribs.
  RunChannelSpec elements;
  std::vector<ElementGroup> ribs;
};

struct PostConfig {
  std::filesystem::path path;  ///< the config file (empty: defaults)
  RunUnits units;
  std::vector<CriterionConfig> criteria;
};

/// The known criterion names.
const std::vector<std::string>& known_criteria();

/// Reads and checks a config file. Unknown keys, unknown criteria and wrong types
/// throw std::invalid_argument naming the file and the key (criteria[2].criterion).
PostConfig read_post_config(const std::filesystem::path& path);
/// Same from JSON text (base: folder that relative file paths are resolved against).
PostConfig parse_post_config(const std::string& text, const std::filesystem::path& path);

/// Without a config: the criteria of the run's named points (post/named_points.hpp), then the
/// peak resultant acceleration of every other /nodout node and every /rbdout body, the peak
/// resultant force of every /rcforc interface, the peak pressure of every /abstat bag and the
/// force of every /sbtout belt element of the run, unfiltered.
PostConfig default_post_config(const std::filesystem::path& run_dir);

}  // namespace hbm::post
