#pragma once
// The analysis figures of the experiment's report: how well a recogniser names the gaits of the
// held-out clips, and how soon it sees a change of gait in spliced clips: every held-out clip
// joined at its middle frame to every held-out clip of another gait (so the reference split gives
// each of 8 walks then 35_23, and 35_23 then each walk). For the model itself
// (analysis/gait_analysis.h, its defaults) and for the nearest-centroid recogniser beside it.

#include <limits>

#include "gait/gait_training.h"
#include "metrics/gait_recogniser.h"

namespace tdbn {

struct RecognitionFigures {
    double accuracy =
        std::numeric_limits<double>::quiet_NaN();  // share of held-out steps right (see below)
    double delay_mean =
        std::numeric_limits<double>::quiet_NaN();  // |steps| from the join to the detected switch
    double delay_max = std::numeric_limits<double>::quiet_NaN();
    int splices = 0,
        missed = 0;  // spliced clips, and those where no switch into the new gait was detected
};

// The model's analysis: accuracy over the model steps after the first 10 of each clip.
RecognitionFigures model_recognition_figures(const GaitModel& model, const ClipSet& held_out);

// A nearest-centroid recogniser's, on the clips at `step_rate`: accuracy over the steps after the
// first 10 of each clip at which it names a gait (once its window is full).
RecognitionFigures centroid_recognition_figures(const GaitRecogniser& recogniser,
                                                const Skeleton& skeleton, const ClipSet& held_out,
                                                double step_rate);

}  // namespace tdbn
