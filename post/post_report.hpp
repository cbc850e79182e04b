#pragma once
// Output of hbm post: results.json, results.csv, plots/*.svg and *.png and a self-contained
// report.html (tables + the same SVG plots inline). Everything is written into a
// temporary folder beside the output folder and renamed into place at the end, so an
// error leaves no partial report (docs/user-guide.md, "hbm post").

#include <filesystem>
#include <vector>

#include "post/post_eval.hpp"

namespace hbm::post {

/// Writes the outputs into `out`. An existing `out` is replaced only when it is empty or
/// an earlier hbm post output (it has results.json); otherwise std::invalid_argument.
/// Returns the number of plots written.
std::size_t write_post_outputs(const std::filesystem::path& out, const std::vector<RunRef>& runs,
                               const PostConfig& config, const std::vector<CriterionResult>& results);

}  // namespace hbm::post
