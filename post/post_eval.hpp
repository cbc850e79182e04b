#pragma once
// Evaluation of the criteria of a PostConfig on one or more runs (hbm post):
// channels read and filtered, the criterion computed (post/injury_criteria), rIRV,
// ISO/TS 18571 rating against a test curve and corridor fraction (post/iso18571).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "post/iso18571.hpp"
#include "post/post_config.hpp"

namespace hbm::post {

/// A curve to plot, in the plot's unit (x in ms).
struct PlotCurve {
  std::string label;
  std::vector<double> t_ms, y;
  enum class Kind { run, test, corridor } kind = Kind::run;
};

/// One criterion on one run.
struct CriterionResult {
  std::size_t index = 0;  ///< position of the criterion in the config
  std::string run;        ///< run label
  std::string name, criterion;
  double value = 0;  ///< in `unit`
  std::string unit;
  std::vector<double> times;  ///< s: the peak's time, or the window / interval (t1, t2)
  std::optional<double> rirv;
  std::optional<Iso18571Result> rating;
  std::optional<double> corridor_fraction;
  std::vector<std::pair<std::string, double>> extra;  ///< further values (Nij modes ...)
  std::string plot_unit;                              ///< unit of the plotted curves
  std::string plot_quantity;                          ///< what they measure (axis label)
  std::vector<PlotCurve> curves;                      ///< the criterion's signal (and the test / corridor)
};

/// A run and the label it gets in tables and legends.
struct RunRef {
  std::filesystem::path dir;
  std::string label;
};

/// Every criterion of `config` on every run, in config order, run after run within a criterion.
/// Throws std::invalid_argument naming the criterion's config key and the cause.
std::vector<CriterionResult> evaluate(const PostConfig& config, const std::vector<RunRef>& runs);

}  // namespace hbm::post
