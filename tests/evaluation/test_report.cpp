// The experiment's report (evaluation/report.h): the analysis section of report.md and the
// columns of the metric table, on results filled by hand (so the figures are known).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "evaluation/analysis_figures.h"
#include "evaluation/metric_table.h"
#include "evaluation/report.h"
#include "gait/gait_model.h"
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
