// A synthetic data set of two gaits in two styles on the synthetic body: the style "big" swings
// the limbs wider and bends the elbows more, at the same cadence.
#pragma once

#include <string>

#include "gait/gait_training.h"
#include "support/synthetic_body.h"

namespace tdbn::test {

// Two gaits at their own cadences; the style "big" swings the limbs 1.6 times as far and bends
// the elbows more, at the same cadence.
inline constexpr GaitShape kCalm[] = {{"stroll", 48, 20, 2, 5, 55, 10},
                                      {"jog", 32, 32, 8, 20, 80, 60}};
inline GaitShape big(GaitShape g) {
    g.swing *= 1.6;
    g.knee_flexion *= 1.3;
    g.elbow += 30;
    return g;
}
inline const char* const kStyles[] = {"calm", "big"};

inline GaitShape shape(int gait, int style) { return style ? big(kCalm[gait]) : kCalm[gait]; }

struct StyledSet {
    GaitConfig config;
    TrainingSet set;
};

inline StyledSet styled_set(const Skeleton& s) {
    StyledSet out;
    GaitConfig& c = out.config;
    c.data.skeleton = "body.asf";
    c.data.gaits = {{"stroll", {}, {}}, {"jog", {}, {}}};
    c.data.styles = {"calm", "big"};
    c.data.labels = "{gait}_{style}_*.amc";
    c.data.seed_clip.clear();
    c.parts = tdbn::test::synthetic_parts();
    TrainingSet& set = out.set;
    set.skeleton = s;
    set.gaits = c.data.vocabulary();
    set.styles = c.data.style_vocabulary();
    for (int g = 0; g < 2; ++g)
        for (int k = 0; k < 2; ++k)
            for (int i = 0; i < 2; ++i) {
                set.clips.motions.push_back(
                    synthetic_clip(s, shape(g, k), 900, 1.3 * i + 0.4 * g + 0.2 * k,
                                   static_cast<std::uint64_t>(100 * g + 10 * k + i + 1)));
                set.clips.files.push_back(std::string(kCalm[g].name) + "_" + kStyles[k] + "_" +
                                          std::to_string(i) + ".amc");
                c.data.gaits[static_cast<std::size_t>(g)].clips.push_back(set.clips.files.back());
                set.clips.sha256.push_back("synthetic");
                set.clips.gait.push_back(g);
                set.clips.style.push_back(k);
            }
    set.seed_clip = set.clips.motions[0];
    return out;
}

}  // namespace tdbn::test
