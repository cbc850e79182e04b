#pragma once
// hbm post's head_excursion criterion on a run (post/post_eval calls it): the head point's and the
// reference's positions read from history.h5 (/nodout coordinates or /rbdout position, and the
// reference body's /rbdout rotation when the frame turns with it), put on the head's time axis and
// passed to hbm::head_excursion (post/injury_criteria.hpp). docs/theory/injury-criteria.md.

#include <filesystem>

#include "post/post_eval.hpp"

namespace hbm::post {

/// Fills r's times, extra (forward, lateral, vertical, resultant peaks in the report unit and
/// their times t_forward ... in s) and curves (the four components over time, divided by
/// `report_factor`), and returns the chosen component's peak in m.
double evaluate_head_excursion(const CriterionConfig& c, const RunRef& run, const RunUnits& units, double report_factor,
                               CriterionResult& r);

}  // namespace hbm::post
