#pragma once
// The gaits a model knows, by name, and commands over them.
// A vocabulary of K gaits (2 <= K <= kMaxGaits) drives the temporal layer's K - 1 control
// channels: gait 0 is all channels at 0, gait g > 0 is channel g - 1 at 1 (models/top_layer.h).
// With the paper's two gaits this is its single walk 0 / run 1 label on 15 units.
// A command is a weighting over the gaits (non-negative, summing to 1): one gait, or a blend.
// Commands are plain values (no allocation), so they can be passed and stored every step.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "models/linear_algebra.h"

namespace tdbn {

inline constexpr int kMaxGaits = 16;

struct GaitVocabulary {
    std::vector<std::string> names;

    int count() const { return static_cast<int>(names.size()); }
    // Index of the gait called `name`, or -1.
    int find(std::string_view name) const;
    // "walk, run and jog"
    std::string listed() const;
};

// The paper's vocabulary: walk, run.
GaitVocabulary gait_vocabulary_reference();

// Checks 2..kMaxGaits distinct names of letters, digits, '_' and '-' (so they can appear in
// command scripts, CSV headers and file names); `where` names the source in the error.
Status gait_vocabulary_validate(const GaitVocabulary& vocabulary, const std::string& where);

struct GaitCommand {
    std::array<double, kMaxGaits> weight{};

    // All weight on one gait.
    static GaitCommand single(int gait);
    // The gait with the largest weight (the lowest index on a tie).
    int dominant() const;
    bool operator==(const GaitCommand& other) const { return weight == other.weight; }
};

// (1 - t) a + t b.
GaitCommand gait_command_blend(const GaitCommand& a, const GaitCommand& b, double t);

// The temporal layer's control values for `command` over `gait_count` gaits: the weights of gaits
// 1 .. gait_count - 1, written into `controls` (gait_count - 1 entries). Allocates nothing.
void gait_command_controls(const GaitCommand& command, int gait_count, Vec& controls);

// `command` over `from` as a command over `to`, gait by gait by name; weight on gaits `to` does
// not know is dropped and the rest renormalised (all on `to`'s first gait if nothing is left).
GaitCommand gait_command_translate(const GaitCommand& command, const GaitVocabulary& from,
                                   const GaitVocabulary& to);

// "walk", or "walk 0.25 + run 0.75" for a blend.
std::string gait_command_text(const GaitCommand& command, const GaitVocabulary& vocabulary);

}  // namespace tdbn
