// A small synthetic gait model's configuration and training set: two "gaits" of sinusoids on the
// tiny skeleton (tests/fixtures/tiny.asf), trained in well under a second.
#pragma once

#include <cmath>

#include "gait/gait_training.h"
#include "mocap/asf_reader.h"
#include "test_support.h"

namespace tdbn::test {

inline GaitConfig small_config() {
    GaitConfig c;
    c.parts = {{"trunk", {"root", "spine"}}, {"leg", {"hip", "thigh", "shin"}}};
    c.model.hidden_per_part = 4;
    c.model.layer1.epochs = 3;
    c.model.layer2.epochs = 2;
    c.model.label_units = 3;
    c.model.frame_step = 1;
    c.data.seed_frames = {0, 1, 2};
    return c;
}

// Two synthetic "gaits" on the tiny skeleton: slow and fast sinusoids.
inline TrainingSet small_set() {
    TrainingSet set;
    set.skeleton = asf_read(test::fixture("tiny.asf")).value();
    set.gaits = gait_vocabulary_reference();
    for (int g = 0; g < 2; ++g) {
        Motion m;
        m.fps = 120;
        m.values.setZero(set.skeleton.channel_count(), 40);
        for (int f = 0; f < 40; ++f)
            for (int c = 3; c < set.skeleton.channel_count(); ++c)
                m.values(c, f) = 20.0 * std::sin((g + 1) * 0.3 * f + c);
        set.clips.motions.push_back(m);
        set.clips.files.push_back(g ? "fast.amc" : "slow.amc");
        set.clips.sha256.push_back("0");
        set.clips.gait.push_back(g);
    }
    set.seed_clip = set.clips.motions[0];
    return set;
}

}  // namespace tdbn::test
