// Benchmark: gait analysis of a one-minute clip (7200 frames at 120 fps, 2400 model steps) on one
// core with a bundled model: the clip as the model sees it (channel matching, floor fit, features,
// layer-1 encoding) and the analysis (rollouts, switching prior, switch points), the best of 5
// runs; also with longer rollouts, for their cost. The clip is the held-out clips of subject 35
// end to end when the CMU data is there, else the model's own generated walk and run. Prints JSON.
//   ./build/bench/bench_analysis [MODEL.tdbn] [CMU_DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "analysis/clip_splice.h"
#include "analysis/gait_analysis.h"
#include "gait/gait_training.h"
#include "mocap/motion_convert.h"
#include "synthesis/gait_generator.h"

using namespace tdbn;

namespace {

constexpr int kFrames = 7200;

// One minute of motion on the model's skeleton at its training rate.
Motion minute_clip(const GaitModel& m, const std::string& cmu, std::string& source) {
    Motion out;
    out.fps = m.fps;
    auto held = held_out_load(cmu + "/35", GaitConfig{}, m.skeleton);
    std::vector<Motion> parts;
    if (held && held.value().size() > 0) {
        parts = held.value().motions;
        source = "the held-out clips of " + cmu + "/35, end to end";
    } else {
        std::vector<GaitCommand> commands(kFrames / m.network.top.frame_step + 1);
        for (std::size_t t = 0; t < commands.size(); ++t)
            commands[t] = GaitCommand::single(static_cast<int>(t / 150) % 2);
        parts = {motion_resample(m.skeleton, generate_motion(m, commands), m.fps)};
        source = "the model's own generated walk and run";
    }
    out.values.resize(m.skeleton.channel_count(), 0);
    while (out.frame_count() < kFrames)
        for (const Motion& p : parts) out = motion_splice(out, out.frame_count(), p);
    out.values.conservativeResize(Eigen::NoChange, kFrames);
    return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    const std::string path =
        argc > 1 ? argv[1] : std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn";
    const std::string cmu = argc > 2 ? argv[2] : TDBN_CMU_DIR_DEFAULT;
    auto model = gait_model_load(path);
    if (!model) {
        std::fprintf(stderr, "%s\n", model.error().message.c_str());
        return 1;
    }
    const GaitModel& m = model.value();
    std::string source;
    const Motion clip = minute_clip(m, cmu, source);
    std::printf(
        "{\n  \"benchmark\": \"gait_analysis\",\n  \"model\": \"%s\",\n  \"clip\": \"%s\",\n  "
        "\"frames\": %d,\n  "
        "\"clip_seconds\": %.1f,\n"
        "  \"threads\": 1,\n  \"runs\": [",
        path.c_str(), source.c_str(), clip.frame_count(), clip.duration_seconds());
    const GaitAnalysisOptions defaults;
    bool first = true;
    for (int k : {defaults.rollout_steps, 10, 20}) {
        GaitAnalysisOptions o = defaults;
        o.rollout_steps = k;
        double best_observe = 1e9, best_analyse = 1e9;
        int steps = 0, switches = 0;
        for (int run = 0; run < 5; ++run) {
            auto t0 = std::chrono::steady_clock::now();
            auto observed = clip_observe(m, m.skeleton, clip, "minute");
            if (!observed) {
                std::fprintf(stderr, "%s\n", observed.error().message.c_str());
                return 1;
            }
            best_observe = std::min(best_observe, seconds_since(t0));
            t0 = std::chrono::steady_clock::now();
            const GaitAnalysis a = gait_analyse(m, observed.value(), o);
            best_analyse = std::min(best_analyse, seconds_since(t0));
            steps = a.steps();
            switches = static_cast<int>(a.switches.size());
        }
        const double total = best_observe + best_analyse;
        std::printf(
            "%s\n    {\"rollout_steps\": %d, \"default\": %s, \"model_steps\": %d, "
            "\"observe_seconds\": %.4f, "
            "\"analyse_seconds\": %.4f, "
            "\"total_seconds\": %.4f, \"times_real_time\": %.0f, \"switches\": %d}",
            first ? "" : ",", k, k == defaults.rollout_steps ? "true" : "false", steps,
            best_observe, best_analyse, total, clip.duration_seconds() / total, switches);
        first = false;
    }
    std::printf("\n  ]\n}\n");
    return 0;
}
