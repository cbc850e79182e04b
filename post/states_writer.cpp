// StatesWriter: DIR/states.h5 + DIR/states.xdmf (schema: docs/hdf5-schema.md).
//
// Kill safety. The file uses the default (earliest) HDF5 format, whose
// superblock has no "open for writing" flag, so a file whose writer died
// opens without h5clear. Metadata evictions are off (h5::writer_fapl), so
// between two flushes only raw data of new datasets reaches the disk. Each
// state is written in two phases:
//   1. an anonymous group with all datasets of the state, then H5Fflush:
//      everything new sits at fresh addresses; a kill leaves an unreachable
//      orphan and the old states untouched;
//   2. the group is linked as /states/<k>, /state_times is extended and the
//      file is closed (flush + truncate); this touches a handful of small
//      metadata blocks only. The file is reopened at the next write().
// Closing per state also bounds the metadata cache to one state. Groups other
// than /, /mesh, /mesh/blocks and /states are compact (HDF5 1.8 style), so a
// state adds no symbol-table nodes, B-trees or heaps of its own.

#include <fmt/format.h>

#include <stdexcept>
#include <unordered_set>

#include "post/file_util.hpp"
#include "post/h5_util.hpp"
#include "post/results.hpp"
#include "post/xdmf_writer.hpp"

namespace hbm {

namespace {

constexpr const char* kH5Name = "states.h5";
constexpr const char* kXdmfName = "states.xdmf";
// Room for the link names of ~8000 states before /states' local heap moves.
constexpr std::size_t kStatesHeapHint = 64 * 1024;
// /states is an old-style group whose symbol-table nodes hold 2*256 links, so a
// node splits (the one multi-block metadata update of phase 2) every 256 states
// instead of every 4. All other groups are compact (no symbol-table nodes).
constexpr unsigned kSymbolLeafK = 256;
using h5::GroupStyle;

void validate(const ResultMesh& m) {
  const std::size_t n = m.node_ids.size();
  if (m.initial_coordinates.size() != 3 * n)
    throw std::invalid_argument(fmt::format("ResultMesh: {} coordinates for {} nodes (want 3 per node)",
                                            m.initial_coordinates.size(), n));
  std::unordered_set<std::string> names;
  for (const auto& b : m.blocks) {
    if (b.name.empty() || b.name.find('/') != std::string::npos || b.name == "." || b.name == "coordinates" ||
        b.name == "displacement" || b.name == "velocity")
      throw std::invalid_argument(fmt::format("ResultMesh: invalid block name '{}'", b.name));
    if (!names.insert(b.name).second)
      throw std::invalid_argument(fmt::format("ResultMesh: duplicate block name '{}'", b.name));
    for (const std::string& s : b.cell_scalars)
      if (s.empty() || s.find('/') != std::string::npos || s == "stress" || s == "plastic_strain" || s == "history" ||
          s == "deleted")
        throw std::invalid_argument(fmt::format("ResultMesh: block '{}' has an invalid scalar name '{}'", b.name, s));
    const int npe = post::nodes_per_element(b.element_type);
    if (b.nodes_per_element != npe)
      throw std::invalid_argument(fmt::format("ResultMesh: block '{}' ({}) has nodes_per_element {} (want {})",
                                              b.name, b.element_type, b.nodes_per_element, npe));
    const std::size_t e = b.element_ids.size();
    if (b.part_ids.size() != e || b.connectivity.size() != e * static_cast<std::size_t>(npe))
      throw std::invalid_argument(fmt::format(
          "ResultMesh: block '{}' has {} element ids, {} part ids and {} connectivity entries", b.name, e,
          b.part_ids.size(), b.connectivity.size()));
    for (int c : b.connectivity)
      if (c < 0 || static_cast<std::size_t>(c) >= n)
        throw std::invalid_argument(
            fmt::format("ResultMesh: block '{}' references node index {} (mesh has {} nodes)", b.name, c, n));
  }
}

}  // namespace

struct StatesWriter::Impl {
  std::filesystem::path h5_path;
  hsize_t nodes = 0;
  struct BlockInfo {
    std::string name;
    hsize_t elements = 0;
    hsize_t history = 0;
    bool has_stress = true;
    std::vector<std::string> scalars;
  };
  std::vector<BlockInfo> blocks;
  h5::Hid file;  // open between states only while writing
  std::vector<double> times;
  std::unique_ptr<post::XdmfWriter> xdmf;
  bool finished = false;

