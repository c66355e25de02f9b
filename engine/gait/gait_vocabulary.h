#pragma once
// The gaits a model knows, by name, and commands over them.
// A vocabulary of K gaits (2 <= K <= kMaxGaits) drives the temporal layer's K - 1 control
// channels: gait 0 is all channels at 0, gait g > 0 is channel g - 1 at 1 (models/top_layer.h).
// With the paper's two gaits this is its single walk 0 / run 1 label on 15 units.
// A command is a weighting over the gaits (non-negative, summing to 1): one gait, or a blend.
// A model may also know styles (a second vocabulary, e.g. normal, exhausted): their K' - 1
// channels follow the gaits' (command_controls), and a command weights them the same way.
// A model of gaits alone has exactly the gait channels, so the reference encoding is unchanged.
// Commands are plain values (no allocation), so they can be passed and stored every step.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "models/linear_algebra.h"

namespace tdbn {

inline constexpr int kMaxGaits = 16;
inline constexpr int kMaxStyles = 16;
// Degrees per second of turn for a turn control of 1 (models with a learned turn): about the
// turns of the Bandai Namco walks (95 % of their steps turn at most 50 degrees per second).
inline constexpr double kTurnInputScale = 45.0;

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

// Checks a style vocabulary: none, or 2..kMaxStyles names by the rules of gait names, none of
// them also a gait's (a script names both in one command).
Status style_vocabulary_validate(const GaitVocabulary& styles, const GaitVocabulary& gaits,
                                 const std::string& where);

struct GaitCommand {
    std::array<double, kMaxGaits> weight{};
    // Over the model's styles; all zero (as `single` leaves it) is its first style.
    std::array<double, kMaxStyles> style{};
    // Heading rate asked of a model with a learned turn, degrees per second (positive: the
    // heading grows, as the root-motion heading rate; features/root_motion.h).
    double turn_rate = 0;

    // All weight on one gait (and, when given, on one style).
    static GaitCommand single(int gait, int style_index = 0);
    // The gait with the largest weight (the lowest index on a tie).
    int dominant() const;
    // The style with the largest weight (0 when none has any).
    int dominant_style() const;
    bool operator==(const GaitCommand& other) const {
        return weight == other.weight && style == other.style && turn_rate == other.turn_rate;
    }
};

// The weight of style `k` of `styles` in `c`: its own for k > 0; style 0 has what the others
// leave (so a command with no style weights is all style 0).
double command_style_weight(const GaitCommand& c, int k, int styles);

// (1 - t) a + t b, on both axes.
GaitCommand gait_command_blend(const GaitCommand& a, const GaitCommand& b, double t);

// The temporal layer's control values for `command` over `gait_count` gaits: the weights of gaits
// 1 .. gait_count - 1, written into `controls` (gait_count - 1 entries). Allocates nothing.
void gait_command_controls(const GaitCommand& command, int gait_count, Vec& controls);

// Control channels of a model of `gait_count` gaits and `style_count` styles (0: none), with a
// learned turn when `turn`.
int command_control_count(int gait_count, int style_count, bool turn = false);

// The temporal layer's control values for `command`: the gait channels (gait_command_controls),
// then, with styles, the weights of styles 1 .. style_count - 1, then, with `turn`, the turn rate
// over kTurnInputScale. `controls` holds command_control_count entries. Allocates nothing.
void command_controls(const GaitCommand& command, int gait_count, int style_count, Vec& controls,
                      bool turn = false);

// `command` over `from` as a command over `to`, gait by gait by name; weight on gaits `to` does
// not know is dropped and the rest renormalised (all on `to`'s first gait if nothing is left).
// The style weights are kept as they are.
GaitCommand gait_command_translate(const GaitCommand& command, const GaitVocabulary& from,
                                   const GaitVocabulary& to);

// "walk", or "walk 0.25 + run 0.75" for a blend.
std::string gait_command_text(const GaitCommand& command, const GaitVocabulary& vocabulary);
// The same with the style after a '+' when `styles` has any: "walk + exhausted".
std::string gait_command_text(const GaitCommand& command, const GaitVocabulary& vocabulary,
                              const GaitVocabulary& styles);

}  // namespace tdbn
