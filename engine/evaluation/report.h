#pragma once
// The experiment's report: report.md with the paper's tables beside ours (the paper's columns
// only when the data is the paper's), runs.csv, table1.csv, summary.json, config.json and the
// per-epoch curves, all from one ExperimentResults and one metric table (metric_table.h). The
// figures are PNG files made by the caller (evaluation/figures.h says what they show); the
// report names each and says why any is missing.

#include <string>
#include <vector>

#include "core/result.h"
#include "evaluation/experiment.h"

namespace tdbn {

// A figure the report shows: its file (in the output folder), a caption, and why it is
// missing when it could not be made (empty when it was).
struct ReportFigure {
    std::string file, caption, missing;
};

// report.md as text.
std::string experiment_report_markdown(const ExperimentResults& results,
                                       const std::vector<ReportFigure>& figures);

// Writes every file of the report into results.options.out (each atomically).
Status experiment_write_report(const ExperimentResults& results,
                               const std::vector<ReportFigure>& figures);

}  // namespace tdbn
