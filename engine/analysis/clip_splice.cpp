#include "analysis/clip_splice.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>

namespace tdbn {

Motion motion_splice(const Motion& first, int join_frame, const Motion& second) {
    assert(first.channel_count() == second.channel_count());
    const int head = std::clamp(join_frame, 0, first.frame_count());
    Motion out;
    out.fps = first.fps;
    out.values.resize(first.channel_count(), head + second.frame_count());
    out.values.leftCols(head) = first.values.leftCols(head);
    out.values.rightCols(second.frame_count()) = second.values;
    return out;
}

int switch_detection_delay(const std::vector<int>& labels, int join_step, int to) {
    int best = kSwitchNotDetected;
    for (std::size_t s = 1; s < labels.size(); ++s) {
        if (labels[s] != to || labels[s - 1] == to || labels[s - 1] < 0) continue;
        const int delay = static_cast<int>(s) - join_step;
        if (best == kSwitchNotDetected || std::abs(delay) < std::abs(best)) best = delay;
    }
    return best;
}

}  // namespace tdbn
