// How the analysis defaults (rollout length k, evidence scale, switching probability) were
// chosen: on the reference TRAINING split alone, never on the held-out clips the other tests and
// the report judge. Leave one pair out: for each i, a model (original, seed 1, the reference
// configuration) is trained without walk 35_0(i+1) and the i-th run, and analyses those two
// clips alone and spliced both ways at the first clip's middle frame, each also played 10 %
// slower and faster (another person's cadence). Score of a setting: the share of model steps
// recognised correctly over all of these, after the first 10 steps of each clip. A setting is
// eligible when every splice's switch is detected within 15 steps of the join; the chosen one
// has the best mean score over its 3 x 3 neighbourhood in the (scale, switching probability)
// grid (interior cells only: a plateau, not a lucky cell); ties go to the shorter rollout (less
// latency). The test fails when the defaults in analysis/gait_analysis.h are not that setting.
// It prints the whole grid, so the figures behind the choice can be read with
//   ./build/tests/test_analysis_selection
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "analysis/clip_splice.h"
#include "analysis/gait_analysis.h"
#include "analysis/switching_filter.h"
#include "gait/gait_training.h"
#include "mocap/motion_convert.h"
#include "test_support.h"

using namespace tdbn;

namespace {

// One clip the selection scores: its evidence under each rollout length and its true gaits.
struct ScoredClip {
    std::vector<GaitEvidence> evidence;  // per rollout length
    std::vector<int> truth;
    int join_step = -1, to = 0;  // splices: where the gait changes, and to what
};

const std::vector<int> kRollouts = {1, 2, 3, 5, 10, 20};
const std::vector<double> kScales = {10, 20, 50, 100, 200, 500, 1000, 2000};
const std::vector<double> kSwitch = {1e-5, 1e-4, 1e-3, 1e-2, 1e-1};

// `m` played `speed` times as fast, at the same frame rate.
Motion played_at(const Skeleton& s, const Motion& m, double speed) {
    Motion out = motion_resample(s, m, m.fps / speed);
    out.fps = m.fps;
    return out;
}

void add_clip(std::vector<ScoredClip>& out, const GaitModel& model, const Motion& m, int join_frame,
              int first, int second) {
    const ObservedClip obs = clip_observe_model_motion(model, m);
    ScoredClip c;
    const int step = model.network.top.frame_step;
    for (int s = 0; s < obs.steps(); ++s) c.truth.push_back(s * step < join_frame ? first : second);
    if (first != second) c.join_step = splice_step(join_frame, step), c.to = second;
    for (int k : kRollouts) {
        GaitAnalysisOptions o;
        o.rollout_steps = k;
        c.evidence.push_back(gait_analyse(model, obs, o).evidence);
    }
    out.push_back(std::move(c));
}

// Score (share right) and worst switch delay of one setting; 1e9 when a switch is missed.
std::pair<double, double> score(const std::vector<ScoredClip>& clips, std::size_t k, double scale,
                                double rho) {
    int right = 0, n = 0;
    double worst = 0;
    for (const ScoredClip& c : clips) {
        const Eigen::MatrixXd post = switching_filter(-scale * c.evidence[k].rollout_error, rho);
        std::vector<int> labels(c.truth.size(), -1);
        for (Eigen::Index s = c.evidence[k].history; s < post.cols(); ++s)
            post.col(s).maxCoeff(&labels[static_cast<std::size_t>(s)]);
        for (std::size_t s = 10; s < labels.size(); ++s) right += labels[s] == c.truth[s], ++n;
        if (c.join_step >= 0) {
            const int d = switch_detection_delay(labels, c.join_step, c.to);
            worst = std::max(worst, d == kSwitchNotDetected ? 1e9 : std::abs(d));
        }
    }
    return {static_cast<double>(right) / n, worst};
}

}  // namespace

