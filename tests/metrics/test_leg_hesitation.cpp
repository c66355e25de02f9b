// Leg hesitation (metrics/leg_hesitation.h): the longest stretch of a still foot.
#include <doctest/doctest.h>

#include "gait/gait_model.h"
#include "metrics/leg_hesitation.h"
#include "mocap/asf_reader.h"
#include "test_support.h"

using namespace tdbn;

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
