#pragma once
// What the clip player's panel (ui/clip_panel.cpp) edits and shows; the app fills the view from
// app/clip_player.h. Plain data: strings and vectors are set when a clip is opened, the rest
// every frame without allocation.

#include <array>
#include <string>
#include <vector>

#include "gait/gait_vocabulary.h"

namespace tdbn::viewer {

struct ClipControls {
    std::array<char, 512> clip_path{},
        asf_path{};  // an AMC (with its ASF; empty: the model's skeleton) or a BVH
    bool open = false, close = false;
    bool playing = true;
    bool show_ghost = true;
    int seek_step = -1;  // the step to jump to (the scrub slider), or -1
};

struct ClipView {
    bool loaded = false;
    std::string name, model_label;      // the clip's file, the analysing model
    std::vector<std::string> warnings;  // e.g. the skeleton differs from the model's
    std::vector<std::string> gaits;     // the analysing model's
    std::vector<std::string> styles;    // its styles (empty: none)
    bool learned_turn = false;          // it has a learned turn: the clip's turn is its input
    std::array<std::array<float, 3>, kMaxGaits>
        gait_colours{};  // the bar's, the timeline's and the ghost's
    int frames = 0, steps = 0, first_step = 3;
    int latency_steps = 0;  // the posterior of a step needs the clip this many steps past it
    double fps = 120, step_rate = 40, duration = 0;
    // Every frame: where the clip is and what the model sees there.
    double time = 0;
    int frame = 0, step = 0;
    std::array<float, kMaxGaits> posterior{};  // at the current step
    int gait = -1;   // recognised at the current step; -1 before the first step with evidence
    int style = -1;  // the same on the style axis (with styles)
    float style_posterior = 0;  // of that style, at the current step
    float turn_rate = 0;        // the clip's turn at the step, degrees per second (learned_turn)
    float error = 0, mean_error = 0,
          max_error = 0;  // one-step prediction error (novelty): at the step, over the clip
    std::vector<std::array<float, kMaxGaits>>
        timeline;                 // the posterior of every step (zeros before first_step)
    std::vector<int> recognised;  // the recognised gait of every step (-1 before first_step)
    std::vector<float> novelty;   // the prediction error of every step (0 before first_step)
    std::vector<int> switches;    // steps where the recognised gait changes
};

}  // namespace tdbn::viewer
