// The progress line: time left, durations, the line's text, and what is written when, on a
// terminal and elsewhere.
#include <doctest/doctest.h>

#include "core/progress_line.h"

using namespace tdbn;

TEST_CASE("eta_seconds: the steps left at the pace of the steps done") {
    CHECK(eta_seconds(10.0, 5, 20) == doctest::Approx(30.0));
    CHECK(eta_seconds(3.0, 3, 3) == 0.0);
    CHECK(eta_seconds(1.0, 0, 20) < 0);   // nothing done: unknown
    CHECK(eta_seconds(1.0, 21, 20) < 0);  // past the end: unusable
    CHECK(eta_seconds(-1.0, 2, 20) < 0);
}

TEST_CASE("duration_text: tenths below 10 s, then seconds, minutes, hours") {
    CHECK(duration_text(0.44) == "0.4 s");
    CHECK(duration_text(9.94) == "9.9 s");
    CHECK(duration_text(12.4) == "12 s");
    CHECK(duration_text(59.4) == "59 s");
    CHECK(duration_text(185) == "3 min 05 s");
    CHECK(duration_text(7260) == "2 h 01 min");
    CHECK(duration_text(-1) == "?");
}

TEST_CASE("progress_text names the stage, the step of its total, the figures and the time left") {
    ProgressReport r{"layer 1", "epoch", 7, 200, "recon error 0.0123", 65.0, "in layer 1"};
    CHECK(progress_text(r) ==
          "layer 1  epoch   7/200  recon error 0.0123  ~1 min 05 s left in layer 1");
    r.seconds_left = -1;
    r.figures.clear();
    CHECK(progress_text(r) == "layer 1  epoch   7/200");
    r.step = 200;
    r.seconds_left = 0;
    CHECK(progress_text(r) == "layer 1  epoch 200/200");
}

TEST_CASE("ProgressLine on a terminal: one line rewritten in place, ended at a stage's end") {
    ProgressLine line(true, 0.5);
    ProgressReport r{"layer 1", "epoch", 1, 3, "recon error 0.5000", 2.0, ""};
    CHECK(line.update(r, 0.0) == "\r" + progress_text(r));
    r.step = 2;
    CHECK(line.update(r, 0.2).empty());  // within the interval
    r.figures = "e";                     // a shorter line blanks the rest of the longer one
    const std::string text = line.update(r, 0.6);
    REQUIRE(text.size() ==
            1 + progress_text({"layer 1", "epoch", 1, 3, "recon error 0.5000", 2.0, ""}).size());
    CHECK(text.rfind("\r" + progress_text(r), 0) == 0);
    CHECK(text.find_first_not_of(' ', 1 + progress_text(r).size()) == std::string::npos);
    r.step = 3;
    const std::string last = line.update(r, 0.7);  // the last step: always, and ends the line
    CHECK(last.front() == '\r');
    CHECK(last.back() == '\n');
    CHECK(line.finish().empty());
    ProgressReport next{"layer 2", "epoch", 1, 40, "", -1, ""};
    CHECK(line.update(next, 0.8) == "\r" + progress_text(next));  // a new stage: at once
    CHECK(line.finish() == "\n");
    CHECK(line.finish().empty());
}

TEST_CASE("ProgressLine elsewhere: plain lines at a stage's start and end, and every interval") {
    ProgressLine line(false, 0.1, 5.0);
    ProgressReport r{"layer 2", "epoch", 1, 40, "prediction error 0.01", 10.0, ""};
    CHECK(line.update(r, 0.0) == progress_text(r) + "\n");
    r.step = 2;
    CHECK(line.update(r, 1.0).empty());
    r.step = 20;
    CHECK(line.update(r, 5.5) == progress_text(r) + "\n");
    r.step = 21;
    CHECK(line.update(r, 6.0).empty());
    r.step = 40;
    CHECK(line.update(r, 6.1) == progress_text(r) + "\n");
    CHECK(line.finish().empty());  // never an open line
}
