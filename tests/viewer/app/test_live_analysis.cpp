// The live analysis of a character (app/live_analysis.h): the bundled style model's own analysis
// names the gait and the style of what the character does, off the drawing thread, for windows
// that end every kEvery steps once kWindow steps are there; a model of gaits alone keeps the leg
// recogniser.
#include <doctest/doctest.h>

#include <chrono>
#include <string>
#include <thread>

#include "app/character.h"
#include "app/live_analysis.h"
#include "support/bundled_models.h"
#include "synthesis/command_script.h"

using namespace tdbn;
using namespace tdbn::viewer;

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPatience = std::chrono::seconds(30);  // the sanitizer build is slow

GaitCommand command(const GaitModel& m, const std::string& text) {
    auto script = command_script_parse(text + "@0", m.gaits, m.styles);
    REQUIRE_MESSAGE(script.ok(), (script.ok() ? "" : script.error().message));
    return command_at(script.value(), 0);
}

// Steps `c` under `cmd` (a step every 2 ms, so the worker is free for some boundaries) until its
// answer is of a window wholly after step `from`; false if none came.
bool named_after(Character& c, const GaitCommand& cmd, int from) {
    const auto until = Clock::now() + kPatience;
    while (c.analysed().step < from + LiveAnalysis::kWindow - 1 && Clock::now() < until) {
        c.step(cmd);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return c.analysed().step >= from + LiveAnalysis::kWindow - 1;
}

}  // namespace

TEST_CASE("the style model's character is named by its own analysis: gait and style") {
    GaitModel m = test::bundled_model("bandai_styles");
    REQUIRE(m.styles.count() == 4);
    REQUIRE(LiveAnalysis::suits(m, 300));
    const GaitCommand walk_exhausted = command(m, "walk+exhausted");
    const GaitCommand run_youthful = command(m, "run+youthful");
    const int exhausted = 2, youthful = 3;
    Character c(std::move(m), "styles", 300, Result<ModelRecogniser>(Error{"not fitted"}));
    CHECK(c.recogniser_source().find("own analysis") != std::string::npos);
    CHECK(c.recognised() == -1);
    CHECK(c.recognised_style() == -1);
    // After 100 steps of each (past the start from the seed, and past the change).
    REQUIRE(named_after(c, walk_exhausted, 100));
    CHECK(c.analysed().gait == 0);
    CHECK(c.analysed().style == exhausted);
    CHECK(c.recognised_style() == exhausted);
    const int change = c.step_count();
    REQUIRE(named_after(c, run_youthful, change + 100));
    CHECK(c.analysed().gait == 1);
    CHECK(c.analysed().style == youthful);
}

TEST_CASE("a live analysis takes the window that ends every kEvery steps, once it is full") {
    const GaitModel m = test::bundled_model("bandai_styles");
    const int channels = m.skeleton.channel_count(), capacity = 100;
    // Step t's channel k holds t * 1000 + k: the window shows which slots it was read from.
    std::vector<double> ring(static_cast<std::size_t>(capacity * channels));
    const auto fill = [&](int last) {
        for (int t = last - capacity + 1; t <= last; ++t)
            for (int k = 0; k < channels; ++k)
                ring[static_cast<std::size_t>((t % capacity) * channels + k)] = t * 1000.0 + k;
    };
    fill(257);
    Eigen::MatrixXd window(channels, LiveAnalysis::kWindow);
    LiveAnalysis::copy_window(257, ring, capacity, window);
    CHECK(window(0, 0) == (257 - LiveAnalysis::kWindow + 1) * 1000.0);
    CHECK(window(channels - 1, LiveAnalysis::kWindow - 1) == 257 * 1000.0 + channels - 1);
    CHECK(window(3, 42) == (257 - LiveAnalysis::kWindow + 1 + 42) * 1000.0 + 3);

    LiveAnalysis live(m);
    CHECK(live.answer().step == -1);
    // Refused: before the window is full, off a boundary, a ring of another shape.
    CHECK_FALSE(live.offer(LiveAnalysis::kEvery - 1, ring, capacity, channels));
    CHECK_FALSE(live.offer(LiveAnalysis::kWindow - 2, ring, capacity, channels));
    CHECK_FALSE(live.offer(LiveAnalysis::kWindow + 2, ring, capacity, channels));
    CHECK_FALSE(live.offer(LiveAnalysis::kWindow - 1, ring, capacity, channels - 1));
    CHECK_FALSE(live.offer(LiveAnalysis::kWindow - 1, ring, LiveAnalysis::kWindow - 1, channels));
    // A body standing still (the model's fill frames) at a boundary: taken, and answered for it.
    for (int t = 0; t < capacity; ++t)
        for (int k = 0; k < channels; ++k)
            ring[static_cast<std::size_t>(t * channels + k)] = m.fill[k];
    const int step = 2 * LiveAnalysis::kWindow - 1;
    REQUIRE(live.offer(step, ring, capacity, channels));
    const auto until = Clock::now() + kPatience;
    while (live.answer().step < step && Clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const LiveAnalysis::Answer a = live.answer();
    CHECK(a.step == step);
    CHECK(a.gait >= 0);
    CHECK(a.gait < m.gaits.count());
    CHECK(a.style >= 0);
    CHECK(a.style < m.styles.count());
}

TEST_CASE("a model of gaits alone keeps its leg recogniser") {
    GaitModel m = test::bundled_model("original");
    CHECK_FALSE(LiveAnalysis::suits(m, 300));
    Character c(std::move(m), "original", 300, Result<ModelRecogniser>(Error{"not fitted"}));
    CHECK(c.recogniser_source() == "no gait recogniser: not fitted");
    for (int t = 0; t < 100; ++t) c.step(GaitCommand::single(0));
    CHECK(c.analysed().step == -1);
    CHECK(c.recognised_style() == -1);
}
