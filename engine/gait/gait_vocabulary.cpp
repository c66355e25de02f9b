#include "gait/gait_vocabulary.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <set>
#include <system_error>

#include "core/text_scanner.h"

namespace tdbn {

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

Status gait_vocabulary_validate(const GaitVocabulary& v, const std::string& where) {
    if (v.count() < 2 || v.count() > kMaxGaits)
        return Error{where + ": " + std::to_string(v.count()) + " gaits; a model needs 2 to " +
                     std::to_string(kMaxGaits)};
    std::set<std::string> seen;
    for (const std::string& name : v.names) {
        const bool plain =
            !name.empty() && name.size() <= 32 && std::all_of(name.begin(), name.end(), [](char c) {
                return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-';
            });
        if (!plain)
            return Error{where + ": gait name " + quote_token(name) +
                         " must be 1 to 32 letters, digits, '_' or '-'"};
        // Whatever a script could read as a number (12, 1e0, 0e0, nan, inf, -1) is no name.
        double value = 0;
        const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), value);
        if (end == name.data() + name.size() && ec != std::errc::invalid_argument)
            return Error{where + ": gait name '" + name +
                         "' reads as a number (it would read as a blend value)"};
        if (!seen.insert(name).second)
            return Error{where + ": gait '" + name + "' is listed twice"};
    }
    return Ok{};
}

GaitCommand GaitCommand::single(int gait) {
    GaitCommand c;
    c.weight[static_cast<std::size_t>(gait)] = 1.0;
    return c;
}

int GaitCommand::dominant() const {
    return static_cast<int>(std::max_element(weight.begin(), weight.end()) - weight.begin());
}

GaitCommand gait_command_blend(const GaitCommand& a, const GaitCommand& b, double t) {
    GaitCommand c;
    for (std::size_t g = 0; g < c.weight.size(); ++g)
        c.weight[g] = (1.0 - t) * a.weight[g] + t * b.weight[g];
    return c;
}

void gait_command_controls(const GaitCommand& c, int gait_count, Vec& controls) {
    for (int g = 1; g < gait_count; ++g)
        controls[g - 1] = static_cast<Real>(c.weight[static_cast<std::size_t>(g)]);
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
    if (!(total > 0)) return GaitCommand::single(0);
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

}  // namespace tdbn
