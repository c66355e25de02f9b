#include "metrics/leg_hesitation.h"

#include <algorithm>
#include <vector>

namespace tdbn {

int longest_leg_hesitation(const Skeleton& s, const Motion& m, int window, double still_degrees) {
    int longest = 0;
    window = std::max(window, 1);
    for (int side = 0; side < 2; ++side) {
        const int c = rig_flexion_channel(s, s.rig().joint(sided(Role::kLeftHip, side)));
        if (c < 0) return -1;
        // covered[f]: frame f lies in a window where the foot is still.
        std::vector<char> covered(static_cast<std::size_t>(m.frame_count()), 0);
        for (int end = window - 1; end < m.frame_count(); ++end) {
            const auto span = m.values.row(c).segment(end - window + 1, window);
            if (span.maxCoeff() - span.minCoeff() < still_degrees)
                std::fill(covered.begin() + end - window + 1, covered.begin() + end + 1, 1);
        }
        int run = 0;
        for (char f : covered) longest = std::max(longest, run = f ? run + 1 : 0);
    }
    return longest;
}

}  // namespace tdbn
