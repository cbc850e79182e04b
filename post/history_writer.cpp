// HistoryWriter: DIR/history.h5 (schema: docs/hdf5-schema.md).
// append_*() only copy into memory; flush() extends every dataset once by
// the buffered rows and flushes the file (same kill-safety settings as
// states.h5: earliest format, no metadata evictions between flushes).

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>
#include <vector>

#include "post/file_util.hpp"
#include "post/h5_util.hpp"
#include "post/results.hpp"
#include "post/sbtout.hpp"

namespace hbm {

namespace {

constexpr hsize_t kGlstatChunkRows = 4096;  // 32 KiB chunks of float64
constexpr hsize_t kNodoutChunkBytes = 256 * 1024;

struct GlstatField {
  const char* name;
  double GlstatSample::*member;
};

constexpr std::array<GlstatField, 12> kGlstatFields{{
    {"time", &GlstatSample::time},
    {"kinetic_energy", &GlstatSample::kinetic_energy},
    {"internal_energy", &GlstatSample::internal_energy},
    {"hourglass_energy", &GlstatSample::hourglass_energy},
    {"damping_energy", &GlstatSample::damping_energy},
    {"external_work", &GlstatSample::external_work},
    {"eroded_energy", &GlstatSample::eroded_energy},
    {"total_energy", &GlstatSample::total_energy},
    {"energy_ratio", &GlstatSample::energy_ratio},
    {"time_step", &GlstatSample::time_step},
    {"added_mass", &GlstatSample::added_mass},
    {"contact_energy", &GlstatSample::contact_energy},
}};

// A group of per-item vectors (nodout: nodes, rbdout: rigid bodies,
// jntforc: joints): /<group>/ids (M), /<group>/time (T) and datasets of
// shape (T, M, shape...).
struct SeriesField {
  const char* name;
  std::array<hsize_t, 2> shape;  // per item; second 0 when the item is a vector, both 0 for a scalar
  hsize_t values() const { return (shape[0] ? shape[0] : 1) * (shape[1] ? shape[1] : 1); }
  std::size_t rank() const { return shape[0] == 0 ? 1 : shape[1] ? 3 : 2; }  // of the per-row tail
};

constexpr std::array<SeriesField, 4> kNodoutFields{
    {{"coordinates", {3, 0}}, {"displacement", {3, 0}}, {"velocity", {3, 0}}, {"acceleration", {3, 0}}}};
constexpr std::array<SeriesField, 5> kRbdoutFields{{{"position", {3, 0}},
                                                    {"velocity", {3, 0}},
                                                    {"acceleration", {3, 0}},
                                                    {"angular_velocity", {3, 0}},
                                                    {"rotation", {3, 3}}}};
constexpr std::array<SeriesField, 2> kJntforcFields{{{"force", {3, 0}}, {"moment", {3, 0}}}};
constexpr std::array<SeriesField, 3> kRcforcFields{
    {{"slave_force", {3, 0}}, {"master_force", {3, 0}}, {"contact_energy", {0, 0}}}};

constexpr std::array<SeriesField, 6> kMusclesFields{{{"length", {0, 0}},
                                                     {"velocity", {0, 0}},
                                                     {"activation", {0, 0}},
                                                     {"active_force", {0, 0}},
                                                     {"passive_force", {0, 0}},
                                                     {"damping_force", {0, 0}}}};

constexpr std::array<SeriesField, 5> kControllersFields{{{"sensed_angle", {3, 0}},
                                                         {"error", {3, 0}},
                                                         {"demand", {3, 0}},
                                                         {"excitation", {2, 0}},
                                                         {"activation", {2, 0}}}};

constexpr std::array<SeriesField, 3> kActuatorsFields{
    {{"angle", {3, 0}}, {"torque", {3, 0}}, {"static_torque", {3, 0}}}};

constexpr std::array<SeriesField, 7> kAbstatFields{{{"volume", {0, 0}},
                                                   {"pressure", {0, 0}},
                                                   {"temperature", {0, 0}},
                                                   {"gas_mass", {0, 0}},
                                                   {"inflow", {0, 0}},
                                                   {"outflow", {0, 0}},
                                                   {"density", {0, 0}}}};

constexpr std::array<SeriesField, 3> kSecforcFields{{{"force", {3, 0}}, {"moment", {3, 0}}, {"centroid", {3, 0}}}};

struct Series {
  const char* group = "";
  std::vector<SeriesField> fields;
  hsize_t items = 0;
  h5::Hid time;
  std::vector<h5::Hid> data;
  hsize_t rows = 0;
  std::vector<double> time_buffer;
  std::vector<std::vector<double>> buffers;  // rows * items * values each

