// hbm post: injury criteria, ratings, plots and a report from runs (docs/user-guide.md, "hbm post").
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <stdexcept>

#include "cli/commands.hpp"
#include "post/post_config.hpp"
#include "post/post_eval.hpp"
#include "post/post_report.hpp"

namespace hbm::cli {

namespace fs = std::filesystem;

int post(const PostArgs& args) {
  try {
    if (args.runs.size() > 1 && !args.compare)
      throw std::invalid_argument(
          fmt::format("{} runs given: add --compare to put them on one plot", args.runs.size()));
    std::vector<post::RunRef> runs;
    for (const std::string& r : args.runs) {
      const fs::path dir = fs::path(r).lexically_normal();
      if (!fs::is_directory(dir)) throw std::invalid_argument(fmt::format("run {}: not a folder", r));
      std::string label = (dir.filename().empty() ? dir.parent_path() : dir).filename().string();
      for (const auto& other : runs)
        if (other.label == label) label = dir.string();  // two runs named alike: the full path tells them apart
      runs.push_back({dir, label});
    }
    const post::PostConfig config =
        args.config.empty() ? post::default_post_config(runs.front().dir) : post::read_post_config(args.config);
    const auto results = post::evaluate(config, runs);
    const fs::path out =
        args.out.empty() ? runs.front().dir / (args.compare ? "post_compare" : "post") : fs::path(args.out);
    const std::size_t plots = post::write_post_outputs(out, runs, config, results);
    for (const auto& r : results)
      fmt::print("{:<24} {:<24} {:<14} {:>12.6g} {}\n", r.run, r.name, r.criterion, r.value, r.unit);
    fmt::print("wrote {} results and {} plots to {}\n", results.size(), plots, out.string());
    return kOk;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hbm post: error: {}\n", e.what());
    return kBadInput;
  }
}

}  // namespace hbm::cli
