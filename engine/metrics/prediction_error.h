#pragma once
// How well a trained model predicts captured motion it was not trained on: the temporal layer's
// one-step prediction error (MSE per unit, at the generation temperature) on the clips'
// layer-1 features, each clip under its own gait's command.

#include "gait/gait_model.h"
#include "mocap/motion.h"

namespace tdbn {

// `motions` at the training rate; `gaits[i]` the gait index of motion i and `styles[i]` its style
// (style 0 when not given). Fails when no clip is longer than the model's history span.
Result<double> heldout_prediction_error(const GaitModel& model, const std::vector<Motion>& motions,
                                        const std::vector<int>& gaits,
                                        const std::vector<int>& styles = {});

}  // namespace tdbn
