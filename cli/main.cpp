// hbm: explicit finite elements for human body models.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "cli/commands.hpp"
#include "hbm/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hbm: explicit finite-element solver for human body models, belts and airbags"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print the version and exit");

  hbm::cli::SolveArgs solve;
  CLI::App* s = app.add_subcommand("solve", "run an LS-DYNA keyword deck");
  s->add_option("deck", solve.deck, "keyword deck (.k/.key/.dyn)")->required()->check(CLI::ExistingFile);
  s->add_option("--out,-o", solve.out, "output folder (states.h5, states.xdmf, history.h5, summary.json)");
  s->add_option("--threads,-t", solve.threads, "OpenMP threads (default: all)")->check(CLI::NonNegativeNumber);
  s->add_option("--end-time", solve.end_time, "end time replacing *CONTROL_TERMINATION ENDTIM (deck units)")
      ->check(CLI::PositiveNumber);
  s->add_flag("--strict", solve.strict, "unknown keywords are errors");
  s->add_flag("--quiet,-q", solve.quiet, "no progress line");

  hbm::cli::CheckArgs check;
  CLI::App* c = app.add_subcommand("check", "read and validate a deck, print a model summary");
  c->add_option("deck", check.deck, "keyword deck")->required()->check(CLI::ExistingFile);
  c->add_flag("--strict", check.strict, "unknown keywords are errors");

  hbm::cli::PostArgs post;
  CLI::App* p = app.add_subcommand("post", "injury criteria, ISO 18571 ratings, plots and an HTML report of runs");
  p->add_option("runs", post.runs, "run folder(s) of hbm solve (history.h5)")
      ->required()
      ->check(CLI::ExistingDirectory);
  p->add_option("--config,-c", post.config, "criteria configuration (JSON; default: peaks of every history channel)")
      ->check(CLI::ExistingFile);
  p->add_option("--out,-o", post.out, "output folder (default RUN/post, or RUN/post_compare)");
  p->add_flag("--compare", post.compare, "several runs on one plot and in one table");

  CLI11_PARSE(app, argc, argv);
  if (show_version) {
    std::printf("hbm %s\n", hbm::version_string);
    return 0;
  }
  if (s->parsed()) return hbm::cli::solve(solve);
  if (c->parsed()) return hbm::cli::check(check);
  if (p->parsed()) return hbm::cli::post(post);
  std::fputs(app.help().c_str(), stdout);
  return hbm::cli::kUsage;
}
