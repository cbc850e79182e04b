#pragma once
// The hbm sub-commands; each returns the process exit status.

#include <string>
#include <vector>

namespace hbm::cli {

/// Exit codes: 0 success, 1 usage, 2 bad input (deck or set-up), 3 the run ended in error.
enum ExitCode { kOk = 0, kUsage = 1, kBadInput = 2, kRunError = 3 };

struct SolveArgs {
  std::string deck, out = "hbm_out";
  int threads = 0;
  double end_time = 0.0;  ///< > 0: replaces *CONTROL_TERMINATION ENDTIM (a shortened run of a deck)
  bool strict = false, quiet = false;
};
int solve(const SolveArgs& args);

struct CheckArgs {
  std::string deck;
  bool strict = false;
};
int check(const CheckArgs& args);

struct PostArgs {
  std::vector<std::string> runs;
  std::string config, out;
  bool compare = false;
};
/// hbm post (cli/post_command.cpp): criteria of a config on one or more runs -> results, plots, report.
int post(const PostArgs& args);

}  // namespace hbm::cli
