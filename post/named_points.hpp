#pragma once
// Named reference points of a run (the naming contract of docs/user-guide.md, "Named reference
// points"): the first word of a *DATABASE_HISTORY_NODE_ID heading, in upper case, names the
// tracked node (history.h5: the string-list attribute /nodout@names). hbm post without --config
// builds its criteria from the names it knows: HEAD_CG, NASION, FOREHEAD, TRAGION_L, TRAGION_R,
// T1, T8, T12, STERNUM_<X> with SPINE_<X> (chest deflection pairs) and H_POINT.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "post/post_config.hpp"

namespace hbm::post {

/// The contract's names of a heading: its first word (up to a blank or a comma), in upper case;
/// "" for an empty heading.
std::string point_name(const std::string& heading);

/// The names of the run's /nodout nodes, one per /nodout/ids entry ("" where none; all "" when
/// the run has no names attribute, e.g. a deck with plain *DATABASE_HISTORY_NODE).
std::vector<std::string> run_node_names(const std::filesystem::path& run_dir);

/// Named node ids of the run: name -> node id (the first node of that name).
std::map<std::string, int> run_named_nodes(const std::filesystem::path& run_dir);

/// The criteria of the named points (docs/user-guide.md): head acceleration, HIC15, HIC36 and
/// 3 ms clip of HEAD_CG; head (HEAD_CG) and T1 excursion relative to H_POINT; T1, T8, T12
/// acceleration; a chest deflection per STERNUM_<X> / SPINE_<X> pair. Appended to `config`.
/// The ids used are returned (the generic defaults skip their plain acceleration peak).
std::vector<int> add_named_point_criteria(const std::filesystem::path& run_dir, PostConfig& config);

}  // namespace hbm::post
