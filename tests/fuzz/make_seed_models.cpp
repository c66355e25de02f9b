// Seeds for fuzz_model: small models of every kind the reader takes, trained in a second on the
// synthetic body (tests/support/synthetic_body.h) and written to the folder given: two gaits
// (the paper's encoding), three gaits in the free temporal layer, and two gaits in two styles
// with root motion and a learned turn. A few kilobytes each, so the fuzzer runs thousands of them
// a second where the bundled models (300 KB) run tens.
//   make_seed_models OUT_DIR
#include <algorithm>
#include <cstdio>
#include <string>

#include "gait/gait_training.h"
#include "support/synthetic_body.h"

using namespace tdbn;

namespace {

constexpr test::GaitShape kShapes[] = {{"stroll", 48, 20, 2, 5, 55, 10},
                                       {"jog", 32, 32, 8, 20, 80, 60},
                                       {"dash", 24, 40, 12, 25, 90, 80}};

// `gaits` gaits, each in `styles` styles (none: 0), two short clips per cell.
TrainingSet seed_set(const Skeleton& s, GaitConfig& c, int gaits, int styles) {
    TrainingSet set;
    set.skeleton = s;
    c.data.gaits.clear();
    for (int g = 0; g < gaits; ++g) c.data.gaits.push_back({kShapes[g].name, {}, {}});
    if (styles) {
        c.data.styles = {"calm", "big"};
        c.data.labels = "{gait}_{style}_*.amc";
    }
    c.data.seed_clip.clear();
    c.parts = test::synthetic_parts();
    c.model.hidden_per_part = 3;
    c.model.layer1.epochs = 2;
    c.model.layer2.epochs = 2;
    set.gaits = c.data.vocabulary();
    set.styles = c.data.style_vocabulary();
    for (int g = 0; g < gaits; ++g)
        for (int k = 0; k < std::max(styles, 1); ++k)
            for (int i = 0; i < 2; ++i) {
                test::GaitShape shape = kShapes[g];
                shape.swing *= 1.0 + 0.5 * k;
                set.clips.motions.push_back(test::synthetic_clip(
                    s, shape, 240, 0.7 * i, static_cast<std::uint64_t>(100 * g + 10 * k + i)));
                set.clips.files.push_back(std::string(shape.name) + "_" + (k ? "big" : "calm") +
                                          "_" + std::to_string(i) + ".amc");
                c.data.gaits[static_cast<std::size_t>(g)].clips.push_back(set.clips.files.back());
                set.clips.sha256.push_back("synthetic");
                set.clips.gait.push_back(g);
                if (styles) set.clips.style.push_back(k);
            }
    set.seed_clip = set.clips.motions[0];
    return set;
}

bool write(const std::string& path, const TrainingSet& set, const GaitConfig& c) {
    auto model = gait_train(set, c, Variant::kOriginal, 1, 1, {}, nullptr);
    if (!model) {
        std::fprintf(stderr, "make_seed_models: %s\n", model.error().message.c_str());
        return false;
    }
    if (auto st = gait_model_save(path, model.value(), true); !st) {
        std::fprintf(stderr, "make_seed_models: %s\n", st.error().message.c_str());
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_seed_models OUT_DIR\n");
        return 1;
    }
    const std::string dir = argv[1];
    const Skeleton s = test::synthetic_body();
    GaitConfig two;
    const TrainingSet two_set = seed_set(s, two, 2, 0);
    GaitConfig free_layer;
    free_layer.model.top_mode = TopLayerMode::kFree;
    const TrainingSet free_set = seed_set(s, free_layer, 3, 0);
    GaitConfig styled;
    styled.root_motion = true;
    styled.turn_input = true;
    const TrainingSet styled_set = seed_set(s, styled, 2, 2);
    return write(dir + "/two_gaits.tdbn", two_set, two) &&
                   write(dir + "/three_gaits_free.tdbn", free_set, free_layer) &&
                   write(dir + "/styles_turn.tdbn", styled_set, styled)
               ? 0
               : 1;
}
