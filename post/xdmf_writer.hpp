#pragma once
// states.xdmf: an XDMF 3 temporal collection over the datasets of states.h5
// (ParaView: XDMF Reader or Xdmf3ReaderS). One spatial collection per state,
// one uniform grid per element block. Paths to states.h5 are relative.

#include <filesystem>
#include <string>
#include <vector>

namespace hbm::post {

/// What the XDMF text needs to know about one element block.
struct XdmfBlock {
  std::string name;
  std::string element_type;  ///< "hex8" or "tet4"
  int nodes_per_element = 0;
  long elements = 0;
  std::vector<std::string> history_names;
  bool has_stress = true;
  std::vector<std::string> cell_scalars;
};

/// XDMF topology name of an element type ("Hexahedron", "Tetrahedron"); throws if unsupported.
const char* xdmf_topology(const std::string& element_type);

/// Nodes per element of a supported element type.
int nodes_per_element(const std::string& element_type);

/// Accumulates the XDMF description of the states written so far and
/// rewrites the file atomically on write().
class XdmfWriter {
 public:
  /// h5_name: file name of states.h5 relative to the XDMF file.
  XdmfWriter(std::filesystem::path xdmf_path, std::string h5_name, long nodes, std::vector<XdmfBlock> blocks);
  /// Appends the grids of state /states/<state_name> at the given time.
  void add_state(const std::string& state_name, double time);
  /// Writes the XDMF file (temporary file + rename).
  void write() const;
  /// Number of states described.
  int states() const { return states_; }

 private:
  std::string data_item(const std::string& dims, const char* number_type, int precision,
                        const std::string& h5_path) const;
  std::filesystem::path path_;
  std::string h5_name_;
  long nodes_;
  std::vector<XdmfBlock> blocks_;
  std::string grids_;  ///< XML of all states added so far
  int states_ = 0;
};

/// Escapes &, <, >, " and ' for XML text and attribute values.
std::string xml_escape(const std::string& s);

}  // namespace hbm::post