  void write_mesh(const ResultMesh& m);
  void write_state(const StateView& s, const std::string& name);
  void link_state(hid_t group, const std::string& name, double time);
  void close_file();
};

void StatesWriter::Impl::write_mesh(const ResultMesh& m) {
  const auto& p = h5_path;
  h5::write_root_attributes(file.get(), p);
  h5::Hid mesh = h5::create_group(file.get(), "mesh", p);
  const hsize_t n1[] = {nodes}, n3[] = {nodes, 3};
  h5::write_dataset(mesh.get(), "node_ids", h5::i32(), n1, m.node_ids.data(), p);
  h5::write_dataset(mesh.get(), "coordinates", h5::f64(), n3, m.initial_coordinates.data(), p);
  h5::Hid blocks_group = h5::create_group(mesh.get(), "blocks", p);
  for (const auto& b : m.blocks) {
    h5::Hid g = h5::create_group(blocks_group.get(), b.name, p, GroupStyle::compact);
    const hsize_t e = b.element_ids.size();
    const hsize_t e1[] = {e}, ec[] = {e, static_cast<hsize_t>(b.nodes_per_element)};
    h5::write_dataset(g.get(), "element_ids", h5::i32(), e1, b.element_ids.data(), p);
    h5::write_dataset(g.get(), "part_ids", h5::i32(), e1, b.part_ids.data(), p);
    h5::write_dataset(g.get(), "connectivity", h5::i32(), ec, b.connectivity.data(), p);
    h5::set_attribute(g.get(), "element_type", b.element_type, p);
    h5::set_attribute(g.get(), "nodes_per_element", b.nodes_per_element, p);
    h5::set_attribute(g.get(), "history_names", b.history_names, p);
  }
  h5::create_group(file.get(), "states", p, GroupStyle::symbol_table, kStatesHeapHint);
  h5::create_extendible(file.get(), "state_times", h5::f64(), {}, 1024, p);
}

void StatesWriter::Impl::write_state(const StateView& s, const std::string& name) {
  const auto& p = h5_path;
  // Phase 1: an unreachable group holding the whole state.
  h5::Hid g = h5::create_anonymous_group(file.get(), p, GroupStyle::compact);
  h5::set_attribute(g.get(), "time", s.time, p);
  const hsize_t n3[] = {nodes, 3};
  h5::write_dataset(g.get(), "coordinates", h5::f64(), n3, s.coordinates, p);
  h5::write_dataset(g.get(), "displacement", h5::f64(), n3, s.displacement, p);
  h5::write_dataset(g.get(), "velocity", h5::f64(), n3, s.velocity, p);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const auto& b = blocks[i];
    const auto& v = s.blocks[i];
    h5::Hid bg = h5::create_group(g.get(), b.name, p, GroupStyle::compact);
    const hsize_t e1[] = {b.elements}, e6[] = {b.elements, 6}, eh[] = {b.elements, b.history};
    if (b.has_stress) {
      h5::write_dataset(bg.get(), "stress", h5::f64(), e6, v.stress, p);
      h5::write_dataset(bg.get(), "plastic_strain", h5::f64(), e1, v.plastic_strain, p);
    }
    for (std::size_t k = 0; k < b.scalars.size(); ++k)
      h5::write_dataset(bg.get(), b.scalars[k], h5::f64(), e1, v.scalars[k], p);
    if (b.history > 0) h5::write_dataset(bg.get(), "history", h5::f64(), eh, v.history, p);
    h5::write_dataset(bg.get(), "deleted", h5::u8(), e1, v.deleted, p);
  }
  h5::flush_file(file, p);
  // Phase 2: make it reachable and listed, then close (flush + truncate).
  link_state(g.get(), name, s.time);
  g.reset();
  close_file();
}

