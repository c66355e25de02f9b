#include "gait/gait_vocabulary.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <set>
#include <system_error>

#include "core/text_scanner.h"

namespace tdbn {
static_assert(kMaxStyles <= kMaxGaits, "style weights are written as a command over the styles");

int GaitVocabulary::find(std::string_view name) const {
    for (int g = 0; g < count(); ++g)
        if (names[static_cast<std::size_t>(g)] == name) return g;
    return -1;
}

std::string GaitVocabulary::listed() const {
    std::string out;
    for (int g = 0; g < count(); ++g) {
        if (g > 0) out += g + 1 == count() ? " and " : ", ";
        out += names[static_cast<std::size_t>(g)];
    }
    return out;
}

GaitVocabulary gait_vocabulary_reference() { return {{"walk", "run"}}; }

namespace {

// Names a script, a CSV header and a file name can hold; `noun` is "gait" or "style".
Status names_validate(const GaitVocabulary& v, const std::string& where, const char* noun) {
    std::set<std::string> seen;
    for (const std::string& name : v.names) {
        const bool plain =
            !name.empty() && name.size() <= 32 && std::all_of(name.begin(), name.end(), [](char c) {
                return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-';
            });
        if (!plain)
            return Error{where + ": " + noun + " name " + quote_token(name) +
                         " must be 1 to 32 letters, digits, '_' or '-'"};
        // Whatever a script could read as a number (12, 1e0, 0e0, nan, inf, -1) is no name.
        double value = 0;
        const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
        if (end == name.data() + name.size() && ec != std::errc::invalid_argument)
            return Error{where + ": " + noun + " name '" + name +
                         "' reads as a number (it would read as a blend value)"};
        if (!seen.insert(name).second)
            return Error{where + ": " + noun + " '" + name + "' is listed twice"};
    }
    return Ok{};
}

int largest(const double* w, std::size_t n) {
    return static_cast<int>(std::max_element(w, w + n) - w);
}

}  // namespace

Status gait_vocabulary_validate(const GaitVocabulary& v, const std::string& where) {
    if (v.count() < 2 || v.count() > kMaxGaits)
        return Error{where + ": " + std::to_string(v.count()) + " gaits; a model needs 2 to " +
                     std::to_string(kMaxGaits)};
    return names_validate(v, where, "gait");
}

Status style_vocabulary_validate(const GaitVocabulary& styles, const GaitVocabulary& gaits,
                                 const std::string& where) {
    if (styles.count() == 0) return Ok{};
    if (styles.count() < 2 || styles.count() > kMaxStyles)
        return Error{where + ": " + std::to_string(styles.count()) +
                     " styles; give none, or 2 to " + std::to_string(kMaxStyles)};
    if (auto st = names_validate(styles, where, "style"); !st) return st;
    for (const std::string& name : styles.names)
        if (gaits.find(name) >= 0)
            return Error{where + ": '" + name +
                         "' is both a gait and a style (a command script names both)"};
    return Ok{};
}

GaitCommand GaitCommand::single(int gait, int style_index) {
    GaitCommand c;
    c.weight[static_cast<std::size_t>(gait)] = 1.0;
    if (style_index > 0) c.style[static_cast<std::size_t>(style_index)] = 1.0;
    return c;
}

int GaitCommand::dominant() const { return largest(weight.data(), weight.size()); }

int GaitCommand::dominant_style() const { return largest(style.data(), style.size()); }

GaitCommand gait_command_blend(const GaitCommand& a, const GaitCommand& b, double t) {
    GaitCommand c;
    for (std::size_t g = 0; g < c.weight.size(); ++g)
        c.weight[g] = (1.0 - t) * a.weight[g] + t * b.weight[g];
    for (std::size_t k = 0; k < c.style.size(); ++k)
        c.style[k] = (1.0 - t) * a.style[k] + t * b.style[k];
    c.turn_rate = (1.0 - t) * a.turn_rate + t * b.turn_rate;
    return c;
}

void gait_command_controls(const GaitCommand& c, int gait_count, Vec& controls) {
    for (int g = 1; g < gait_count; ++g)
        controls[g - 1] = static_cast<Real>(c.weight[static_cast<std::size_t>(g)]);
}

int command_control_count(int gait_count, int style_count, bool turn) {
    return gait_count - 1 + (style_count > 0 ? style_count - 1 : 0) + (turn ? 1 : 0);
}

void command_controls(const GaitCommand& c, int gait_count, int style_count, Vec& controls,
                      bool turn) {
    gait_command_controls(c, gait_count, controls);
    for (int k = 1; k < style_count; ++k)
        controls[gait_count - 2 + k] = static_cast<Real>(c.style[static_cast<std::size_t>(k)]);
    if (turn)
        controls[command_control_count(gait_count, style_count)] =
            static_cast<Real>(c.turn_rate / kTurnInputScale);
}

double command_style_weight(const GaitCommand& c, int k, int styles) {
    if (k > 0) return c.style[static_cast<std::size_t>(k)];
    double rest = 1;
    for (int j = 1; j < styles; ++j) rest -= c.style[static_cast<std::size_t>(j)];
    return std::max(rest, 0.0);
}

GaitCommand gait_command_translate(const GaitCommand& c, const GaitVocabulary& from,
                                   const GaitVocabulary& to) {
    if (from.names == to.names) return c;
    GaitCommand out;
    double total = 0;
    for (int g = 0; g < from.count(); ++g) {
        const int k = to.find(from.names[static_cast<std::size_t>(g)]);
        if (k < 0) continue;
        out.weight[static_cast<std::size_t>(k)] += c.weight[static_cast<std::size_t>(g)];
        total += c.weight[static_cast<std::size_t>(g)];
    }
    out.style = c.style;
    out.turn_rate = c.turn_rate;
    if (!(total > 0))
        out.weight = GaitCommand::single(0).weight;
    else
        for (double& w : out.weight) w /= total;
    return out;
}

std::string gait_command_text(const GaitCommand& c, const GaitVocabulary& v) {
    std::string out;
    int shown = 0;
    for (int g = 0; g < v.count(); ++g) {
        const double w = c.weight[static_cast<std::size_t>(g)];
        if (w <= 0) continue;
        if (w >= 1) return v.names[static_cast<std::size_t>(g)];
        char buf[32];
        std::snprintf(buf, sizeof buf, " %.2f", w);
        out += (shown++ ? " + " : "") + v.names[static_cast<std::size_t>(g)] + buf;
    }
    return out.empty() ? "none" : out;
}

std::string gait_command_text(const GaitCommand& c, const GaitVocabulary& v,
                              const GaitVocabulary& styles) {
    std::string out = gait_command_text(c, v);
    if (styles.count() == 0) return out;
    GaitCommand as_gaits;  // the style weights, read as a command over the styles
    for (int k = 0; k < styles.count(); ++k)
        as_gaits.weight[static_cast<std::size_t>(k)] = command_style_weight(c, k, styles.count());
    return out + " + " + gait_command_text(as_gaits, styles);
}

}  // namespace tdbn
