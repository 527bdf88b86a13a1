#ifndef VLPG_CORE_EVAL_EVAL_TABLES_H_
#define VLPG_CORE_EVAL_EVAL_TABLES_H_

#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/eval/mean_interval.h"

namespace vlpg {

// Markdown tables of an evaluation (paper Sec. V). Methods are columns (or rows) in
// ordered_methods() order with method_display_name() headers, objects in ordered_objects()
// order. Every function returns "" for no records.

// "0.85 ± 0.04" with 'decimals' digits; just the mean when there is no interval.
std::string format_interval(const MeanInterval& value, int decimals);

// Paper Table I: the mean pixel error per object and method over the episodes with a detection
// at the end pose, rounded to whole pixels; "-" where the object was never detected.
std::string pixel_error_table(const std::vector<EpisodeRecord>& records);

// Paper Table II: the mean angular error (degrees, two decimals) per object and method over the
// successful episodes, "-" where none succeeded; the last row is each method's SAE with its 95%
// interval over seeds.
std::string angular_error_table(const std::vector<EpisodeRecord>& records);

// One row per method: episodes, seeds, SAE and success rate with 95% intervals over seeds, mean
// path length, simulated time, replans and clusters tried.
std::string summary_table(const std::vector<EpisodeRecord>& records);

// SAE with its 95% interval per perturbation (rows) and method (columns); "-" where a
// perturbation was not run with a method.
std::string perturbation_table(const std::vector<EpisodeRecord>& records);

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_EVAL_TABLES_H_
