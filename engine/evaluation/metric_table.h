#pragma once
// The named figures of every run of an experiment: one list of columns, from which runs.csv,
// summary.json and the report's tables are all written, so they cannot disagree. A column a
// kind of run does not measure is NaN there (empty in the CSV, null in the JSON).

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluation/experiment.h"

namespace tdbn {

struct RunMetric {
    std::string key;          // CSV header and JSON key, e.g. "smoothness_walk-run-walk_mean"
    std::string unit;         // "rad", "steps", "m/s", "s", "MB", "x", "" ...
    std::string description;  // one line, for the JSON's column list
    std::function<double(const RunResult&)> of;
};

// Every column, for the gaits and transitions of `results`.
std::vector<RunMetric> run_metrics(const ExperimentResults& results);

// The column called `key` (an assert if there is none: keys are the code's own).
const RunMetric& run_metric(const std::vector<RunMetric>& metrics, const std::string& key);

// Mean and sample SD over the values that were measured.
struct Stat {
    double mean = kNotMeasured, sd = 0;
    int n = 0;
};
Stat stat_over(const std::vector<double>& values);

// `metric` over the seeds of one kind of run (a variant in place, or with root motion).
Stat metric_stat(const ExperimentResults& results, const RunMetric& metric, Variant variant,
                 bool root_motion);

// runs.csv: kind, seed and every column, one row per run.
std::string runs_csv(const ExperimentResults& results, const std::vector<RunMetric>& metrics);
// table1.csv: the Table 1 channels of the forward test, one row per run and channel.
std::string table1_csv(const ExperimentResults& results);
// summary.json: command, configuration, data reference, the columns and every run.
nlohmann::json summary_json(const ExperimentResults& results,
                            const std::vector<RunMetric>& metrics);

}  // namespace tdbn
