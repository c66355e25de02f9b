// The experiment's analysis figures: the section of report.md and the columns of the metric table,
// on results filled by hand (so the figures are known), and the spliced-clip figures of a
// recogniser on clips with a known answer.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "evaluation/analysis_figures.h"
#include "evaluation/metric_table.h"
#include "evaluation/report.h"
#include "gait/gait_model.h"
#include "metrics/leg_hesitation.h"
#include "mocap/asf_reader.h"
#include "test_support.h"

using namespace tdbn;

namespace {

// The joints of the paper's Table-1 channels, with CMU names (the rig finds their roles).
Skeleton table1_skeleton() {
    SkeletonDesc d;
    d.name = "table1";
    const auto joint = [&](const char* name, std::vector<Channel> channels) {
        JointDesc j;
        j.name = name;
        j.parent = d.joints.empty() ? -1 : 0;
        j.channels = std::move(channels);
        d.joints.push_back(j);
    };
    joint("root", {Channel::kRx, Channel::kRy, Channel::kRz});
    for (const char* name : {"lhand", "rhand", "lfoot", "rfoot"})
        joint(name, {Channel::kRx, Channel::kRz});
    return skeleton_build(d).value();
}

// Results of the reference configuration with two original runs and one R run, figures known.
ExperimentResults results(bool held_out) {
    ExperimentResults r;
    r.gaits = gait_vocabulary_reference();
    r.skeleton = table1_skeleton();
    r.options.seeds = 2;
    r.data.stride_period = {45, 30};
    r.data.speed = {1.2, 2.5};
    const std::size_t channels = table1_channels(r.skeleton).size();
    REQUIRE(channels == 11);
    r.data.smoothness.step_change_sd.assign(channels, 0.01);
    r.data.smoothness.angle_sd.assign(channels, 0.1);
    r.data.hesitation_steps = 0;
    if (held_out) {
        r.data.held_out_clips = 9;
        r.data.centroid_recognition = {0.875, 14.5, 21, 16, 1};
    }
    for (int k = 0; k < 3; ++k) {
        RunResult x;
        x.variant = k < 2 ? Variant::kOriginal : Variant::kR;
        x.seed = static_cast<std::uint64_t>(k % 2 + 1);
        x.forward.step_change_sd.assign(channels, 0.02);
        x.forward.angle_sd.assign(channels, 0.2);
        x.hesitation_steps = 30 + 10 * k;
        if (held_out) x.recognition = {k == 0 ? 0.99 : 0.97, 1.0 + k, 2.0 + k, 16, 0};
        r.runs.push_back(x);
    }
    return r;
}

std::string section(const std::string& md) {
    const auto begin = md.find("## Analysis");
    REQUIRE(begin != std::string::npos);
    return md.substr(begin, md.find("\n## ", begin + 1) - begin);
}

}  // namespace

TEST_CASE(
    "report: the analysis section gives each variant's recognition beside the nearest centroid's, "
    "and the hesitation") {
    const std::string s = section(experiment_report_markdown(results(true), {}));
    CHECK(s.find("| nearest centroid | 87.5% | 14.5 | 21 | 1 of 16 |") != std::string::npos);
    CHECK(s.find("| model, original | 98.0% ± 1.4% | 1.5 ± 0.7 | 2.5 ± 0.7 | 0.0 ± 0.0 |") !=
          std::string::npos);
    CHECK(s.find("| model, R | 97.0% ± 0.0% | 3.0 ± 0.0 | 4.0 ± 0.0 |") != std::string::npos);
    CHECK(s.find("| model, S | n/a") != std::string::npos);
    CHECK(s.find("against the longest in any training clip: 0 steps") != std::string::npos);
    CHECK(s.find("| original | 35.0 ± 7.1 |") != std::string::npos);
    CHECK(s.find("| R | 50.0 ± 0.0 |") != std::string::npos);
    const std::vector<RunMetric> metrics = run_metrics(results(true));
    CHECK(run_metric(metrics, "recognition_heldout_share").of(results(true).runs[1]) ==
          doctest::Approx(0.97));
    CHECK(run_metric(metrics, "hesitation_steps").of(results(true).runs[2]) == 50);
}

