// The live analysis of a character (app/live_analysis.h): the bundled style model's own analysis
// names the gait and the style of what the character does, off the drawing thread, only every
// kEvery steps once kWindow steps are there; a model of gaits alone keeps the leg recogniser.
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

// Waits (up to 20 s: the sanitizer build is slow) until the analysis has answered for `step`.
bool answered(const LiveAnalysis& live, int step) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (live.step() < step && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return live.step() >= step;
}

GaitCommand command(const GaitModel& m, const std::string& text) {
    auto script = command_script_parse(text + "@0", m.gaits, m.styles);
    REQUIRE_MESSAGE(script.ok(), (script.ok() ? "" : script.error().message));
    return command_at(script.value(), 0);
}

}  // namespace

TEST_CASE("the style model's character is named by its own analysis: gait and style") {
    GaitModel m = test::bundled_model("bandai_styles");
    REQUIRE(m.styles.count() == 4);
    const GaitCommand walk_exhausted = command(m, "walk+exhausted");
    const GaitCommand run_youthful = command(m, "run+youthful");
    const int exhausted = 2, youthful = 3;
    Character c(std::move(m), "styles", 300, Result<ModelRecogniser>(Error{"not fitted"}));
    CHECK(c.recogniser_source().find("own analysis") != std::string::npos);
    CHECK(c.recognised() == -1);
    CHECK(c.recognised_style() == -1);
    // Nothing is analysed before the window is full: after its first steps there is no answer.
    for (int t = 1; t < LiveAnalysis::kWindow - 1; ++t) c.step(walk_exhausted);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    CHECK(c.recognised_style() == -1);
    for (int t = 0; t < 150; ++t) c.step(walk_exhausted);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (c.recognised_style() < 0 && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    CHECK(c.recognised() == 0);
    CHECK(c.recognised_style() == exhausted);
    // Another cell, once the window holds nothing else: 200 steps on, then the answer for a
    // window wholly of it (the worker may have passed over a turn while busy).
    for (int t = 0; t < 200; ++t) c.step(run_youthful);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (int t = 0; t < LiveAnalysis::kEvery; ++t) c.step(run_youthful);
    const auto again = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (c.recognised_style() != youthful && std::chrono::steady_clock::now() < again)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    CHECK(c.recognised() == 1);
    CHECK(c.recognised_style() == youthful);
}

TEST_CASE("a live analysis answers only every kEvery steps, for the window that ends there") {
    const GaitModel m = test::bundled_model("bandai_styles");
    const int channels = m.skeleton.channel_count(), capacity = 100;
    // A ring of the model's fill frames: a body standing still.
    std::vector<double> ring(static_cast<std::size_t>(capacity * channels));
    for (int t = 0; t < capacity; ++t)
        for (int k = 0; k < channels; ++k)
            ring[static_cast<std::size_t>(t * channels + k)] = m.fill[k];
    LiveAnalysis live(m);
    for (int step = 0; step < LiveAnalysis::kWindow - 1; ++step)
        live.offer(step, ring, capacity, channels);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    CHECK(live.step() == -1);                                             // the window never filled
    live.offer(LiveAnalysis::kWindow - 1 + 3, ring, capacity, channels);  // not on a boundary
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    CHECK(live.step() == -1);
    const int step = 2 * LiveAnalysis::kEvery * 3 - 1;  // (step + 1) a multiple of kEvery
    live.offer(step, ring, capacity, channels);
    REQUIRE(answered(live, step));
    CHECK(live.step() == step);
    CHECK(live.gait() >= 0);
    CHECK(live.gait() < m.gaits.count());
    CHECK(live.style() >= 0);
    CHECK(live.style() < m.styles.count());
}

TEST_CASE("a model of gaits alone keeps its leg recogniser") {
    GaitModel m = test::bundled_model("original");
    Character c(std::move(m), "original", 300, Result<ModelRecogniser>(Error{"not fitted"}));
    CHECK(c.recogniser_source() == "not fitted");
    for (int t = 0; t < 100; ++t) c.step(GaitCommand::single(0));
    CHECK(c.recognised_style() == -1);
}
