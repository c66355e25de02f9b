// Styles beside gaits: label patterns that read a clip's gait and style from its file name,
// command scripts that name both, the encoding (gaits alone keep the old one), and a model of two
// gaits in two styles trained on synthetic clips whose style changes the swings' amplitude, made
// to move in each style on command and told apart, gait and style, by the analysis.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "analysis/gait_analysis.h"
#include "core/sha256.h"
#include "evaluation/style_figures.h"
#include "evaluation/turn_response.h"
#include "gait/clip_labels.h"
#include "gait/gait_training.h"
#include "metrics/gait_cycles.h"
#include "support/synthetic_body.h"
#include "synthesis/command_script.h"
#include "synthesis/gait_generator.h"

using namespace tdbn;
using tdbn::test::GaitShape;
using tdbn::test::synthetic_body;
using tdbn::test::synthetic_clip;

namespace {

// Two gaits at their own cadences; the style "big" swings the limbs 1.6 times as far and bends
// the elbows more, at the same cadence.
constexpr GaitShape kCalm[] = {{"stroll", 48, 20, 2, 5, 55, 10}, {"jog", 32, 32, 8, 20, 80, 60}};
GaitShape big(GaitShape g) {
    g.swing *= 1.6;
    g.knee_flexion *= 1.3;
    g.elbow += 30;
    return g;
}
const char* const kStyles[] = {"calm", "big"};

GaitShape shape(int gait, int style) { return style ? big(kCalm[gait]) : kCalm[gait]; }

struct StyledSet {
    GaitConfig config;
    TrainingSet set;
};

StyledSet styled_set(const Skeleton& s) {
    StyledSet out;
    GaitConfig& c = out.config;
    c.data.skeleton = "body.asf";
    c.data.gaits = {{"stroll", {}, {}}, {"jog", {}, {}}};
    c.data.styles = {"calm", "big"};
    c.data.labels = "{gait}_{style}_*.amc";
    c.data.seed_clip.clear();
    c.parts = tdbn::test::synthetic_parts();
    TrainingSet& set = out.set;
    set.skeleton = s;
    set.gaits = c.data.vocabulary();
    set.styles = c.data.style_vocabulary();
    for (int g = 0; g < 2; ++g)
        for (int k = 0; k < 2; ++k)
            for (int i = 0; i < 2; ++i) {
                set.clips.motions.push_back(
                    synthetic_clip(s, shape(g, k), 900, 1.3 * i + 0.4 * g + 0.2 * k,
                                   static_cast<std::uint64_t>(100 * g + 10 * k + i + 1)));
                set.clips.files.push_back(std::string(kCalm[g].name) + "_" + kStyles[k] + "_" +
                                          std::to_string(i) + ".amc");
                c.data.gaits[static_cast<std::size_t>(g)].clips.push_back(set.clips.files.back());
                set.clips.sha256.push_back("synthetic");
                set.clips.gait.push_back(g);
                set.clips.style.push_back(k);
            }
    set.seed_clip = set.clips.motions[0];
    return out;
}

double swing(const Skeleton& s, const Motion& m) {
    const auto row = m.values.row(s.find_channel("lfemur.RX"));
    return row.maxCoeff() - row.minCoeff();
}

double mean_elbow(const Skeleton& s, const Motion& m) {
    return m.values.row(s.find_channel("lradius.RX")).mean();
}

// A folder of empty files with these names (the label pattern reads names only).
std::string folder_of(const std::string& name, std::initializer_list<const char*> files) {
    const auto dir = std::filesystem::temp_directory_path() / ("tdbn_labels_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const char* f : files) std::ofstream(dir / f).put('\n');
    return dir.string();
}

}  // namespace

TEST_CASE("a label pattern reads the gait and the style from a file name") {
    const GaitVocabulary none;
    auto l = clip_label("dataset-2_{gait}_{style}_*.bvh",
                        "dataset-2_walk-turn-left_exhausted_017.bvh", none, none);
    REQUIRE(l.has_value());
    CHECK(l->gait == "walk-turn-left");
    CHECK(l->style == "exhausted");
    CHECK_FALSE(
        clip_label("dataset-2_{gait}_{style}_*.bvh", "dataset-1_walk_normal_001.bvh", none, none));
    CHECK_FALSE(
        clip_label("dataset-2_{gait}_{style}_*.bvh", "dataset-2_walk_normal_001.amc", none, none));
    // The shortest name fits unless the vocabulary is listed: "walk_fast" needs its gaits named.
    auto shortest = clip_label("{gait}_{style}_*.bvh", "walk_fast_tired_1.bvh", none, none);
    REQUIRE(shortest.has_value());
    CHECK(shortest->gait == "walk");
    auto listed = clip_label("{gait}_{style}_*.bvh", "walk_fast_tired_1.bvh",
                             GaitVocabulary{{"walk", "walk_fast"}}, none);
    REQUIRE(listed.has_value());
    CHECK(listed->gait == "walk_fast");
    CHECK(listed->style == "tired");
    // Glob classes and a folder.
    auto classed = clip_label("sub/{gait}-[0-9][0-9].amc", "sub/run-07.amc", none, none);
    REQUIRE(classed.has_value());
    CHECK(classed->gait == "run");
    CHECK(classed->style.empty());
    CHECK_FALSE(clip_label("sub/{gait}-[0-9][0-9].amc", "sub/run-7a.amc", none, none));
    // Brackets that make no class are characters; a class that is no class matches nothing.
    REQUIRE(clip_label("{gait}[].amc", "run[].amc", none, none).has_value());
    CHECK(clip_label("{gait}[].amc", "run[].amc", none, none)->gait == "run");
    CHECK(clip_label("{gait}_[]a].amc", "run_].amc", none, none)->gait == "run");
    CHECK_FALSE(clip_label("{gait}_[z-a].amc", "run_b.amc", none, none));
}

TEST_CASE("labels read gaits, styles, training and held-out clips from a data folder") {
    const std::string dir = folder_of(
        "expand", {"s_walk_calm_1.bvh", "s_walk_calm_2.bvh", "s_walk_big_1.bvh", "s_run_calm_1.bvh",
                   "s_run_big_1.bvh", "s_run_big_2.bvh", "other.bvh", ".s_walk_calm_9.bvh"});
    DataConfig d;
    d.gaits.clear();
    d.seed_clip.clear();
    d.labels = "s_{gait}_{style}_*.bvh";
    d.held_out_labels = {"s_{gait}_{style}_2.bvh"};
    REQUIRE(data_labels_expand(dir, d).ok());
    REQUIRE(d.gaits.size() == 2);
    CHECK(d.gaits[0].name == "run");  // sorted: none listed
    CHECK(d.gaits[1].name == "walk");
    CHECK(d.styles == std::vector<std::string>{"big", "calm"});
    CHECK(d.gaits[0].clips == std::vector<std::string>{"s_run_big_1.bvh", "s_run_calm_1.bvh"});
    CHECK(d.gaits[0].held_out == std::vector<std::string>{"s_run_big_2.bvh"});
    CHECK(d.gaits[1].clips == std::vector<std::string>{"s_walk_big_1.bvh", "s_walk_calm_1.bvh"});
    CHECK(d.gaits[1].held_out == std::vector<std::string>{"s_walk_calm_2.bvh"});
    CHECK(clip_style(d, "s_walk_calm_2.bvh").value() == 1);
    CHECK(clip_style(d, "s_run_big_1.bvh").value() == 0);
    CHECK_FALSE(clip_style(d, "s_run_odd_1.bvh").ok());

    // Listed gaits and styles keep their order, and files of other names are left out.
    DataConfig listed;
    listed.gaits = {{"walk", {}, {}}, {"run", {}, {}}};
    listed.labels = "s_{gait}_{style}_*.bvh";
    listed.styles = {"calm"};
    REQUIRE(data_labels_expand(dir, listed).ok());
    CHECK(listed.gaits[0].clips ==
          std::vector<std::string>{"s_walk_calm_1.bvh", "s_walk_calm_2.bvh"});
    CHECK(listed.gaits[1].clips == std::vector<std::string>{"s_run_calm_1.bvh"});

    // A pattern that matches nothing, and a gait it gives no clip, are errors naming it.
    DataConfig none;
    none.gaits.clear();
    none.labels = "t_{gait}_*.bvh";
    auto st = data_labels_expand(dir, none);
    REQUIRE_FALSE(st.ok());
    CHECK(st.error().message.find("t_{gait}_*.bvh") != std::string::npos);
    CHECK(st.error().message.find("--labels") != std::string::npos);
    DataConfig broken;
    broken.gaits.clear();
    broken.labels = "s_{gait}_[z-a]*.bvh";
    auto invalid = data_labels_expand(dir, broken);
    REQUIRE_FALSE(invalid.ok());
    CHECK(invalid.error().message.find("is not a valid glob") != std::string::npos);
    DataConfig missing;
    missing.gaits = {{"walk", {}, {}}, {"hop", {}, {}}};
    missing.labels = "s_{gait}_{style}_*.bvh";
    auto hop = data_labels_expand(dir, missing);
    REQUIRE_FALSE(hop.ok());
    CHECK(hop.error().message.find("'hop'") != std::string::npos);

    // A configuration's labels are checked where they enter.
    nlohmann::json bad = {{"data", {{"labels", "s_{style}_*.bvh"}}}};
    auto parsed = gait_config_parse(bad, "bad.json");
    REQUIRE_FALSE(parsed.ok());
    CHECK(parsed.error().message.find("{gait}") != std::string::npos);
    nlohmann::json clash = {{"data",
                             {{"labels", "s_{gait}_{style}_*.bvh"},
                              {"gaits", {{{"name", "walk"}}, {{"name", "run"}}}},
                              {"styles", {"run", "calm"}}}}};
    auto clashed = gait_config_parse(clash, "clash.json");
    REQUIRE_FALSE(clashed.ok());
    CHECK(clashed.error().message.find("both a gait and a style") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("command scripts name gaits and styles") {
    const GaitVocabulary gaits{{"walk", "run"}}, styles{{"normal", "exhausted", "active"}};
    auto s = command_script_parse("walk+exhausted@0,run:0.5+walk:0.5+active:0.3+normal:0.7@100",
                                  gaits, styles);
    REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
    REQUIRE(s.value().size() == 2);
    const GaitCommand a = s.value()[0].command, b = s.value()[1].command;
    CHECK(a.weight[0] == 1.0);
    CHECK(a.dominant_style() == 1);
    CHECK(b.weight[1] == doctest::Approx(0.5));
    CHECK(b.style[2] == doctest::Approx(0.3));
    CHECK(b.style[0] == doctest::Approx(0.7));
    CHECK(gait_command_text(a, gaits, styles) == "walk + exhausted");
    Vec u(command_control_count(2, 3));
    command_controls(b, 2, 3, u);
    CHECK(u.size() == 3);
    CHECK(u[0] == doctest::Approx(0.5f));
    CHECK(u[1] == 0.0f);
    CHECK(u[2] == doctest::Approx(0.3f));
    // No style named: the first style (all style channels at 0).
    command_controls(GaitCommand::single(1), 2, 3, u);
    CHECK(u == Vec::Unit(3, 0));
    for (const char* bad :
         {"exhausted@0", "walk+tired@0", "walk+active+active@0", "walk+active:0@0"}) {
        CAPTURE(bad);
        CHECK_FALSE(command_script_parse(bad, gaits, styles).ok());
    }
    // A model without styles reads no style.
    CHECK_FALSE(command_script_parse("walk+exhausted@0", gaits).ok());
    // Gaits alone: the control values are the gait channels, as before styles.
    Vec old(2), now(command_control_count(3, 0));
    GaitCommand c;
    c.weight = {0.2, 0.3, 0.5};
    gait_command_controls(c, 3, old);
    command_controls(c, 3, 0, now);
    CHECK(now == old);
}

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
            amplitude[k] = swing(s, tail);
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

TEST_CASE("the bundled model of gaits and styles is the one configs/bandai-styles.json trains") {
    auto loaded =
        gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/bandai_styles.tdbn");
    REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? "" : loaded.error().message));
    const GaitModel& m = loaded.value();
    CHECK(m.gaits.names == std::vector<std::string>{"walk", "run"});
    CHECK(m.styles.names == std::vector<std::string>{"normal", "active", "exhausted", "youthful"});
    CHECK(m.seed == 1);
    CHECK(m.provenance.at("threads") == 2);
    // Its configuration is the repository's, key for key.
    auto config = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/bandai-styles.json");
    REQUIRE(config.ok());
    CHECK(gait_config_to_json(m.config)["layer1"] == gait_config_to_json(config.value())["layer1"]);
    CHECK(gait_config_to_json(m.config)["layer2"] == gait_config_to_json(config.value())["layer2"]);
    CHECK(m.config.data.labels == config.value().data.labels);
    CHECK(m.config.turn_input);
    // Trained on the data as it is: every file it names has the bytes it recorded (when the data
    // is here), and none of the held-out clips is among them.
    const nlohmann::json& files = m.provenance.at("training_files");
    CHECK(files.size() == 574);
    const char* env = std::getenv("TDBN_BANDAI_DIR");
    const std::string dir = std::string(env ? env : TDBN_BANDAI_DIR_DEFAULT) + "/dataset-2";
    if (!std::filesystem::exists(dir + "/dataset-2_walk_normal_001.bvh")) return;
    for (const nlohmann::json& f : files) {
        const std::string name = f.at("file").get<std::string>();
        std::ifstream in(dir + "/" + name, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), {});
        CAPTURE(name);
        CHECK(sha256_hex(bytes) == f.at("sha256").get<std::string>());
        for (const GaitClips& g : config.value().data.gaits)
            CHECK(std::find(g.held_out.begin(), g.held_out.end(), name) == g.held_out.end());
    }
}

TEST_CASE("gait_train refuses what the model reader would: styles with no labels to read them") {
    const Skeleton s = synthetic_body();
    StyledSet data = styled_set(s);
    data.config.data.labels.clear();
    auto model = gait_train(data.set, data.config, Variant::kOriginal, 1, 1, nullptr, nullptr);
    REQUIRE_FALSE(model.ok());
    CHECK(model.error().message.find("config.data.labels") != std::string::npos);
}
