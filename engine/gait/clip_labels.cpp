#include "gait/clip_labels.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>

#include "core/text_scanner.h"

namespace tdbn {
namespace {

const char* const kLabelsKey = "config data.labels, option --labels";

std::string regex_escaped(char c) {
    static const std::string special = R"(\^$.|?*+()[]{}/)";
    return special.find(c) == std::string::npos ? std::string(1, c) : std::string("\\") + c;
}

// "(walk|run)" for a listed vocabulary, longest names first; "([^/]+?)" for any name.
std::string name_group(const GaitVocabulary& names) {
    if (names.count() == 0) return "([^/]+?)";
    std::vector<std::string> sorted = names.names;
    std::sort(sorted.begin(), sorted.end(),
              [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
    std::string out = "(";
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        if (i) out += '|';
        for (char c : sorted[i]) out += regex_escaped(c);
    }
    return out + ")";
}

// The glob as a regular expression whose groups are the placeholders, in order; `order` gets
// 'g' or 's' for each group. Nothing when the glob is not one (a class such as [z-a]).
std::optional<std::regex> pattern_regex(const std::string& pattern, const GaitVocabulary& gaits,
                                        const GaitVocabulary& styles, std::string& order) {
    std::string re;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const char c = pattern[i];
        if (pattern.compare(i, 6, "{gait}") == 0) {
            re += name_group(gaits), order += 'g', i += 5;
        } else if (pattern.compare(i, 7, "{style}") == 0) {
            re += name_group(styles), order += 's', i += 6;
        } else if (c == '*') {
            re += "[^/]*";
        } else if (c == '?') {
            re += "[^/]";
        } else if (c == '[' && i + 2 < pattern.size() &&
                   pattern.find(']', i + 2) != std::string::npos) {
            const std::size_t end = pattern.find(']', i + 2);  // a ']' first is in the class
            std::string set = pattern.substr(i + 1, end - i - 1);
            if (!set.empty() && set[0] == '!') set[0] = '^';
            re += "[";
            for (char s : set)
                re += s == '\\' || s == ']' ? std::string("\\") + s : std::string(1, s);
            re += "]";
            i = end;
        } else {
            re += regex_escaped(c);
        }
    }
    try {
        return std::regex(re);
    } catch (const std::regex_error&) {
        return std::nullopt;
    }
}

// The files of the pattern's folder (relative to `dir`, as the configuration names them).
Result<std::vector<std::string>> folder_files(const std::string& dir, const std::string& pattern,
                                              const std::string& key) {
    const std::size_t slash = pattern.rfind('/');
    const std::string folder = slash == std::string::npos ? "" : pattern.substr(0, slash + 1);
    if (folder.find_first_of("*?[{") != std::string::npos)
        return Error{"label pattern " + quote_token(pattern) +
                     ": only the file name may hold * ? [ ] and {gait} {style} (" + key + ")"};
    const std::string where =
        folder.empty() ? dir : (folder.front() == '/' ? folder : dir + "/" + folder);
    std::vector<std::string> out;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(where, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!name.empty() && name.front() != '.' && it->is_regular_file(ec))
            out.push_back(folder + name);
    }
    if (ec) return Error{where + ": cannot list the folder: " + ec.message() + " (" + key + ")"};
    std::sort(out.begin(), out.end());
    return out;
}

struct LabelledFile {
    std::string file;
    ClipLabel label;
};

Result<std::vector<LabelledFile>> labelled_files(const std::string& dir, const std::string& pattern,
                                                 const GaitVocabulary& gaits,
                                                 const GaitVocabulary& styles,
                                                 const std::string& key) {
    std::string order;
    if (!pattern_regex(pattern, gaits, styles, order))
        return Error{"label pattern " + quote_token(pattern) + " is not a valid glob (" + key +
                     ")"};
    auto files = folder_files(dir, pattern, key);
    if (!files) return files.error();
    std::vector<LabelledFile> out;
    for (const std::string& f : files.value())
        if (auto label = clip_label(pattern, f, gaits, styles)) out.push_back({f, *label});
    if (out.empty())
        return Error{"label pattern " + quote_token(pattern) + " matches no file in " + dir +
                     (gaits.count() ? " for the gaits " + gaits.listed() : std::string()) +
                     (styles.count() ? " and the styles " + styles.listed() : std::string()) +
                     " (" + key + ")"};
    return out;
}

std::vector<std::string> sorted_names(const std::vector<LabelledFile>& files, bool style) {
    std::set<std::string> names;
    for (const LabelledFile& f : files) names.insert(style ? f.label.style : f.label.gait);
    return {names.begin(), names.end()};
}

}  // namespace