  /// `points`: an optional second per-item integer dataset (/elout's point counts).
  template <std::size_t N>
  void create(hid_t file, const char* name, const std::array<SeriesField, N>& f, const std::vector<int>& ids,
              const std::filesystem::path& p, const std::vector<int>* points = nullptr) {
    group = name;
    fields.assign(f.begin(), f.end());
    items = ids.size();
    if (items == 0) return;
    h5::Hid g = h5::create_group(file, name, p);
    const hsize_t ids_dims[] = {items};
    h5::write_dataset(g.get(), "ids", h5::i32(), ids_dims, ids.data(), p);
    if (points) h5::write_dataset(g.get(), "points", h5::i32(), ids_dims, points->data(), p);
    hsize_t widest = 0;
    for (const SeriesField& s : fields) widest = std::max(widest, s.values());
    const hsize_t row_bytes = items * widest * sizeof(double);
    const hsize_t chunk = std::clamp<hsize_t>(kNodoutChunkBytes / row_bytes, 1, kGlstatChunkRows);
    time = h5::create_extendible(g.get(), "time", h5::f64(), {}, chunk, p);
    buffers.resize(fields.size());
    for (const SeriesField& s : fields) {
      const hsize_t tail[] = {items, s.shape[0], s.shape[1]};
      data.push_back(h5::create_extendible(g.get(), s.name, h5::f64(), std::span<const hsize_t>(tail, s.rank()),
                                           chunk, p));
    }
  }

  // src: one pointer per field (items * values doubles each).
  void append(double t, const double* const* src, const char* sample) {
    if (items == 0) throw std::logic_error(fmt::format("HistoryWriter::append_{} without {} ids", group, group));
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (!src[i]) throw std::invalid_argument(fmt::format("{}: {} is null", sample, fields[i].name));
    time_buffer.push_back(t);
    for (std::size_t i = 0; i < fields.size(); ++i)
      buffers[i].insert(buffers[i].end(), src[i], src[i] + items * fields[i].values());
  }

  void write(const std::filesystem::path& p) {
    if (time_buffer.empty()) return;
    const hsize_t n = time_buffer.size();
    h5::append_rows(time.get(), h5::f64(), rows, n, time_buffer.data(), p);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      h5::append_rows(data[i].get(), h5::f64(), rows, n, buffers[i].data(), p);
      buffers[i].clear();
    }
    rows += n;
    time_buffer.clear();
  }

  void close() {
    for (auto& d : data) d.reset();
    time.reset();
  }
};

}  // namespace

struct HistoryWriter::Impl {
  std::filesystem::path path;
  h5::Hid file;
  std::array<h5::Hid, kGlstatFields.size()> glstat;
  hsize_t glstat_rows = 0;
  std::vector<GlstatSample> glstat_buffer;
  Series nodout, rbdout, jntforc, rcforc, muscles, controllers, actuators;
  Series abstat;  // created by add_abstat
  Series secforc;  // created by add_secforc
  std::array<Series, 2> elout;  // /elout/solid, /elout/shell, created by add_elout
  Series elout_beam;            // /elout/beam, created by add_elout_beam
  h5::Hid elout_group;          // /elout, made by the first add_elout
  SbtoutSeries sbtout;  ///< /sbtout (post/sbtout.hpp), made by enable_sbtout
  bool finished = false;

  void write_buffers();
};

HistoryWriter::HistoryWriter(const std::filesystem::path& dir, const std::vector<int>& nodout_ids,
                             const std::vector<int>& rbdout_ids, const std::vector<int>& jntforc_ids,
                             const std::vector<int>& rcforc_ids, const std::vector<int>& muscle_ids,
                             const std::vector<int>& controller_ids, const std::vector<int>& actuator_ids)
    : impl_(new Impl) {
  post::ensure_directory(dir);
  h5::ErrorSilencer quiet;
  Impl& m = *impl_;
  m.path = dir / "history.h5";
  const auto& p = m.path;
  m.file = h5::create_file(p);
  h5::write_root_attributes(m.file.get(), p);
  h5::Hid g = h5::create_group(m.file.get(), "glstat", p);
  for (std::size_t i = 0; i < kGlstatFields.size(); ++i)
    m.glstat[i] = h5::create_extendible(g.get(), kGlstatFields[i].name, h5::f64(), {}, kGlstatChunkRows, p);
  m.nodout.create(m.file.get(), "nodout", kNodoutFields, nodout_ids, p);
  m.rbdout.create(m.file.get(), "rbdout", kRbdoutFields, rbdout_ids, p);
  m.jntforc.create(m.file.get(), "jntforc", kJntforcFields, jntforc_ids, p);
  m.rcforc.create(m.file.get(), "rcforc", kRcforcFields, rcforc_ids, p);
  m.muscles.create(m.file.get(), "muscles", kMusclesFields, muscle_ids, p);
  m.controllers.create(m.file.get(), "controllers", kControllersFields, controller_ids, p);
  m.actuators.create(m.file.get(), "actuators", kActuatorsFields, actuator_ids, p);
  h5::flush_file(m.file, p);
}

