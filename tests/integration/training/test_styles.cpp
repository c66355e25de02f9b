// Styles and a learned turn, trained on synthetic clips and judged with the lab: a model of two
// gaits in two styles whose style changes the swings' amplitude, made to move in each style on
// command and told apart, gait and style, by the analysis and the experiment's figures; and a
// data set turning at known rates, steered by the turn input and measured by turn_response.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "analysis/gait_analysis.h"
#include "evaluation/style_figures.h"
#include "evaluation/turn_response.h"
#include "gait/gait_training.h"
#include "metrics/gait_cycles.h"
#include "support/styled_set.h"
#include "support/synthetic_body.h"
#include "synthesis/gait_generator.h"

using namespace tdbn;
using namespace tdbn::test;
using tdbn::test::GaitShape;
using tdbn::test::hip_swing;
using tdbn::test::synthetic_body;
using tdbn::test::synthetic_clip;

namespace {

double mean_elbow(const Skeleton& s, const Motion& m) {
    return m.values.row(s.find_channel("lradius.RX")).mean();
}

}  // namespace

TEST_CASE("two gaits in two styles: each style generated on command and recognised") {
    const Skeleton s = synthetic_body();
    const StyledSet data = styled_set(s);
    auto model = gait_train(data.set, data.config, Variant::kOriginal, 1, 2, nullptr, nullptr);
    REQUIRE_MESSAGE(model.ok(), (model.ok() ? "" : model.error().message));
    const GaitModel& m = model.value();
    CHECK(m.network.top.control_channels == 2);  // one gait channel, one style channel
    CHECK(m.network.top.W.cols() == 2 * data.config.model.label_units);
    // The styles survive the model file, which says it has them (format 4).
    const ModelFileContents file = gait_model_to_file(m);
    CHECK(file.version == 4);
    auto back =
        gait_model_from_file(model_file_decode(model_file_encode(file), "mem").value(), "mem");
    REQUIRE_MESSAGE(back.ok(), (back.ok() ? "" : back.error().message));
    CHECK(back.value().styles.names == std::vector<std::string>{"calm", "big"});
    CHECK(back.value().network.top.W == m.network.top.W);

    // On command: the big style swings wider and bends the elbows more, at the same cadence, in
    // both gaits. (The mean-field model swings wider than its data in every style, so the swing is
    // compared between the styles, and the elbow's bend, a posture, against the data's change.)
    for (int g = 0; g < 2; ++g) {
        double amplitude[2], period[2], elbow[2], data_elbow[2];
        for (int k = 0; k < 2; ++k) {
            const Motion all =
                generate_motion(m, std::vector<GaitCommand>(400, GaitCommand::single(g, k)));
            const Motion tail{all.values.rightCols(300), all.fps};
            amplitude[k] = hip_swing(s, tail);
            period[k] = stride_period_steps(s, tail);
            elbow[k] = mean_elbow(s, tail);
            data_elbow[k] =
                mean_elbow(s, data.set.clips.motions[static_cast<std::size_t>(4 * g + 2 * k)]);
        }
        std::printf(
            "%s: femur swing calm %.1f, big %.1f deg; elbow calm %.1f, big %.1f deg (data %.1f, "
            "%.1f); stride %.1f, %.1f steps\n",
            kCalm[g].name, amplitude[0], amplitude[1], elbow[0], elbow[1], data_elbow[0],
            data_elbow[1], period[0], period[1]);
        CHECK(amplitude[1] > amplitude[0]);
        CHECK(elbow[1] - elbow[0] > 0.5 * (data_elbow[1] - data_elbow[0]));
        CHECK(period[1] == doctest::Approx(period[0]).epsilon(0.15));
    }

    // Fresh clips (other seeds) of every gait and style: both axes recognised.
    for (int g = 0; g < 2; ++g)
        for (int k = 0; k < 2; ++k) {
            const Motion clip = synthetic_clip(s, shape(g, k), 900, 0.9, 1000 + 10 * g + k);
            const GaitAnalysis a = gait_analyse(m, clip_observe_model_motion(m, clip));
            const std::vector<int> gait_truth(static_cast<std::size_t>(a.steps()), g),
                style_truth(static_cast<std::size_t>(a.steps()), k);
            const double gait_right = gait_analysis_accuracy(a, gait_truth, 0),
                         style_right = style_analysis_accuracy(a, style_truth, 0);
            std::printf("%s %s: gait right on %.0f %% of steps, style on %.0f %%\n", kCalm[g].name,
                        kStyles[k], 100 * gait_right, 100 * style_right);
            CHECK(gait_right >= 0.9);
            CHECK(style_right >= 0.9);
            CHECK(a.style_posterior.rows() == 2);
            CHECK(a.style_shares()[static_cast<std::size_t>(k)] == doctest::Approx(style_right));
        }

    // The experiment's figures (evaluation/style_figures.h): a cell per gait and style with the
    // data's stride, the generated motion read right on both axes (the diagonal of the generated
    // confusion matrices), and held-out clips read as above.
    const std::vector<StyleCell> cells =
        style_cells_of_data(s, data.set.clips, 2, 2, m.step_rate());
    REQUIRE(cells.size() == 4);
    ClipSet held_out;
    for (int g = 0; g < 2; ++g)
        for (int k = 0; k < 2; ++k) {
            held_out.motions.push_back(synthetic_clip(s, shape(g, k), 900, 0.9, 1000 + 10 * g + k));
            held_out.gait.push_back(g);
            held_out.style.push_back(k);
        }
    const StyleFigures f = style_figures(m, cells, held_out);
    REQUIRE(f.cells.size() == 4);
    for (const StyleCell& cell : f.cells) {
        CAPTURE(cell.gait);
        CAPTURE(cell.style);
        CHECK(cell.clips == 2);
        CHECK(cell.data_stride == doctest::Approx(kCalm[cell.gait].period_steps).epsilon(0.15));
        CHECK(cell.gait_share >= 0.9);
        CHECK(cell.style_share >= 0.9);
        CHECK(f.generated_style.share[static_cast<std::size_t>(cell.style)]
                                     [static_cast<std::size_t>(cell.style)] >= 0.9);
    }
    for (std::size_t t = 0; t < 2; ++t) {
        CHECK(f.heldout_gait.share[t][t] >= 0.9);
        CHECK(f.heldout_style.share[t][t] >= 0.9);
        CHECK(f.heldout_style.share[t][0] + f.heldout_style.share[t][1] == doctest::Approx(1.0));
    }
    CHECK(f.turns.empty());  // no learned turn
}