void StatesWriter::Impl::link_state(hid_t group, const std::string& name, double time) {
  const auto& p = h5_path;
  h5::check_status(H5Olink(group, file.get(), ("states/" + name).c_str(), H5P_DEFAULT, H5P_DEFAULT),
                   fmt::format("cannot link state '{}'", name), p);
  h5::Hid t = h5::open_dataset(file.get(), "state_times", p);
  h5::append_rows(t.get(), h5::f64(), times.size(), 1, &time, p);
}

void StatesWriter::Impl::close_file() {
  if (file.valid() && !file.reset()) h5::fail("cannot close HDF5 file", h5_path);
}

StatesWriter::StatesWriter(const std::filesystem::path& dir, const ResultMesh& mesh) : impl_(new Impl) {
  validate(mesh);
  post::ensure_directory(dir);
  h5::ErrorSilencer quiet;
  Impl& m = *impl_;
  m.h5_path = dir / kH5Name;
  m.nodes = mesh.node_ids.size();
  std::vector<post::XdmfBlock> xblocks;
  for (const auto& b : mesh.blocks) {
    m.blocks.push_back({b.name, b.element_ids.size(), b.history_names.size(), b.has_stress, b.cell_scalars});
    xblocks.push_back({b.name, b.element_type, b.nodes_per_element, static_cast<long>(b.element_ids.size()),
                       b.history_names, b.has_stress, b.cell_scalars});
  }
  m.xdmf = std::make_unique<post::XdmfWriter>(dir / kXdmfName, kH5Name, static_cast<long>(m.nodes),
                                              std::move(xblocks));
  m.xdmf->write();  // replaces a stale states.xdmf at once
  m.file = h5::create_file(m.h5_path, kSymbolLeafK);
  m.write_mesh(mesh);
  m.close_file();
}

StatesWriter::~StatesWriter() {
  if (!impl_) return;
  h5::ErrorSilencer quiet;
  impl_->file.reset();  // the state on disk stays as it is: complete = 0 unless finish() ran
}

void StatesWriter::write(const StateView& state) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("StatesWriter::write after finish()");
  if (state.blocks.size() != m.blocks.size())
    throw std::invalid_argument(fmt::format("StateView has {} blocks, mesh has {}", state.blocks.size(),
                                            m.blocks.size()));
  auto require = [&](const void* ptr, std::size_t count, const std::string& what) {
    if (!ptr && count > 0) throw std::invalid_argument(fmt::format("StateView: {} is null", what));
  };
  require(state.coordinates, m.nodes, "coordinates");
  require(state.displacement, m.nodes, "displacement");
  require(state.velocity, m.nodes, "velocity");
  for (std::size_t i = 0; i < m.blocks.size(); ++i) {
    const auto& b = m.blocks[i];
    const auto& v = state.blocks[i];
    if (b.has_stress) {
      require(v.stress, b.elements, b.name + " stress");
      require(v.plastic_strain, b.elements, b.name + " plastic_strain");
    }
    if (v.scalars.size() != b.scalars.size())
      throw std::invalid_argument(fmt::format("StateView: block {} has {} scalars, mesh has {}", b.name,
                                              v.scalars.size(), b.scalars.size()));
    for (std::size_t k = 0; k < b.scalars.size(); ++k) require(v.scalars[k], b.elements, b.name + " " + b.scalars[k]);
    require(v.history, b.elements * b.history, b.name + " history");
    require(v.deleted, b.elements, b.name + " deleted");
  }
  h5::ErrorSilencer quiet;
  const std::string name = fmt::format("{:06d}", m.times.size());
  if (!m.file.valid()) m.file = h5::open_file(m.h5_path);
  try {
    m.write_state(state, name);
  } catch (...) {
    m.file.reset();
    throw;
  }
  m.times.push_back(state.time);
  m.xdmf->add_state(name, state.time);
  m.xdmf->write();
}

void StatesWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  h5::ErrorSilencer quiet;
  if (!m.file.valid()) m.file = h5::open_file(m.h5_path);
  h5::set_attribute(m.file.get(), "complete", 1, m.h5_path);
  m.close_file();
  m.xdmf->write();
  m.finished = true;
}

int StatesWriter::states_written() const { return static_cast<int>(impl_->times.size()); }

}  // namespace hbm