TEST_CASE("the analysis defaults are the best setting on the training split, leave one pair out") {
    const auto cmu = test::cmu_dir();
    if (!cmu) {
        MESSAGE("CMU data not found; skipped");
        return;
    }
    const std::string dir = *cmu + "/35";
    const GaitConfig reference;
    std::vector<ScoredClip> clips;
    const auto& walks = reference.data.gaits[0].clips;
    const auto& runs = reference.data.gaits[1].clips;
    REQUIRE(walks.size() == runs.size());
    for (std::size_t i = 0; i < walks.size(); ++i) {
        GaitConfig cfg = reference;
        cfg.data.gaits[0].clips.erase(cfg.data.gaits[0].clips.begin() +
                                      static_cast<std::ptrdiff_t>(i));
        cfg.data.gaits[1].clips.erase(cfg.data.gaits[1].clips.begin() +
                                      static_cast<std::ptrdiff_t>(i));
        auto set = training_set_load(dir, cfg);
        REQUIRE(set.ok());
        auto model = gait_train(set.value(), cfg, Variant::kOriginal, 1, 2, {}, nullptr);
        REQUIRE(model.ok());
        auto held = held_out_load(
            dir,
            [&] {
                GaitConfig c = reference;
                c.data.gaits[0].held_out = {walks[i]};
                c.data.gaits[1].held_out = {runs[i]};
                return c;
            }(),
            set.value().skeleton);
        REQUIRE(held.ok());
        const Skeleton& skel = set.value().skeleton;
        for (double speed : {0.9, 1.0, 1.1}) {
            const Motion w = played_at(skel, held.value().motions[0], speed),
                         r = played_at(skel, held.value().motions[1], speed);
            add_clip(clips, model.value(), w, w.frame_count(), 0, 0);
            add_clip(clips, model.value(), r, r.frame_count(), 1, 1);
            add_clip(clips, model.value(), motion_splice(w, w.frame_count() / 2, r),
                     w.frame_count() / 2, 0, 1);
            add_clip(clips, model.value(), motion_splice(r, r.frame_count() / 2, w),
                     r.frame_count() / 2, 1, 0);
        }
    }
    const int ns = static_cast<int>(kScales.size()), nr = static_cast<int>(kSwitch.size());
    double best = -1;
    GaitAnalysisOptions chosen;
    for (std::size_t k = 0; k < kRollouts.size(); ++k) {
        std::vector<double> acc(static_cast<std::size_t>(ns * nr)), worst(acc.size());
        std::printf(
            "k = %d: share of steps right (* a switch detected more than 15 steps from the join)\n "
            " scale \\ r",
            kRollouts[k]);
        for (double r : kSwitch) std::printf("  %7.0e", r);
        std::printf("\n");
        for (int a = 0; a < ns; ++a) {
            std::printf("  %9g", kScales[static_cast<std::size_t>(a)]);
            for (int b = 0; b < nr; ++b) {
                const auto [share, delay] = score(clips, k, kScales[static_cast<std::size_t>(a)],
                                                  kSwitch[static_cast<std::size_t>(b)]);
                acc[static_cast<std::size_t>(a * nr + b)] = share;
                worst[static_cast<std::size_t>(a * nr + b)] = delay;
                std::printf("  %.4f%s", share, delay > 15 ? "*" : " ");
            }
            std::printf("\n");
        }
        for (int a = 1; a + 1 < ns; ++a)
            for (int b = 1; b + 1 < nr; ++b) {
                if (worst[static_cast<std::size_t>(a * nr + b)] > 15) continue;
                double sum = 0;
                for (int da = -1; da <= 1; ++da)
                    for (int db = -1; db <= 1; ++db)
                        sum += acc[static_cast<std::size_t>((a + da) * nr + b + db)];
                if (sum / 9 > best + 1e-12) {
                    best = sum / 9;
                    chosen.rollout_steps = kRollouts[k];
                    chosen.evidence_scale = kScales[static_cast<std::size_t>(a)];
                    chosen.switch_probability = kSwitch[static_cast<std::size_t>(b)];
                }
            }
    }
    std::printf(
        "chosen: k = %d, evidence scale %g, switching probability %g (neighbourhood mean %.4f)\n",
        chosen.rollout_steps, chosen.evidence_scale, chosen.switch_probability, best);
    const GaitAnalysisOptions defaults;
    CHECK(defaults.rollout_steps == chosen.rollout_steps);
    CHECK(defaults.evidence_scale == chosen.evidence_scale);
    CHECK(defaults.switch_probability == chosen.switch_probability);
}