std::optional<ClipLabel> clip_label(const std::string& pattern, const std::string& file,
                                    const GaitVocabulary& gaits, const GaitVocabulary& styles) {
    std::string order;
    const std::optional<std::regex> re = pattern_regex(pattern, gaits, styles, order);
    std::smatch m;
    if (!re || !std::regex_match(file, m, *re)) return std::nullopt;
    ClipLabel label;
    for (std::size_t k = 0; k < order.size(); ++k)
        (order[k] == 'g' ? label.gait : label.style) = m[k + 1].str();
    return label;
}

Status data_labels_expand(const std::string& dir, DataConfig& d) {
    if (d.labels.empty()) return Ok{};
    const bool has_style = d.labels.find("{style}") != std::string::npos;
    auto files = labelled_files(dir, d.labels, d.vocabulary(), d.style_vocabulary(), kLabelsKey);
    if (!files) return files.error();
    if (d.gaits.empty())
        for (const std::string& g : sorted_names(files.value(), false))
            d.gaits.push_back({g, {}, {}});
    if (d.styles.empty() && has_style) d.styles = sorted_names(files.value(), true);
    std::set<std::string> held;  // never trained on: listed or labelled held out
    for (const GaitClips& gait : d.gaits) held.insert(gait.held_out.begin(), gait.held_out.end());
    for (const std::string& h : d.held_out_labels) {
        auto out = labelled_files(dir, h, d.vocabulary(), d.style_vocabulary(),
                                  "config data.held_out, option --held-out");
        if (!out) return out.error();
        for (const LabelledFile& f : out.value()) {
            GaitClips& gait = d.gaits[static_cast<std::size_t>(d.vocabulary().find(f.label.gait))];
            if (std::find(gait.held_out.begin(), gait.held_out.end(), f.file) ==
                gait.held_out.end())
                gait.held_out.push_back(f.file);
            held.insert(f.file);
        }
    }
    for (GaitClips& gait : d.gaits) {
        if (!gait.clips.empty()) continue;
        for (const LabelledFile& f : files.value())
            if (f.label.gait == gait.name && !held.count(f.file)) gait.clips.push_back(f.file);
        if (gait.clips.empty())
            return Error{"label pattern " + quote_token(d.labels) + " gives gait '" + gait.name +
                         "' no training clip in " + dir + " (" + kLabelsKey + ")"};
    }
    return Ok{};
}

Result<int> clip_style(const DataConfig& d, const std::string& file) {
    if (d.styles.empty()) return 0;
    const GaitVocabulary styles = d.style_vocabulary();
    const auto leaf = [](const std::string& path) {
        const std::size_t slash = path.rfind('/');
        return slash == std::string::npos ? path : path.substr(slash + 1);
    };
    // By the pattern that labelled it: the training clips' or a held-out pattern.
    std::vector<std::string> patterns = {d.labels};
    patterns.insert(patterns.end(), d.held_out_labels.begin(), d.held_out_labels.end());
    for (const std::string& p : patterns)
        if (auto label = clip_label(leaf(p), leaf(file), {}, styles))
            return styles.find(label->style);
    return Error{quote_token(file) + ": its name gives none of the styles " + styles.listed() +
                 " by the label pattern " + quote_token(d.labels) + " (" + kLabelsKey + ")"};
}

}  // namespace tdbn
