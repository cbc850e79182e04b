#include <fmt/format.h>

#include <cstdio>

#include "cli/commands.hpp"
#include "cli/deck_loading.hpp"
#include "solver/run.hpp"
#include "solver/simulation.hpp"

namespace hbm::cli {

int solve(const SolveArgs& args) {
  auto model = load_deck(args.deck, args.strict);
  if (!model) return kBadInput;
  if (args.end_time > 0.0) model->control.end_time = args.end_time;
  RunOptions opt;
  opt.out_dir = args.out;
  opt.threads = args.threads;
  opt.progress = !args.quiet;
  opt.deck = args.deck;
  RunSummary s;
  try {
    s = run_simulation(*model, opt);
  } catch (const SetupError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kRunError;
  }
  const GlstatSample& g = s.final_energies;
  fmt::print("{} termination at t = {:.6g} after {} cycles ({} elements, {:.3g} s wall, {:.1f} ns/element-cycle, {} threads)\n",
             s.termination, s.end_time, s.cycles, s.elements, s.wall_seconds, s.ns_per_element_cycle, s.threads);
  fmt::print("energies: kinetic {:.6g}  internal {:.6g}  hourglass {:.6g}  damping {:.6g}  external work {:.6g}  ratio {:.6f}\n",
             g.kinetic_energy, g.internal_energy, g.hourglass_energy, g.damping_energy, g.external_work, g.energy_ratio);
  if (g.added_mass > 0) fmt::print("mass scaling added {:.6g}\n", g.added_mass);
  fmt::print("results in {}\n", args.out);
  if (s.termination != "normal") {
    std::fprintf(stderr, "error: %s\n", s.error_message.c_str());
    return kRunError;
  }
  return kOk;
}

}  // namespace hbm::cli