HistoryWriter::~HistoryWriter() {
  if (!impl_ || impl_->finished) return;
  h5::ErrorSilencer quiet;
  try {
    impl_->write_buffers();  // keep what was appended; complete stays 0
    h5::flush_file(impl_->file, impl_->path);
  } catch (...) {
  }
}

void HistoryWriter::append_glstat(const GlstatSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_glstat after finish()");
  impl_->glstat_buffer.push_back(s);
}

void HistoryWriter::append_nodout(const NodoutSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_nodout after finish()");
  const double* src[] = {s.coordinates, s.displacement, s.velocity, s.acceleration};
  impl_->nodout.append(s.time, src, "NodoutSample");
}

void HistoryWriter::set_nodout_names(const std::vector<std::string>& names) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::set_nodout_names after finish()");
  if (names.size() != impl_->nodout.items)
    throw std::invalid_argument(
        fmt::format("HistoryWriter::set_nodout_names: {} names for {} nodes", names.size(), impl_->nodout.items));
  if (names.empty()) return;
  h5::ErrorSilencer quiet;
  h5::Hid g = h5::open_group(impl_->file.get(), "nodout", impl_->path);
  h5::set_attribute(g.get(), "names", names, impl_->path);
}

void HistoryWriter::append_rbdout(const RbdoutSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_rbdout after finish()");
  const double* src[] = {s.position, s.velocity, s.acceleration, s.angular_velocity, s.rotation};
  impl_->rbdout.append(s.time, src, "RbdoutSample");
}

void HistoryWriter::append_jntforc(const JntforcSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_jntforc after finish()");
  const double* src[] = {s.force, s.moment};
  impl_->jntforc.append(s.time, src, "JntforcSample");
}

void HistoryWriter::append_rcforc(const RcforcSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_rcforc after finish()");
  const double* src[] = {s.slave_force, s.master_force, s.contact_energy};
  impl_->rcforc.append(s.time, src, "RcforcSample");
}

void HistoryWriter::append_muscles(const MusclesSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_muscles after finish()");
  const double* src[] = {s.length, s.velocity, s.activation, s.active_force, s.passive_force, s.damping_force};
  impl_->muscles.append(s.time, src, "MusclesSample");
}

void HistoryWriter::append_controllers(const ControllersSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_controllers after finish()");
  const double* src[] = {s.sensed_angle, s.error, s.demand, s.excitation, s.activation};
  impl_->controllers.append(s.time, src, "ControllersSample");
}

void HistoryWriter::append_actuators(const ActuatorsSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_actuators after finish()");
  const double* src[] = {s.angle, s.torque, s.static_torque};
  impl_->actuators.append(s.time, src, "ActuatorsSample");
}

void HistoryWriter::add_abstat(const std::vector<int>& airbag_ids) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::add_abstat after finish()");
  if (impl_->abstat.items != 0) throw std::logic_error("HistoryWriter::add_abstat called twice");
  h5::ErrorSilencer quiet;
  impl_->abstat.create(impl_->file.get(), "abstat", kAbstatFields, airbag_ids, impl_->path);
}

void HistoryWriter::append_abstat(const AbstatSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_abstat after finish()");
  const double* src[] = {s.volume, s.pressure, s.temperature, s.gas_mass, s.inflow, s.outflow, s.density};
  impl_->abstat.append(s.time, src, "AbstatSample");
}

void HistoryWriter::add_secforc(const std::vector<int>& section_ids) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::add_secforc after finish()");
  if (impl_->secforc.items != 0) throw std::logic_error("HistoryWriter::add_secforc called twice");
  h5::ErrorSilencer quiet;
  impl_->secforc.create(impl_->file.get(), "secforc", kSecforcFields, section_ids, impl_->path);
}

void HistoryWriter::append_secforc(const SecforcSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_secforc after finish()");
  const double* src[] = {s.force, s.moment, s.centroid};
  impl_->secforc.append(s.time, src, "SecforcSample");
}

void HistoryWriter::add_elout(EloutKind kind, const std::vector<int>& element_ids, const std::vector<int>& points) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::add_elout after finish()");
  Series& s = impl_->elout[static_cast<std::size_t>(kind)];
  if (s.items != 0) throw std::logic_error("HistoryWriter::add_elout called twice for one kind");
  if (points.size() != element_ids.size()) throw std::invalid_argument("HistoryWriter::add_elout: one point count per id");
  if (element_ids.empty()) return;
  const hsize_t P = static_cast<hsize_t>(*std::max_element(points.begin(), points.end()));
  if (P == 0) throw std::invalid_argument("HistoryWriter::add_elout: elements without points");
  h5::ErrorSilencer quiet;
  if (!impl_->elout_group.valid()) impl_->elout_group = h5::create_group(impl_->file.get(), "elout", impl_->path);
  const bool solid = kind == EloutKind::solid;
  // Solids: strain per point; shells: inner, mid, outer surface strain per element (docs/hdf5-schema.md).
  const std::array<SeriesField, 3> fields{{{"stress", {P, 6}},
                                           {"strain", {solid ? P : hsize_t{3}, 6}},
                                           {"plastic_strain", {P, 0}}}};
  s.create(impl_->elout_group.get(), solid ? "solid" : "shell", fields, element_ids, impl_->path, &points);
}

