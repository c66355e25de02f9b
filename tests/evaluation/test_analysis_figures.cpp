// The spliced-clip figures of the experiment's analysis (evaluation/analysis_figures.h): a
// recogniser on clips with a known answer.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "evaluation/analysis_figures.h"
#include "mocap/asf_reader.h"
#include "test_support.h"

using namespace tdbn;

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
