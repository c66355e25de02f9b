// The rig on CMU skeletons gives the channels the lab reads: the body parts of configs/paper.json,
// Table 1's channels (metrics/smoothness.h), the recogniser's (metrics/gait_recogniser.h) and the
// heading's; the same roles on the CMU BVH conversion.
#include <doctest/doctest.h>

#include "features/pose_features.h"
#include "gait/gait_config.h"
#include "metrics/gait_recogniser.h"
#include "metrics/smoothness.h"
#include "mocap/asf_reader.h"
#include "mocap/bvh_io.h"
#include "mocap/rig.h"
#include "support/rig_roles.h"
#include "test_support.h"

using namespace tdbn;
using tdbn::test::roles_of;

TEST_CASE(
    "CMU skeletons: the rig gives today's body parts, Table-1, recogniser and plot channels") {
    auto dir = test::cmu_dir();
    if (!dir) return;
    auto asf = asf_read(*dir + "/35/35.asf");
    REQUIRE(asf.ok());
    const Skeleton& s = asf.value();
    const auto roles = roles_of(s);
    CHECK(roles.at("pelvis") == "root");
    CHECK(roles.at("chest") == "thorax");
    CHECK(roles.at("left_hip") == "lfemur");
    CHECK(roles.at("left_toe") == "ltoes");
    CHECK(roles.at("left_wrist") == "lhand");
    CHECK(roles.at("right_elbow") == "rradius");
    auto cfg = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/paper.json");
    REQUIRE(cfg.ok());
    auto parts = body_parts_from_rig(s);
    REQUIRE(parts.ok());
    REQUIRE(parts.value().size() == cfg.value().parts.size());
    for (std::size_t p = 0; p < parts.value().size(); ++p) {
        CHECK(parts.value()[p].name == cfg.value().parts[p].name);
        CHECK(parts.value()[p].bones == cfg.value().parts[p].bones);
    }
    CHECK(table1_channels(s) == std::vector<std::string>{"root.RX", "root.RY", "root.RZ",
                                                         "lhand.RX", "lhand.RZ", "rhand.RX",
                                                         "rhand.RZ", "lfoot.RX", "lfoot.RZ",
                                                         "rfoot.RX", "rfoot.RZ"});
    CHECK(recogniser_channels_default(s) == std::vector<std::string>{"lfemur.RX", "rfemur.RX",
                                                                     "ltibia.RX", "rtibia.RX",
                                                                     "lfoot.RX", "rfoot.RX"});
    CHECK(s.channel_label(rig_heading_channel(s)) == "root.RY");
    // The CMU BVH conversion has the same names.
    auto bvh = bvh_read(*dir + "/16/16_15.bvh");
    REQUIRE(bvh.ok());
    CHECK(roles_of(bvh.value().skeleton) == roles_of(asf_read(*dir + "/16/16.asf").value()));
}
