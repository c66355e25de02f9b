// The key queue (platform/key_events.h) as a once-a-frame reader sees it: a tap down for a frame,
// then up; Ctrl held through the frame of its shortcut.
#include <doctest/doctest.h>

#include "platform/key_events.h"

using namespace tdbn::viewer;

TEST_CASE("the key queue hands a tap to a once-a-frame reader as down for a frame, then up") {
    KeyEventQueue q;
    constexpr int kW = 87, kR = 82;
    bool down[512] = {};
    const auto frame = [&] {
        q.release_frame([&](const KeyEvent& e) { down[e.key] = e.action != 0; });
    };
    // A press and its release between two frames, and a second key tapped with it.
    REQUIRE(q.push({kW, 25, 1, 0}));
    REQUIRE(q.push({kR, 27, 1, 0}));
    REQUIRE(q.push({kW, 25, 0, 0}));
    REQUIRE(q.push({kR, 27, 0, 0}));
    frame();
    CHECK(down[kW]);
    CHECK(down[kR]);
    CHECK(q.pending() == 2);
    frame();
    CHECK_FALSE(down[kW]);
    CHECK_FALSE(down[kR]);
    CHECK(q.pending() == 0);
    // Repeats do not hold a change back; a full queue drops the newest.
    REQUIRE(q.push({kW, 25, 1, 0}));
    REQUIRE(q.push({kW, 25, 2, 0}));
    frame();
    CHECK(q.pending() == 1);  // the repeat after the press waits with it
    frame();
    for (int i = 0; i < KeyEventQueue::kCapacity; ++i) REQUIRE(q.push({kR, 27, 2, 0}));
    CHECK_FALSE(q.push({kR, 27, 0, 0}));
}

TEST_CASE("the key queue keeps Ctrl down through the frame its shortcut key goes down") {
    KeyEventQueue q;
    constexpr int kCtrl = 341, kA = 65;
    bool down[512] = {}, ctrl_with_a = false;
    const auto frame = [&] {
        q.release_frame([&](const KeyEvent& e) {
            down[e.key] = e.action != 0;
            if (e.key == kA && e.action == 1) ctrl_with_a = down[kCtrl];
        });
    };
    // Ctrl before one frame; A pressed and released and Ctrl released before the next.
    REQUIRE(q.push({kCtrl, 37, 1, 0}));
    frame();
    REQUIRE(q.push({kA, 38, 1, 2}));
    REQUIRE(q.push({kA, 38, 0, 2}));
    REQUIRE(q.push({kCtrl, 37, 0, 0}));
    frame();
    CHECK(ctrl_with_a);
    CHECK(down[kA]);
    CHECK(down[kCtrl]);  // its release waits a frame
    frame();
    CHECK_FALSE(down[kA]);
    CHECK_FALSE(down[kCtrl]);
    CHECK(q.pending() == 0);
}
