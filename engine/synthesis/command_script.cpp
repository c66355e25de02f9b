#include "synthesis/command_script.h"

#include <cstdint>

#include "synthesis/step_script.h"

namespace tdbn {
namespace {

// "walk", "walk:0.25+run:0.75", "walk+run", "walk+exhausted", or (two gaits) "0.5".
Result<GaitCommand> command_parse(std::string_view text, const GaitVocabulary& v,
                                  const GaitVocabulary& styles) {
    const auto unknown = [&](std::string_view name) {
        return Error{std::string("command script: unknown gait") +
                     (styles.count() ? " or style '" : " '") + std::string(name) +
                     "' (this model knows " + v.listed() +
                     (styles.count() ? " and the styles " + styles.listed() : "") + ")"};
    };
    GaitCommand c;
    double number = 0;
    if (script_number(text, number)) {
        if (v.count() != 2)
            return Error{"command script: '" + std::string(text) +
                         "' is a blend value, which needs a two-gait model; "
                         "write a blend by name, e.g. " +
                         v.names[0] + ":0.5+" + v.names[1] + ":0.5"};
        if (!(number >= 0.0 && number <= 1.0))
            return Error{"command script: blend value '" + std::string(text) +
                         "' is outside [0, 1]"};
        c.weight[0] = 1.0 - number;
        c.weight[1] = number;
        return c;
    }
    double total = 0, style_total = 0;
    static_assert(kMaxGaits + kMaxStyles <= 32, "one bit per gait and style");
    std::uint32_t named = 0;  // the gaits and styles named so far, a bit each
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find('+', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view term = text.substr(pos, end - pos);
        const std::size_t colon = term.find(':');
        const std::string_view name = term.substr(0, colon);
        double w = 1.0;
        if (colon != std::string_view::npos &&
            (!script_number(term.substr(colon + 1), w) || !(w >= 0.0 && w <= 1e6)))
            return Error{"command script: bad weight in '" + std::string(term) +
                         "' (a number such as " + std::string(name) + ":0.5)"};
        const int g = v.find(name), k = styles.find(name);
        if (g < 0 && k < 0) return unknown(name.empty() ? term : name);
        const int bit = g >= 0 ? g : kMaxGaits + k;
        if (named & (std::uint32_t{1} << bit))
            return Error{"command script: '" + std::string(name) + "' is named twice in '" +
                         std::string(text) + "' (give each gait and style of a blend once)"};
        named |= std::uint32_t{1} << bit;
        if (g >= 0)
            c.weight[static_cast<std::size_t>(g)] += w, total += w;
        else
            c.style[static_cast<std::size_t>(k)] += w, style_total += w;
        pos = end + 1;
    }
    if (!(total > 0))
        return Error{"command script: '" + std::string(text) +
                     "' gives no gait a weight (name one of " + v.listed() + ")"};
    if (named >> kMaxGaits && !(style_total > 0))
        return Error{"command script: the style weights of '" + std::string(text) +
                     "' sum to zero"};
    for (double& w : c.weight) w /= total;
    if (style_total > 0)
        for (double& w : c.style) w /= style_total;
    return c;
}

}  // namespace

Result<std::vector<CommandChange>> command_script_parse(const std::string& text,
                                                        const GaitVocabulary& v,
                                                        const GaitVocabulary& styles) {
    auto items = step_script_split(text, "command script");
    if (!items) return items.error();
    std::vector<CommandChange> out;
    for (const StepScriptItem& item : items.value()) {
        auto command = command_parse(item.value, v, styles);
        if (!command) return command.error();
        out.push_back(CommandChange{item.step, command.value()});
    }
    return out;
}

GaitCommand command_at(const std::vector<CommandChange>& script, int step) {
    GaitCommand c = script.empty() ? GaitCommand::single(0) : script.front().command;
    for (const auto& change : script)
        if (change.step <= step) c = change.command;
    return c;
}

std::vector<GaitCommand> command_sequence(const std::vector<CommandChange>& script, int steps) {
    std::vector<GaitCommand> out(static_cast<std::size_t>(std::max(steps, 0)));
    for (int s = 0; s < steps; ++s) out[static_cast<std::size_t>(s)] = command_at(script, s);
    return out;
}

}  // namespace tdbn
