#pragma once
// Spliced clips for judging switch detection: the first `join_frame` frames of one clip followed
// by the whole of another (same skeleton and rate), so the gait changes at a known frame; and the
// delay with which an analysis detects that change.

#include <climits>
#include <vector>

#include "mocap/motion.h"

namespace tdbn {

// first[0, join_frame) then second; join_frame is clamped to first's length.
Motion motion_splice(const Motion& first, int join_frame, const Motion& second);

// The model step at which the second clip begins (the first step whose frame is at or after
// join_frame), for steps every `frame_step` frames.
inline int splice_step(int join_frame, int frame_step) {
    return (join_frame + frame_step - 1) / frame_step;
}

inline constexpr int kSwitchNotDetected = INT_MIN;

// Signed steps from `join_step` to the nearest switch into gait `to` in per-step labels (an
// analysis's recognised gaits, or another recogniser's; -1: no label yet), negative when it
// comes before the join; kSwitchNotDetected when the labels never switch into `to`.
int switch_detection_delay(const std::vector<int>& labels, int join_step, int to);

}  // namespace tdbn