TEST_CASE("report: without held-out clips the analysis section says none") {
    const ExperimentResults r = results(false);
    const std::string s = section(experiment_report_markdown(r, {}));
    CHECK(s.find("Recognition: none, the data description names no held-out clips.") !=
          std::string::npos);
    CHECK(s.find("nearest centroid") == std::string::npos);
    CHECK(std::isnan(run_metric(run_metrics(r), "switches_missed").of(r.runs[0])));
}

TEST_CASE(
    "analysis figures: a recogniser that names each clip's gait from its start switches at the "
    "join") {
    const Skeleton s = asf_read(test::fixture("tiny.asf")).value();
    // Two clips of 60 frames at 120 fps whose thigh RX is the gait: 0 for the first, 40 for the
    // second.
    ClipSet clips;
    for (int g = 0; g < 2; ++g) {
        Motion m;
        m.values = Eigen::MatrixXd::Zero(s.channel_count(), 60);
        m.values.row(s.find_channel("thigh", Channel::kRx)).setConstant(40.0 * g);
        clips.motions.push_back(m);
        clips.gait.push_back(g);
        clips.files.push_back("clip" + std::to_string(g));
    }
    // A nearest-centroid recogniser on thigh RX with a 1-step window: the step-to-step change is
    // 0 inside a clip, so it names gait 0 (centroid 0) everywhere except at a jump.
    GaitRecogniser rec;
    rec.channels = {s.find_channel("thigh", Channel::kRx)};
    rec.window = 1;
    rec.centroids = {Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 40.0)};
    rec.scale = Eigen::VectorXd::Ones(1);
    const RecognitionFigures f = centroid_recognition_figures(rec, s, clips, 40.0);
    // Clip 1 is named gait 0 at every step: half the steps (clip 0's) are right.
    CHECK(f.accuracy == doctest::Approx(0.5));
    // Spliced both ways at frame 30 (step 10): the jump of 40 degrees is named gait 1 at step 10,
    // and the next step gait 0 again: the 0 -> 1 splice switches into 1 at the join, the 1 -> 0
    // splice into 0 one step after it.
    CHECK(f.splices == 2);
    CHECK(f.missed == 0);
    CHECK(f.delay_max == 1);
    CHECK(f.delay_mean == doctest::Approx(0.5));
}

TEST_CASE("leg hesitation: the longest stretch of a still foot") {
    const Skeleton s =
        gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn")
            .value()
            .skeleton;
    CHECK(longest_leg_hesitation(asf_read(test::fixture("tiny.asf")).value(), Motion{}) ==
          -1);  // no femurs
    // Both thighs swing 30 degrees every 5 steps; the left one rests at 0 over steps 200-249, the
    // right one over steps 400-429.
    Motion m;
    m.values = Eigen::MatrixXd::Zero(s.channel_count(), 600);
    const int l = s.find_channel("lfemur.RX"), r = s.find_channel("rfemur.RX");
    for (int t = 0; t < 600; ++t) m.values(l, t) = m.values(r, t) = (t / 5) % 2 ? 30.0 : 0.0;
    m.values.row(l).segment(195, 5).setConstant(30.0);
    m.values.row(l).segment(200, 50).setZero();
    m.values.row(l).segment(250, 5).setConstant(30.0);
    m.values.row(r).segment(395, 5).setConstant(30.0);
    m.values.row(r).segment(400, 30).setZero();
    m.values.row(r).segment(430, 5).setConstant(30.0);
    CHECK(longest_leg_hesitation(s, m) == 50);
    CHECK(longest_leg_hesitation(s, m, 60) == 0);          // no still stretch is 60 steps long
    CHECK(longest_leg_hesitation(s, m, 20, 40.0) == 600);  // every swing is under 40 degrees
}