namespace {

// A clip of `shape` that walks forward and turns at `rate(t)` degrees per second (t in seconds):
// the root's yaw grows by the rate, the root travels along its heading.
template <class Rate>
Motion turning_clip(const Skeleton& s, const GaitShape& shape, int frames, std::uint64_t seed,
                    Rate rate) {
    Motion m = synthetic_clip(s, shape, frames, 0.3, seed);
    const int ry = s.find_channel("root.RY"), tx = s.find_channel("root.TX"),
              tz = s.find_channel("root.TZ");
    double yaw = 0, x = 0, z = 0;
    const double dt = 1.0 / m.fps, speed = 20.0;  // skeleton units per second
    for (int f = 0; f < frames; ++f) {
        yaw += rate(f * dt) * dt;
        const double h = yaw * tdbn::test::kPi / 180;
        x += speed * std::sin(h) * dt, z += speed * std::cos(h) * dt;
        m.values(ry, f) += yaw;
        m.values(tx, f) = x, m.values(tz, f) = z;
    }
    return m;
}

}  // namespace

TEST_CASE(
    "a learned turn: a synthetic data set turning at known rates, steered by the turn input") {
    const Skeleton s = synthetic_body();
    StyledSet data = styled_set(s);
    GaitConfig& c = data.config;
    c.data.styles.clear();
    c.data.labels.clear();
    c.root_motion = true;
    c.turn_input = true;
    REQUIRE(gait_config_validate(c, "test").ok());
    TrainingSet& set = data.set;
    set.styles = {};
    set.clips = {};
    // Each gait: straight, turning left and right at 40 degrees per second, and a clip that goes
    // straight for 3 s and then turns (so a clip teaches both, frame by frame).
    const auto add = [&](int g, std::uint64_t seed, auto rate) {
        set.clips.motions.push_back(turning_clip(s, kCalm[g], 1200, seed, rate));
        set.clips.files.push_back("turn_" + std::to_string(seed) + ".amc");
        set.clips.sha256.push_back("synthetic");
        set.clips.gait.push_back(g);
    };
    for (int g = 0; g < 2; ++g) {
        const std::uint64_t base = 10 * static_cast<std::uint64_t>(g);
        add(g, base + 1, [](double) { return 0.0; });
        add(g, base + 2, [](double) { return 40.0; });
        add(g, base + 3, [](double) { return -40.0; });
        add(g, base + 4, [](double t) { return t < 3 ? 0.0 : 40.0; });
        add(g, base + 5, [](double t) { return t < 3 ? 0.0 : -40.0; });
    }
    set.seed_clip = set.clips.motions[0];
    auto model = gait_train(set, c, Variant::kOriginal, 1, 2, nullptr, nullptr);
    REQUIRE_MESSAGE(model.ok(), (model.ok() ? "" : model.error().message));
    const GaitModel& m = model.value();
    CHECK(m.network.top.control_channels == 2);  // one gait channel, the turn
    CHECK(gait_model_to_file(m).version == 4);

    // The data's turns, as the model reads them, and its answer to being asked them.
    const TurnRange range = turn_range(m, set.clips.of_gait(0));
    CHECK(range.p05 == doctest::Approx(-40).epsilon(0.1));
    CHECK(range.p95 == doctest::Approx(40).epsilon(0.1));
    for (int g = 0; g < 2; ++g) {
        auto trials = turn_response(m, GaitCommand::single(g), {-40, -20, 0, 20, 40}, 300, 600);
        REQUIRE(trials.ok());
        const std::vector<TurnTrial>& t = trials.value();
        std::printf("%s asked -40, -20, 0, 20, 40 deg/s turns %.1f, %.1f, %.1f, %.1f, %.1f\n",
                    kCalm[g].name, t[0].achieved, t[1].achieved, t[2].achieved, t[3].achieved,
                    t[4].achieved);
        // The answer rises with the command across the data's range and, the generator's turn
        // servo feeding the input (synthesis/turn_servo.h), meets it within 20 % or 8 deg/s.
        for (std::size_t k = 1; k < t.size(); ++k) CHECK(t[k].achieved > t[k - 1].achieved);
        for (const TurnTrial& trial : t) {
            CAPTURE(trial.commanded);
            CHECK(std::fabs(trial.achieved - trial.commanded) <=
                  std::max(8.0, 0.2 * std::fabs(trial.commanded)));
        }
    }
    // The analysis reads a clip's own turn as the model's turn input (ObservedClip::turn_rate): a
    // fresh clip turning at 40 deg/s is predicted better with it than with the input at 0.
    const Motion turning = turning_clip(s, kCalm[0], 900, 77, [](double) { return 40.0; });
    ObservedClip seen = clip_observe_model_motion(m, turning);
    REQUIRE(static_cast<int>(seen.turn_rate.size()) == seen.steps());
    CHECK(seen.turn_rate[seen.turn_rate.size() / 2] == doctest::Approx(40).epsilon(0.1));
    const double with_turn = gait_analyse(m, seen).mean_prediction_error();
    seen.turn_rate.clear();
    const double without_turn = gait_analyse(m, seen).mean_prediction_error();
    std::printf("a 40 deg/s turn analysed: prediction error %.5f with its turn, %.5f without\n",
                with_turn, without_turn);
    CHECK(with_turn < without_turn);
    // The experiment asks the first gait the same way, at its own rates.
    const StyleFigures f =
        style_figures(m, style_cells_of_data(s, set.clips, 2, 0, m.step_rate()), ClipSet{});
    REQUIRE(f.turns.size() == kExperimentTurnRates.size());
    CHECK(f.turns[3].commanded == 0);
    CHECK(f.turns.front().achieved < f.turns.back().achieved);
}
