// Command scripts (synthesis/command_script.h) that name gaits and styles, and the control values
// they give.
#include <doctest/doctest.h>

#include "synthesis/command_script.h"

using namespace tdbn;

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
