#pragma once
// Channels of hbm post: a signal over time, in SI (post/units.hpp), read from an hbm
// run's history.h5 (docs/hdf5-schema.md) or from recorded data (post/recorded.hpp),
// then resampled onto a uniform axis when needed and CFC-filtered (post/cfc_filter.hpp).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "post/units.hpp"

namespace hbm::post {

/// One signal: time (s) and values (SI unit of its quantity).
struct Channel {
  std::string name;
  Quantity quantity = Quantity::dimensionless;
  std::vector<double> t, y;
  int cfc = 0;  ///< filter class the recorded data declare (ISO-MME channel code), 0 unknown / none
};

/// Where a run channel comes from (config "channel" object; docs/user-guide.md "hbm post").
struct RunChannelSpec {
  std::string source;          ///< node, node_pair, rigid_body, contact, belt, retractor, slipring, airbag, joint
  std::vector<int> ids;        ///< one id; two for node_pair
  std::string quantity;        ///< per source (node: acceleration, velocity, displacement, coordinates; ...)
  std::string component;       ///< vector quantities: x, y, z or resultant (default); empty for scalars
  std::string side = "slave";  ///< contact: slave or master force
  std::string kind = {};       ///< elout: solid or shell (/elout/<kind>)
  std::string point = {};      ///< elout: "max" (default) or "min" over the element's points, or a point index (0-based)
};

/// A signal before filtering: one component, or three that are filtered one by one and
/// then combined into their resultant (the usual order for accelerations).
struct RawSignal {
  std::string name;
  Quantity quantity = Quantity::dimensionless;
  std::vector<double> t;
  std::vector<std::vector<double>> components;
  bool resultant = false;
};

/// Reads the signal from RUN_DIR/history.h5 in deck units `units`, converted to SI.
/// Throws std::invalid_argument naming the run, the group and the id when it is not there.
RawSignal read_run_signal(const std::filesystem::path& run_dir, const RunChannelSpec& spec, const RunUnits& units);

/// The rotation matrix of rigid body `id` from /rbdout/rotation (global = Q body), one row-major
/// 3 x 3 matrix per row as nine components; time in s. Throws like read_run_signal.
RawSignal read_run_rotation(const std::filesystem::path& run_dir, int id, const RunUnits& units);

/// Element output (source "elout", /elout/<kind>): one signal per element id, the dataset
/// read once. quantity: stress (default component von_mises; xx yy zz xy yz zx,
/// max_principal, min_principal), strain (default max_principal; the same components but
/// von_mises), plastic_strain (a scalar). Per time the component of each point, then the
/// point reduction of spec.point. spec.ids is ignored: `ids` are the elements.
std::vector<RawSignal> read_elout_signals(const std::filesystem::path& run_dir, const RunChannelSpec& spec,
                                          const std::vector<int>& ids, const RunUnits& units);

/// Eigenvalues (ascending) of a symmetric 3x3 tensor in Voigt order xx yy zz xy yz zx.
std::array<double, 3> principal_values(const double* s);

/// Ids present in a history group's id dataset (e.g. "nodout", "ids"); empty when absent.
std::vector<int> run_ids(const std::filesystem::path& run_dir, const std::string& group, const std::string& ids);

/// Resamples onto a uniform axis when the axis is not uniform within 0.1 % (at the mean step),
/// filters each component with CFC `cfc` (0 = none) and combines the resultant.
Channel finish_signal(const RawSignal& raw, int cfc);
/// Same for one recorded channel.
Channel filter_channel(const Channel& c, int cfc);

}  // namespace hbm::post
