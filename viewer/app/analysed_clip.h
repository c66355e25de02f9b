#pragma once
// A captured clip (an AMC with its ASF, or a BVH) read on its own skeleton and analysed by a gait
// model with the model itself (engine/analysis): the posterior of each gait per model step, the
// recognised gait, the one-step prediction error, and the model's one-step prediction of every
// step (analysis/gait_prediction.h). Computed for the whole clip at once (bench_analysis times
// it); with the default one-step evidence a step's posterior uses the clip up to that step only. No
// drawing: the clip player (app/clip_player.h) shows it.

#include <string>

#include "analysis/gait_analysis.h"
#include "core/result.h"
#include "ui/clip_view.h"

namespace tdbn::viewer {

struct AnalysedClip {
    std::string file, asf;             // as opened (asf empty: the model's skeleton)
    Skeleton skeleton;                 // the clip's own
    Motion motion;                     // at its own rate, on its own skeleton
    const GaitModel* model = nullptr;  // whose analysis this is (it must outlive the clip)
    ObservedClip observed;
    GaitAnalysis analysis;
    Motion predicted;  // on the model's skeleton, one frame per model step
};

// Reads `clip` (on `asf`, or on the model's skeleton when `asf` is empty; BVH files are converted
// to that skeleton's channels) and analyses it with `model`. Errors name the file and what was
// wrong (missing, a folder, unreadable, a channel the model needs).
Result<AnalysedClip> analysed_clip_open(const std::string& clip, const std::string& asf,
                                        const GaitModel& model);

// The same clip analysed by `model` instead; false, the clip unchanged, when it lacks a channel
// that model needs.
bool analysed_clip_reanalyse(AnalysedClip& clip, const GaitModel& model);

// The Clip panel's fields that change only when a clip is opened or analysed again (its name,
// rates, the whole timeline of posteriors, errors and switches), the analysis labelled
// `model_label`; with `clip` null, the panel's "no clip".
void clip_view_fill(const AnalysedClip* clip, const std::string& model_label, ClipView& view);

// The ghost's colour by the recognised gait `gait` (0 when none).
std::array<float, 3> clip_gait_colour(int gait);

}  // namespace tdbn::viewer
