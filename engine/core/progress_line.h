#pragma once
// Progress of long work as one line of text: the stage, the step reached of its total, the
// figures of that step and the time left. Decides what to write and when; writes nothing itself
// (the caller owns the stream).

#include <string>

namespace tdbn {

// One report of a long job: its stage ("layer 1"), the unit of its steps ("epoch"), the step
// reached (1-based) of `total`, figures already formatted ("recon 0.0123"), the estimated
// seconds left (negative: not known) and of what ("in layer 1"; empty: of the stage).
struct ProgressReport {
    std::string stage, unit = "epoch";
    int step = 0, total = 0;
    std::string figures;
    double seconds_left = -1;
    std::string left_of;
};

// Seconds left when `done` of `total` equal steps took `elapsed` seconds: elapsed / done per
// step; -1 when nothing is done yet or the figures are not usable.
double eta_seconds(double elapsed, int done, int total);

// A duration for people: "0.4 s", "12 s", "3 min 05 s", "2 h 01 min"; "?" when negative.
std::string duration_text(double seconds);

// The report as one line: "layer 1  epoch  12/200  recon 0.0123  ~3 min 05 s left in layer 1"
// (no time left at the last step).
std::string progress_text(const ProgressReport& report);

// What to write for each report. On a terminal: one line rewritten in place ("\r", padded with
// spaces over a longer previous line), at most every `terminal_interval` seconds, always at a
// stage's last step; a stage's last step ends the line ("\n"). Elsewhere: a plain line ending in
// "\n" at a stage's first and last step and at most every `plain_interval` seconds between.
class ProgressLine {
  public:
    explicit ProgressLine(bool terminal, double terminal_interval = 0.1,
                          double plain_interval = 5.0);
    // The text to write for `report` at time `now` (seconds, any fixed origin), or "".
    std::string update(const ProgressReport& report, double now);
    // What ends an open in-place line ("\n"), or "" when none is open; call before other output.
    std::string finish();

  private:
    bool terminal_;
    double terminal_interval_, plain_interval_;
    double last_time_ = -1;
    std::string stage_;      // the stage of the last line written
    std::size_t width_ = 0;  // characters of the open in-place line (0: none open)
};

}  // namespace tdbn
