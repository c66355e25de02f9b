#pragma once
// The experiment on data with styles or a learned turn (issue 24): cell by cell (a gait in a
// style), the cadence and ground speed the model generates against its training clips', how the
// model's own analysis (analysis/gait_analysis.h) reads its generated motion and the held-out
// clips on each axis (confusion matrices), and the heading rate it achieves when asked to turn.

#include <string>
#include <vector>

#include "evaluation/turn_response.h"
#include "gait/gait_training.h"

namespace tdbn {

// Shares by row: share[truth][read], each row summing to 1 (empty rows: no steps of that truth).
struct Confusion {
    std::vector<std::vector<double>> share;
    std::vector<int> steps;  // per truth
};

// A gait in a style (style 0 when there are none).
struct StyleCell {
    int gait = 0, style = 0;
    int clips = 0;                           // training clips of the cell
    double data_stride = 0, data_speed = 0;  // theirs: mean stride period over the clips with
                                             // one (model steps; -1: none), path m/s
    double stride = 0, speed = 0;  // generated, 300 steps after 100, placed (stride NaN: none)
    double gait_share = 0, style_share = 0;  // of those steps, read as the commanded gait / style
};

struct StyleFigures {
    std::vector<StyleCell> cells;  // one per data cell, in its order (NaN where not measured)
    Confusion heldout_gait, heldout_style, generated_gait, generated_style;
    std::vector<TurnTrial>
        turns;  // first gait and style, asked kExperimentTurnRates (learned turn)
};

// The turn rates the experiment asks, degrees per second (the 0, 30, 60, 90, mirrored).
inline const std::vector<double> kExperimentTurnRates = {-90, -60, -30, 0, 30, 60, 90};

// Gait `gait` in style `style` as command scripts name it: "walk+exhausted", or "walk" for a
// model without styles.
std::string style_cell_name(const GaitModel& model, int gait, int style);

// Whether the experiment measures these figures for `config`: it has styles or a learned turn.
bool style_figures_apply(const GaitConfig& config);

// The cells of `training` at `step_rate` with their data side (clips, stride, speed) filled.
std::vector<StyleCell> style_cells_of_data(const Skeleton& skeleton, const ClipSet& training,
                                           int gaits, int styles, double step_rate);

// Everything above for `model`, on the cells `data_cells` (style_cells_of_data) and the
// held-out clips (none: empty held-out matrices).
StyleFigures style_figures(const GaitModel& model, const std::vector<StyleCell>& data_cells,
                           const ClipSet& held_out);

// Metres per second along the root's path (turning clips count what they walk), frames `begin`
// on; 0 without a translating root.
double path_speed(const Skeleton& skeleton, const Motion& motion, int begin);

}  // namespace tdbn
