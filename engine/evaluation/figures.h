#pragma once
// What the experiment's figures show, as plain data (series of numbers, titles, axis labels,
// where each chart sits), so that the engine says what is plotted and a renderer outside it
// (cli/report, which links a PNG encoder) draws it. Figure 5, the contact sheet, is drawn by
// tdbn-viewer and is not here.

#include <string>
#include <vector>

#include "evaluation/experiment.h"

namespace tdbn {

struct SeriesData {
    std::string name;
    int colour = 0;  // 0..3: the variants original, R, S, R+S
    std::vector<double> x, y;
};

struct ChartData {
    std::string title, x_label, y_label;
    std::vector<SeriesData> series;
    std::vector<double> markers;  // x positions of vertical dashed lines (command changes)
    bool log_y = false;
    int x = 0, y = 0, width = 0, height = 0;  // where in the figure, pixels
};

struct FigureData {
    std::string file;     // e.g. "fig6_rbm_training.png"
    std::string caption;  // for the report
    int width = 0, height = 0;
    std::string heading;  // text across the top, or empty
    std::vector<ChartData> charts;
};

// Figures 6 to 8 of the paper and the Table 1 channels per variant, from seed 1 of each variant.
std::vector<FigureData> experiment_figures(const ExperimentResults& results);

}  // namespace tdbn
