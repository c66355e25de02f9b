#pragma once
// A gait recogniser for a trained model, for the tools that name the gait of what they show
// (the viewer, the analysis): fitted on the model's own training clips when `data_dir` holds
// them (as its configuration names them), else on the model's own steady generation of each
// gait. The window comes from the clips' cadence either way (metrics/gait_cycles.h).

#include <string>

#include "gait/gait_model.h"
#include "metrics/gait_recogniser.h"

namespace tdbn {

struct ModelRecogniser {
    GaitRecogniser recogniser;
    std::string source;  // what it was fitted on, for display
};

Result<ModelRecogniser> model_recogniser_fit(const GaitModel& model, const std::string& data_dir);

}  // namespace tdbn
