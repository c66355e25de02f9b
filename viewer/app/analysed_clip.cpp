#include "app/analysed_clip.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/gait_prediction.h"
#include "mocap/asf_reader.h"
#include "mocap/clip_file.h"

namespace tdbn::viewer {
namespace {

// The ghost's colour by the recognised gait (then the Gait panel's palette order).
constexpr std::array<float, 3> kGaitColours[] = {
    {0.18f, 0.45f, 0.75f}, {0.90f, 0.55f, 0.10f}, {0.20f, 0.62f, 0.25f}, {0.55f, 0.38f, 0.72f}};

// Why `path` cannot be read as a clip (or, with `what` "skeleton", as its ASF), or "" when it can
// be tried.
std::string file_problem(const std::string& path, const char* what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (path.empty()) return std::string("no ") + what + " file given";
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) return path + ": no such file";
    if (fs::is_directory(status)) return path + " is a folder, not a " + what + " file";
    return "";
}

// Analyses `observed` (the clip through `model`) into `clip`.
void adopt(AnalysedClip& clip, const GaitModel& model, ObservedClip observed) {
    clip.model = &model;
    clip.observed = std::move(observed);
    clip.analysis = gait_analyse(model, clip.observed, GaitAnalysisOptions{});
    clip.predicted = predicted_frames(model, clip.observed, clip.analysis.gait);
}

}  // namespace

std::array<float, 3> clip_gait_colour(int gait) { return kGaitColours[std::max(gait, 0) % 4]; }

Result<AnalysedClip> analysed_clip_open(const std::string& clip, const std::string& asf,
                                        const GaitModel& model) {
    if (const std::string problem = file_problem(clip, "clip"); !problem.empty())
        return Error{problem};
    if (const std::string problem = asf.empty() ? "" : file_problem(asf, "skeleton");
        !problem.empty())
        return Error{problem};
    AnalysedClip out;
    out.file = clip;
    out.asf = asf;
    out.skeleton = model.skeleton;
    if (!asf.empty()) {
        auto s = asf_read(asf);
        if (!s) return s.error();
        out.skeleton = std::move(s).value();
    }
    auto motion = clip_read(clip, out.skeleton);
    if (!motion) return motion.error();
    out.motion = std::move(motion).value();
    auto observed = clip_observe(model, out.skeleton, out.motion, clip);
    if (!observed) return observed.error();
    adopt(out, model, std::move(observed).value());
    return out;
}

bool analysed_clip_reanalyse(AnalysedClip& clip, const GaitModel& model) {
    auto observed = clip_observe(model, clip.skeleton, clip.motion, clip.file);
    if (!observed) return false;
    adopt(clip, model, std::move(observed).value());
    return true;
}

void clip_view_fill(const AnalysedClip* clip, const std::string& model_label, ClipView& view) {
    view.loaded = clip != nullptr;
    if (!clip) return;
    const GaitModel& m = *clip->model;
    const GaitAnalysis& a = clip->analysis;
    view.name = clip->file.substr(clip->file.find_last_of('/') + 1);
    view.model_label = model_label;
    view.gaits = m.gaits.names;
    view.styles = m.styles.names;
    view.learned_turn = !clip->observed.turn_rate.empty();
    view.warnings = clip->observed.warnings;
    view.frames = clip->motion.frame_count();
    view.fps = clip->motion.fps;
    view.duration = clip->motion.duration_seconds();
    view.steps = a.steps();
    view.step_rate = a.step_rate;
    view.first_step = a.first_step;
    view.latency_steps = a.latency_steps;
    view.mean_error = static_cast<float>(a.mean_prediction_error());
    const int gaits = std::min(static_cast<int>(a.posterior.rows()), kMaxGaits);
    for (int g = 0; g < kMaxGaits; ++g)
        view.gait_colours[static_cast<std::size_t>(g)] = kGaitColours[g % 4];
    const auto steps = static_cast<std::size_t>(a.steps());
    view.timeline.assign(steps, {});
    view.recognised.assign(a.gait.begin(), a.gait.end());
    view.novelty.assign(steps, 0.0f);
    view.max_error = 0;
    for (std::size_t s = 0; s < steps; ++s) {
        if (a.gait[s] < 0) continue;
        for (int g = 0; g < gaits; ++g)
            view.timeline[s][static_cast<std::size_t>(g)] =
                static_cast<float>(a.posterior(g, static_cast<Eigen::Index>(s)));
        const double e = a.prediction_error[s];
        view.novelty[s] = std::isfinite(e) ? static_cast<float>(e) : 0.0f;
        view.max_error = std::max(view.max_error, view.novelty[s]);
    }
    view.switches.clear();
    for (const GaitSwitch& w : a.switches) view.switches.push_back(w.step);
}

}  // namespace tdbn::viewer
