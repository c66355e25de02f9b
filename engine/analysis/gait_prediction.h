#pragma once
// The model's one-step prediction of a captured clip, as skeleton frames: what the model expects
// each step to look like from the observed steps before it, for showing beside the capture where
// the model disagrees with the data. At step s >= H (the model's history), under gait g_s's
// command:
//   q_s = sigmoid((b + A [o_{s-H}; ...; o_{s-1}] + W y_{g_s}) / T)   (mean field, generation
//   temperature)
// decoded per part (E[v | q]) and de-normalised into the channels the model reads; every other
// channel (root translation, channels the model does not model, root-motion features) is the
// observed frame's. Steps before H, or without a gait, are the observed frames.

#include <vector>

#include "analysis/clip_observation.h"

namespace tdbn {

// One frame per model step (clip.frames' layout and rate); `gait[s]`: the command of step s
// (e.g. the recognised gait, analysis/gait_analysis.h), -1 for none; `style[s]` its style (0 when
// not given).
Motion predicted_frames(const GaitModel& model, const ObservedClip& clip,
                        const std::vector<int>& gait, const std::vector<int>& style = {});

}  // namespace tdbn
