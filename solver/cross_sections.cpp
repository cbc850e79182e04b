// Cross-section forces (solver/cross_sections.hpp, docs/theory/cross-sections.md).

#include "solver/cross_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "elements/structural_block.hpp"

namespace hbm {

namespace {

// Which Model element array a block's element_index refers to.
enum class Kind { solid, shell, beam, discrete, none };

Kind kind_of(const StructuralBlock& b) {
  switch (b.kind) {
    case StructuralKind::shell:
    case StructuralKind::shell_tri:
    case StructuralKind::membrane: return Kind::shell;
    case StructuralKind::beam:
    case StructuralKind::truss: return Kind::beam;
    case StructuralKind::discrete: return Kind::discrete;
    case StructuralKind::seatbelt: return Kind::none;  // belt elements slide through sliprings: not a section element
  }
  return Kind::none;
}

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

int CrossSections::slot_of(const ElementBlock* b, int local) {
  const auto [it, added] = slot_index_.try_emplace({b, local}, static_cast<int>(slots_.size()));
  if (!added) return it->second;
  Slot s;
  s.block = b;
  s.local = local;
  s.f.assign(3 * static_cast<std::size_t>(b->npe), 0.0);
  s.m.assign(3 * static_cast<std::size_t>(b->npe), 0.0);
  slots_.push_back(std::move(s));
  return static_cast<int>(slots_.size()) - 1;
}

CrossSections::CrossSections(const Model& m, const double* x0, const std::vector<const ElementBlock*>& solid_blocks,
                             const std::vector<const ElementBlock*>& structural_blocks, std::size_t num_nodes,
                             bool rotations)
    : rotations_(rotations) {
  if (m.output.cross_sections.empty()) return;
  // Every computed element with its kind.
  struct Member {
    const ElementBlock* block;
    Kind kind;
  };
  std::vector<Member> blocks;
  for (const ElementBlock* b : solid_blocks) blocks.push_back({b, Kind::solid});
  for (const ElementBlock* b : structural_blocks) blocks.push_back({b, kind_of(*static_cast<const StructuralBlock*>(b))});
  for (const CrossSection& cs : m.output.cross_sections) {
    const std::string name = fmt::format("{}: *DATABASE_CROSS_SECTION_{} {}", m.where(cs.loc), cs.plane ? "PLANE" : "SET", cs.id);
    Section sec;
    std::vector<int> elems;  // slots
    if (cs.plane) {
      const double* p = cs.point.data();
      const double* n = cs.normal.data();
      const double mdir[3] = {n[1] * cs.edge[2] - n[2] * cs.edge[1], n[2] * cs.edge[0] - n[0] * cs.edge[2],
                              n[0] * cs.edge[1] - n[1] * cs.edge[0]};
      std::vector<int> positive;
      for (const Member& mb : blocks) {
        if (mb.kind == Kind::none) continue;
        const ElementBlock& b = *mb.block;
        if (!cs.parts.empty() && std::find(cs.parts.begin(), cs.parts.end(), b.part_index) == cs.parts.end()) continue;
        const int npe = b.npe;
        for (int e = 0; e < b.size(); ++e) {
          const std::int32_t* c = &b.conn[static_cast<std::size_t>(e) * npe];
          int pos = 0;
          double cen[3] = {0, 0, 0};
          for (int a = 0; a < npe; ++a) {
            const double* xa = x0 + 3 * static_cast<std::size_t>(c[a]);
            const double d[3] = {xa[0] - p[0], xa[1] - p[1], xa[2] - p[2]};
            if (dot3(d, n) > 0.0) ++pos;
            for (int k = 0; k < 3; ++k) cen[k] += d[k] / npe;
          }
          if (pos == 0 || pos == npe) continue;  // not cut
          // Region: the element centre projected on the plane, in the circle or the rectangle.
          const double h = dot3(cen, n);
          const double r[3] = {cen[0] - h * n[0], cen[1] - h * n[1], cen[2] - h * n[2]};
          if (cs.radius > 0.0) {
            if (dot3(r, r) > cs.radius * cs.radius) continue;
          } else {
            const double l = dot3(r, cs.edge.data()), mm = dot3(r, mdir);
            if (cs.lenl > 0.0 && (l < 0.0 || l > cs.lenl)) continue;
            if (cs.lenm > 0.0 && (mm < 0.0 || mm > cs.lenm)) continue;
          }
          elems.push_back(slot_of(&b, e));
          for (int a = 0; a < npe; ++a) {
            const double* xa = x0 + 3 * static_cast<std::size_t>(c[a]);
            const double d[3] = {xa[0] - p[0], xa[1] - p[1], xa[2] - p[2]};
            if (dot3(d, n) > 0.0) positive.push_back(c[a]);
          }
        }
      }
      std::sort(positive.begin(), positive.end());
      positive.erase(std::unique(positive.begin(), positive.end()), positive.end());
      sec.nodes = std::move(positive);
      if (elems.empty())
        throw std::invalid_argument(fmt::format("{}: the plane cuts no computed element (of PSID's parts, within "
                                                "RADIUS or LENL x LENM; rigid parts are not computed)", name));
    } else {
      // Model element index -> (block, local), per kind.
      auto listed = [&](Kind k, const std::vector<int>& want) {
        if (want.empty()) return;
        std::vector<char> mark;
        for (int i : want) {
          if (static_cast<std::size_t>(i) >= mark.size()) mark.resize(static_cast<std::size_t>(i) + 1, 0);
          mark[static_cast<std::size_t>(i)] = 1;
        }
        for (const Member& mb : blocks) {
          if (mb.kind != k) continue;
          for (int e = 0; e < mb.block->size(); ++e) {
            const auto gi = static_cast<std::size_t>(mb.block->element_index[static_cast<std::size_t>(e)]);
            if (gi < mark.size() && mark[gi]) elems.push_back(slot_of(mb.block, e));
          }
        }
      };
      listed(Kind::solid, cs.solids);
      listed(Kind::shell, cs.shells);
      listed(Kind::beam, cs.beams);
      listed(Kind::discrete, cs.discretes);
      sec.nodes = cs.nodes;
      std::sort(sec.nodes.begin(), sec.nodes.end());
      sec.nodes.erase(std::unique(sec.nodes.begin(), sec.nodes.end()), sec.nodes.end());
      if (elems.empty())
        throw std::invalid_argument(fmt::format("{}: its element sets hold no computed element "
                                                "(rigid parts and belt elements are not computed)", name));
    }
    std::sort(elems.begin(), elems.end());
    elems.erase(std::unique(elems.begin(), elems.end()), elems.end());
    sec.elements = elems.size();
    for (int s : elems) {
      const Slot& sl = slots_[static_cast<std::size_t>(s)];
      const std::int32_t* c = &sl.block->conn[static_cast<std::size_t>(sl.local) * sl.block->npe];
      for (int a = 0; a < sl.block->npe; ++a)
        if (std::binary_search(sec.nodes.begin(), sec.nodes.end(), c[a])) sec.terms.push_back({s, a});
    }
    if (sec.terms.empty())
      throw std::invalid_argument(fmt::format("{}: no section element has a node of NSID", name));
    ids_.push_back(cs.id);
    sections_.push_back(std::move(sec));
  }
  slot_index_.clear();
  scratch_f_.assign(3 * num_nodes, 0.0);
  if (rotations_) scratch_m_.assign(3 * num_nodes, 0.0);
  force_.assign(3 * sections_.size(), 0.0);
  moment_.assign(3 * sections_.size(), 0.0);
  centroid_.assign(3 * sections_.size(), 0.0);
}

void CrossSections::attach(const ChunkSchedule& schedule) {
  if (slots_.empty()) return;
  chunk_elements_.assign(schedule.chunks.size(), {});
  for (std::size_t s = 0; s < slots_.size(); ++s)
    for (std::size_t k = 0; k < schedule.chunks.size(); ++k) {
      const Chunk& c = schedule.chunks[k];
      if (c.block == slots_[s].block && slots_[s].local >= c.begin && slots_[s].local < c.end)
        chunk_elements_[k].emplace_back(slots_[s].local, static_cast<int>(s));
    }
  for (auto& v : chunk_elements_) std::sort(v.begin(), v.end());
}

void CrossSections::compute_chunk(std::size_t k, const Chunk& c, const StepContext& ctx, const NodeArrays& nodes,
                                  ChunkResult& out) {
  NodeArrays own = nodes;
  own.f = scratch_f_.data();
  own.m = nodes.m ? scratch_m_.data() : nullptr;
  int next = c.begin;
  for (const auto& [e, s] : chunk_elements_[k]) {
    if (e > next) c.block->compute(next, e, ctx, nodes, out);
    c.block->compute(e, e + 1, ctx, own, out);
    Slot& sl = slots_[static_cast<std::size_t>(s)];
    const int npe = c.block->npe;
    const std::int32_t* cn = &c.block->conn[static_cast<std::size_t>(e) * npe];
    for (int a = 0; a < npe; ++a) {
      const auto i = 3 * static_cast<std::size_t>(cn[a]);
      bool first = true;
      for (int b = 0; b < a; ++b) first = first && cn[b] != cn[a];
      for (int q = 0; q < 3; ++q) {
        // The whole force on a repeated node sits at its first position.
        sl.f[3 * a + q] = first ? scratch_f_[i + q] : 0.0;
        sl.m[3 * a + q] = first && own.m ? scratch_m_[i + q] : 0.0;
        if (!first) continue;
        nodes.f[i + q] += scratch_f_[i + q];
        scratch_f_[i + q] = 0.0;
        if (own.m) {
          nodes.m[i + q] += scratch_m_[i + q];
          scratch_m_[i + q] = 0.0;
        }
      }
    }
    next = e + 1;
  }
  if (c.end > next) c.block->compute(next, c.end, ctx, nodes, out);
}

void CrossSections::update(double time, const double* x) {
  time_ = time;
  for (std::size_t s = 0; s < sections_.size(); ++s) {
    const Section& sec = sections_[s];
    double c[3] = {0, 0, 0};
    for (int n : sec.nodes)
      for (int k = 0; k < 3; ++k) c[k] += x[3 * static_cast<std::size_t>(n) + k];
    for (double& v : c) v /= static_cast<double>(sec.nodes.size());
    double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
    for (const Term& t : sec.terms) {
      const Slot& sl = slots_[static_cast<std::size_t>(t.slot)];
      const int node = sl.block->conn[static_cast<std::size_t>(sl.local) * sl.block->npe + t.a];
      const double* xa = x + 3 * static_cast<std::size_t>(node);
      const double r[3] = {xa[0] - c[0], xa[1] - c[1], xa[2] - c[2]};
      const double* f = &sl.f[3 * static_cast<std::size_t>(t.a)];
      const double* m = &sl.m[3 * static_cast<std::size_t>(t.a)];
      // F = -sum f_e^a, M = -sum (x_a - c) x f_e^a + m_e^a
      F[0] -= f[0], F[1] -= f[1], F[2] -= f[2];
      M[0] -= r[1] * f[2] - r[2] * f[1] + m[0];
      M[1] -= r[2] * f[0] - r[0] * f[2] + m[1];
      M[2] -= r[0] * f[1] - r[1] * f[0] + m[2];
    }
    for (int k = 0; k < 3; ++k) {
      force_[3 * s + k] = F[k];
      moment_[3 * s + k] = M[k];
      centroid_[3 * s + k] = c[k];
    }
  }
}

}  // namespace hbm
