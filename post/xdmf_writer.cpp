#include "post/xdmf_writer.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "post/file_util.hpp"

namespace hbm::post {

namespace {

struct ElementType {
  const char* name;
  const char* topology;
  int nodes;
};

// Node orders of hex8 and tet4 (LS-DYNA) agree with XDMF/VTK.
constexpr ElementType kElementTypes[] = {{"hex8", "Hexahedron", 8}, {"tet4", "Tetrahedron", 4}, {"line2", "Polyline", 2}, {"quad4", "Quadrilateral", 4}};

const ElementType& find_type(const std::string& element_type) {
  for (const auto& t : kElementTypes)
    if (element_type == t.name) return t;
  throw std::invalid_argument(fmt::format("unsupported element type '{}' for result output", element_type));
}

}  // namespace

const char* xdmf_topology(const std::string& element_type) { return find_type(element_type).topology; }

int nodes_per_element(const std::string& element_type) { return find_type(element_type).nodes; }

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

XdmfWriter::XdmfWriter(std::filesystem::path xdmf_path, std::string h5_name, long nodes,
                       std::vector<XdmfBlock> blocks)
    : path_(std::move(xdmf_path)), h5_name_(std::move(h5_name)), nodes_(nodes), blocks_(std::move(blocks)) {
  for (const auto& b : blocks_) xdmf_topology(b.element_type);
}

std::string XdmfWriter::data_item(const std::string& dims, const char* number_type, int precision,
                                  const std::string& h5_path) const {
  return fmt::format(
      R"(<DataItem Dimensions="{}" NumberType="{}" Precision="{}" Format="HDF">{}:{}</DataItem>)", dims,
      number_type, precision, xml_escape(h5_name_), xml_escape(h5_path));
}

void XdmfWriter::add_state(const std::string& state_name, double time) {
  const std::string state = "/states/" + state_name;
  const std::string n3 = fmt::format("{} 3", nodes_);
  std::string& x = grids_;
  x += fmt::format("      <Grid Name=\"state_{}\" GridType=\"Collection\" CollectionType=\"Spatial\">\n",
                   xml_escape(state_name));
  x += fmt::format("        <Time Value=\"{}\"/>\n", time);
  for (const auto& b : blocks_) {
    if (b.elements == 0 || nodes_ == 0) continue;  // empty grids upset readers
    const std::string mesh = "/mesh/blocks/" + b.name;
    const std::string cell = state + "/" + b.name;
    const std::string e = std::to_string(b.elements);
    auto attribute = [&](const char* name, const char* type, const char* center, const std::string& item) {
      x += fmt::format("          <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"{}\">\n            {}\n"
                       "          </Attribute>\n",
                       xml_escape(name), type, center, item);
    };
    x += fmt::format("        <Grid Name=\"{}\" GridType=\"Uniform\">\n", xml_escape(b.name));
    x += fmt::format("          <Time Value=\"{}\"/>\n", time);
    x += fmt::format("          <Topology TopologyType=\"{}\" NumberOfElements=\"{}\"{}>\n            {}\n"
                     "          </Topology>\n",
                     xdmf_topology(b.element_type), e,
                     b.element_type == "line2" ? " NodesPerElement=\"2\"" : "",
                     data_item(fmt::format("{} {}", e, b.nodes_per_element), "Int", 4, mesh + "/connectivity"));
    x += fmt::format("          <Geometry GeometryType=\"XYZ\">\n            {}\n          </Geometry>\n",
                     data_item(n3, "Float", 8, state + "/coordinates"));
    attribute("displacement", "Vector", "Node", data_item(n3, "Float", 8, state + "/displacement"));
    attribute("velocity", "Vector", "Node", data_item(n3, "Float", 8, state + "/velocity"));
    attribute("node_id", "Scalar", "Node", data_item(std::to_string(nodes_), "Int", 4, "/mesh/node_ids"));
    // "Matrix", not "Tensor6": ParaView's XDMF Reader (Xdmf2) expands Tensor6 as
    // xx xy xz yy yz zz, Xdmf3ReaderS keeps the 6 values; a 6-column Matrix reaches
    // both as the same 6-component array, which ParaView reads as XX YY ZZ XY YZ XZ,
    // our order (docs/hdf5-schema.md).
    if (b.has_stress) {
      attribute("stress", "Matrix", "Cell", data_item(e + " 6", "Float", 8, cell + "/stress"));
      attribute("plastic_strain", "Scalar", "Cell", data_item(e, "Float", 8, cell + "/plastic_strain"));
    }
    for (const std::string& name : b.cell_scalars)
      attribute(name.c_str(), "Scalar", "Cell", data_item(e, "Float", 8, cell + "/" + name));
    attribute("deleted", "Scalar", "Cell", data_item(e, "UChar", 1, cell + "/deleted"));
    attribute("element_id", "Scalar", "Cell", data_item(e, "Int", 4, mesh + "/element_ids"));
    attribute("part_id", "Scalar", "Cell", data_item(e, "Int", 4, mesh + "/part_ids"));
    if (const std::size_t h = b.history_names.size(); h > 0)  // one component per history_names entry
      attribute("history", "Matrix", "Cell", data_item(fmt::format("{} {}", e, h), "Float", 8, cell + "/history"));
    x += "        </Grid>\n";
  }
  x += "      </Grid>\n";
  ++states_;
}

void XdmfWriter::write() const {
  std::string text;
  text.reserve(grids_.size() + 512);
  text += "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  text += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n  <Domain>\n";
  text += "    <Grid Name=\"states\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  text += grids_;
  text += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  write_file_atomically(path_, text);
}

}  // namespace hbm::post