void HistoryWriter::append_elout(EloutKind kind, const EloutSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_elout after finish()");
  const double* src[] = {s.stress, s.strain, s.plastic_strain};
  impl_->elout[static_cast<std::size_t>(kind)].append(s.time, src, "EloutSample");
}

void HistoryWriter::add_elout_beam(const std::vector<int>& element_ids, const std::vector<int>& points) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::add_elout_beam after finish()");
  Series& s = impl_->elout_beam;
  if (s.items != 0) throw std::logic_error("HistoryWriter::add_elout_beam called twice");
  if (points.size() != element_ids.size())
    throw std::invalid_argument("HistoryWriter::add_elout_beam: one point count per id");
  if (element_ids.empty()) return;
  // At least one (NaN) point column, so every beam group has the same datasets.
  const hsize_t P = std::max<hsize_t>(1, static_cast<hsize_t>(*std::max_element(points.begin(), points.end())));
  h5::ErrorSilencer quiet;
  if (!impl_->elout_group.valid()) impl_->elout_group = h5::create_group(impl_->file.get(), "elout", impl_->path);
  const std::array<SeriesField, 3> fields{{{"resultants", {6, 0}}, {"axial_stress", {P, 0}}, {"plastic_strain", {P, 0}}}};
  s.create(impl_->elout_group.get(), "beam", fields, element_ids, impl_->path, &points);
}

void HistoryWriter::append_elout_beam(const EloutBeamSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_elout_beam after finish()");
  const double* src[] = {s.resultants, s.axial_stress, s.plastic_strain};
  impl_->elout_beam.append(s.time, src, "EloutBeamSample");
}

void HistoryWriter::enable_sbtout(const std::vector<int>& belt_ids, const std::vector<int>& retractor_ids,
                                  const std::vector<int>& slipring_ids, const std::vector<int>& pretensioner_ids) {
  h5::ErrorSilencer quiet;
  impl_->sbtout.create(impl_->file.get(), belt_ids, retractor_ids, slipring_ids, pretensioner_ids, impl_->path);
}

void HistoryWriter::append_sbtout(const SbtoutSample& s) {
  if (impl_->finished) throw std::logic_error("HistoryWriter::append_sbtout after finish()");
  impl_->sbtout.append(s);
}

void HistoryWriter::Impl::write_buffers() {
  if (!glstat_buffer.empty()) {
    const hsize_t rows = glstat_buffer.size();
    std::vector<double> column(rows);
    for (std::size_t i = 0; i < kGlstatFields.size(); ++i) {
      std::transform(glstat_buffer.begin(), glstat_buffer.end(), column.begin(),
                     [&](const GlstatSample& s) { return s.*kGlstatFields[i].member; });
      h5::append_rows(glstat[i].get(), h5::f64(), glstat_rows, rows, column.data(), path);
    }
    glstat_rows += rows;
    glstat_buffer.clear();
  }
  nodout.write(path);
  rbdout.write(path);
  jntforc.write(path);
  rcforc.write(path);
  muscles.write(path);
  controllers.write(path);
  actuators.write(path);
  abstat.write(path);
  secforc.write(path);
  for (Series& s : elout) s.write(path);
  elout_beam.write(path);
  sbtout.write(path);
}

void HistoryWriter::flush() {
  Impl& m = *impl_;
  if (m.finished) return;
  h5::ErrorSilencer quiet;
  m.write_buffers();
  h5::flush_file(m.file, m.path);
}

void HistoryWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  h5::ErrorSilencer quiet;
  m.write_buffers();
  h5::set_attribute(m.file.get(), "complete", 1, m.path);
  for (auto& d : m.glstat) d.reset();
  m.nodout.close();
  m.rbdout.close();
  m.jntforc.close();
  m.rcforc.close();
  m.muscles.close();
  m.controllers.close();
  m.actuators.close();
  m.abstat.close();
  m.secforc.close();
  for (Series& s : m.elout) s.close();
  m.elout_beam.close();
  m.elout_group.reset();
  m.sbtout.close();
  if (!m.file.reset()) h5::fail("cannot close HDF5 file", m.path);
  m.finished = true;
}

}  // namespace hbm
