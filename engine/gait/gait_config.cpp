#include "gait/gait_config.h"

#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <type_traits>

#include "core/text_scanner.h"

namespace tdbn {
namespace {

struct ConfigError {
    std::string what;
};

constexpr double kFloatMax = 3.4028234663852886e38;

bool whole_int(double v) {
    return std::isfinite(v) && v == std::floor(v) && v >= -2147483648.0 && v <= 2147483647.0;
}

// Reads keys of one JSON object, remembering which were used, so leftovers can be reported.
class Section {
  public:
    Section(const nlohmann::json& j, std::string path) : j_(j), path_(std::move(path)) {
        if (!j_.is_object()) throw ConfigError{path_ + " must be an object"};
    }
    template <class T>
    void get(const char* key, T& out) {
        used_.insert(key);
        if (!j_.contains(key)) return;
        const nlohmann::json& v = j_.at(key);
        if constexpr (std::is_same_v<T, int>) {
            // 30.5 is not 30: a whole number, in the range of an int.
            if (v.is_number() && !whole_int(v.get<double>()))
                throw ConfigError{path_ + "." + key + " must be a whole number, not " +
                                  quote_token(v.dump())};
        } else if constexpr (std::is_same_v<T, std::vector<int>>) {
            if (v.is_array())
                for (const auto& e : v)
                    if (e.is_number() && !whole_int(e.get<double>()))
                        throw ConfigError{path_ + "." + key + " must list whole numbers, not " +
                                          quote_token(e.dump())};
        } else if constexpr (std::is_same_v<T, float>) {
            // A value the model file could not hold (it stores floats) is refused here.
            if (v.is_number() && !(std::fabs(v.get<double>()) <= kFloatMax))
                throw ConfigError{path_ + "." + key + " must be a number within +-3.4e38, not " +
                                  quote_token(v.dump())};
        }
        try {
            out = v.get<T>();
        } catch (const nlohmann::json::exception&) {
            throw ConfigError{path_ + "." + key + " has the wrong type"};
        }
    }
    const nlohmann::json* child(const char* key) {
        used_.insert(key);
        return j_.contains(key) ? &j_.at(key) : nullptr;
    }
    std::string path(const char* key) const { return path_ + "." + key; }
    void finish() const {
        for (const auto& [k, v] : j_.items())
            if (!used_.count(k)) throw ConfigError{"unknown key " + path_ + "." + k};
    }

  private:
    const nlohmann::json& j_;
    std::string path_;
    std::set<std::string> used_;
};

void require(bool ok, const std::string& what) {
    if (!ok) throw ConfigError{what};
}

// File and part names go into the model file (JSON): they must be UTF-8.
void require_utf8(const std::string& text, const std::string& what) {
    require(utf8_valid(text), what + " " + quote_token(text) + " is not valid UTF-8");
}

void read_schedule(Section& s, TrainingSchedule& t, const std::string& name) {
    s.get("epochs", t.epochs);
    s.get("batch_size", t.batch_size);
    s.get("samples_per_epoch", t.samples_per_epoch);
    s.get("learning_rate", t.learning_rate);
    s.get("momentum_initial", t.momentum_initial);
    s.get("momentum_final", t.momentum_final);
    s.get("momentum_switch_epoch", t.momentum_switch_epoch);
    s.get("decay", t.decay);
    s.get("init_sd", t.init_sd);
    s.get("temperature_initial", t.temperature_initial);
    s.get("temperature_factor", t.temperature_factor);
    s.get("temperature_every", t.temperature_every);
}

void check_schedule(const TrainingSchedule& t, const std::string& name) {
    require(t.epochs >= 0 && t.epochs <= 1000000, name + ".epochs must be in 0..1000000");
    require(t.batch_size >= 1 && t.batch_size <= 100000, name + ".batch_size must be in 1..100000");
    require(t.samples_per_epoch >= 0 && t.samples_per_epoch <= 10000000,
            name + ".samples_per_epoch must be in 0..10000000");
    require(t.learning_rate > 0 && t.learning_rate < 10,
            name + ".learning_rate must be in (0, 10)");
    require(t.momentum_initial >= 0 && t.momentum_initial < 1,
            name + ".momentum_initial must be in [0, 1)");
    require(t.momentum_final >= 0 && t.momentum_final < 1,
            name + ".momentum_final must be in [0, 1)");
    require(t.momentum_switch_epoch >= 0, name + ".momentum_switch_epoch must be >= 0");
    require(t.decay >= 0 && t.decay < 1, name + ".decay must be in [0, 1)");
    require(t.init_sd >= 0 && t.init_sd < 10, name + ".init_sd must be in [0, 10)");
    require(t.temperature_initial > 0 && t.temperature_initial <= kMaxTemperature,
            name + ".temperature_initial must be in (0, 1000]");
    require(t.temperature_factor > 0 && t.temperature_factor <= 1,
            name + ".temperature_factor must be in (0, 1]");
    require(t.temperature_every >= 1, name + ".temperature_every must be >= 1");
}

nlohmann::json schedule_json(const TrainingSchedule& t) {
    return {{"epochs", t.epochs},
            {"batch_size", t.batch_size},
            {"samples_per_epoch", t.samples_per_epoch},
            {"learning_rate", t.learning_rate},
            {"momentum_initial", t.momentum_initial},
            {"momentum_final", t.momentum_final},
            {"momentum_switch_epoch", t.momentum_switch_epoch},
            {"decay", t.decay},
            {"init_sd", t.init_sd},
            {"temperature_initial", t.temperature_initial},
            {"temperature_factor", t.temperature_factor},
            {"temperature_every", t.temperature_every}};
}

// "walk": [...], "run": [...], "held_out_walk": [...], "held_out_run": [...] (earlier versions).
void read_two_gait_data(Section& s, DataConfig& d) {
    GaitClips walk{"walk", {}, {}}, run{"run", {}, {}};
    s.get("walk", walk.clips);
    s.get("run", run.clips);
    s.get("held_out_walk", walk.held_out);
    s.get("held_out_run", run.held_out);
    d.gaits = {walk, run};
}

void read_gaits(const nlohmann::json& list, DataConfig& d) {
    require(list.is_array(),
            "config.data.gaits must be an array of {\"name\", \"clips\", \"held_out\"}");
    d.gaits.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
        Section g(list[i], "config.data.gaits[" + std::to_string(i) + "]");
        GaitClips clips;
        g.get("name", clips.name);
        g.get("clips", clips.clips);
        g.get("held_out", clips.held_out);
        g.finish();
        d.gaits.push_back(std::move(clips));
    }
}

// "rig": {"left_ankle": "Foot_L", ...}: roles named to joints (mocap/rig.h).
void read_rig(const nlohmann::json& j, DataConfig& d) {
    require(j.is_object(), "config.data.rig must be an object of role: joint name");
    for (const auto& [role, joint] : j.items()) {
        require(role_parse(role).has_value(), "config.data.rig: unknown role '" + role +
                                                  "' (roles: " + role_names_listed() + ")");
        require(joint.is_string() && !joint.get<std::string>().empty(),
                "config.data.rig." + role + " must name a joint");
        d.rig.push_back({role, joint.get<std::string>()});
    }
}

// A data section describes a data set as a whole: what it leaves out is derived from it.
void read_data(const nlohmann::json& j, DataConfig& d) {
    Section s(j, "config.data");
    d = DataConfig{};
    d.seed_clip.clear();
    d.seed_frames.clear();
    d.gaits.clear();
    s.get("skeleton", d.skeleton);
    s.get("fps", d.fps);
    s.get("bvh_unit", d.bvh_unit);
    s.get("seed_clip", d.seed_clip);
    s.get("seed_frames", d.seed_frames);
    if (const auto* rig = s.child("rig")) read_rig(*rig, d);
    s.get("labels", d.labels);
    s.get("styles", d.styles);
    s.get("held_out", d.held_out_labels);
    const bool two_gait_form = j.contains("walk") || j.contains("run") ||
                               j.contains("held_out_walk") || j.contains("held_out_run");
    if (const auto* gaits = s.child("gaits")) {
        require(!two_gait_form,
                "config.data: give either \"gaits\" or the older \"walk\"/\"run\" lists, not both");
        read_gaits(*gaits, d);
    } else if (d.labels.empty()) {
        read_two_gait_data(s, d);
    }
    s.finish();
}

// The temporal layer's weights follow from the sizes above (A: visible x history * visible, and
// in free mode B and V beside it): each size is in range, their product must be too.
void check_top_layer_size(const GaitConfig& c) {
    const TdbnConfig& m = c.model;
    const double parts = c.parts.empty() ? kRigBodyParts : static_cast<double>(c.parts.size());
    const double visible = parts * m.hidden_per_part;
    const double past = visible * m.history;
    const double weights =
        visible * past +
        (m.top_mode == TopLayerMode::kFree ? m.free_hidden * (past + 2 * visible) : 0.0);
    require(weights <= kMaxTopLayerWeights,
            "config.layer1.hidden " + std::to_string(m.hidden_per_part) + " for " +
                short_number(parts) + " parts with config.layer2.history " +
                std::to_string(m.history) + ": the temporal layer would hold " +
                short_number(weights) + " weights, more than the limit of " +
                std::to_string(static_cast<long long>(kMaxTopLayerWeights)));
}

std::size_t occurrences(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
        ++n;
    return n;
}

// A label pattern holds {gait} once and {style} at most once; styles need {style}.
void check_labels(const DataConfig& d) {
    const std::string key = "config.data.labels (option --labels)";
    if (d.labels.empty()) {
        require(d.held_out_labels.empty(),
                "config.data.held_out (option --held-out with {gait}): label patterns need "
                "config.data.labels (option --labels)");
        require(d.styles.empty(),
                "config.data.styles (option --style): a clip's style comes from its name: give "
                "config.data.labels (option --labels) with {style}");
        return;
    }
    require_utf8(d.labels, key);
    require(occurrences(d.labels, "{gait}") == 1 && occurrences(d.labels, "{style}") <= 1,
            key + " " + quote_token(d.labels) +
                " must hold {gait} once and {style} at most once, e.g. "
                "\"dataset-2_{gait}_{style}_*.bvh\"");
    require(d.styles.empty() || occurrences(d.labels, "{style}") == 1,
            key + " " + quote_token(d.labels) + " has no {style} to read config.data.styles by");
    for (const std::string& h : d.held_out_labels) {
        require_utf8(h, "config.data.held_out");
        require(occurrences(h, "{gait}") == 1 && occurrences(h, "{style}") <= 1,
                "config.data.held_out (option --held-out) " + quote_token(h) +
                    ": a label pattern holds {gait} once and {style} at most once");
    }
}

// The rules every configuration keeps, however it was assembled.
void check_data(const GaitConfig& c) {
    const DataConfig& d = c.data;
    require(!d.skeleton.empty(), "config.data.skeleton names no file");
    require(d.fps > 0 && d.fps <= 10000, "config.data.fps must be in (0, 10000]");
    check_labels(d);
    // With labels, the gaits may still be read from the data folder (gait/clip_labels.h).
    if (!d.labels.empty() && d.gaits.empty()) return;
    if (auto st = gait_vocabulary_validate(d.vocabulary(), "config.data.gaits"); !st)
        throw ConfigError{st.error().message};
    if (auto st =
            style_vocabulary_validate(d.style_vocabulary(), d.vocabulary(), "config.data.styles");
        !st)
        throw ConfigError{st.error().message};
    require_utf8(d.skeleton, "config.data.skeleton");
    require_utf8(d.seed_clip, "config.data.seed_clip");
    std::map<std::string, std::string> part_of;  // bone -> its body part
    for (const BodyPart& p : c.parts) {
        require_utf8(p.name, "config.features.parts[].name");
        for (const std::string& b : p.bones) {
            require_utf8(b, "config.features.parts[].bones");
            const auto [it, fresh] = part_of.emplace(b, p.name);
            require(fresh, "config.features.parts: bone " + quote_token(b) +
                               " is listed in two body parts (" + quote_token(it->second) +
                               " and " + quote_token(p.name) + ")");
        }
    }
    // Each file is one clip of one gait: training or held out, never both, never twice.
    std::map<std::string, std::string> owner;  // file -> "gait 'walk'" or "held-out of 'walk'"
    for (const GaitClips& g : d.gaits) {
        require(!g.clips.empty() || !d.labels.empty(),
                "config.data.gaits: gait '" + g.name + "' lists no training clips");
        for (const auto* list : {&g.clips, &g.held_out})
            for (const std::string& f : *list) {
                require(!f.empty(),
                        "config.data.gaits: gait '" + g.name + "' lists an empty file name");
                require_utf8(f, "config.data.gaits: a clip of gait '" + g.name + "'");
                const std::string here = list == &g.clips
                                             ? "the training clips of '" + g.name + "'"
                                             : "the held-out clips of '" + g.name + "'";
                const auto [it, fresh] = owner.emplace(f, here);
                require(fresh, "config.data.gaits: clip " + quote_token(f) + " is listed in " +
                                   it->second +
                                   (it->second == here ? " twice" : " and in " + here) +
                                   " (each clip belongs to one list, once)");
            }
    }
    if (!d.seed_frames.empty()) {
        require(static_cast<int>(d.seed_frames.size()) == c.model.history,
                "config.data.seed_frames must list layer2.history (" +
                    std::to_string(c.model.history) + ") frames");
        for (std::size_t k = 0; k < d.seed_frames.size(); ++k) {
            const int f = d.seed_frames[k];
            require(f >= 0 && f <= 100000000, "config.data.seed_frames must be in 0..100000000");
            if (k > 0 && f <= d.seed_frames[k - 1])
                throw ConfigError{
                    "config.data.seed_frames must be in increasing order, oldest "
                    "first (" +
                    std::to_string(f) + " after " + std::to_string(d.seed_frames[k - 1]) + ")"};
        }
    }
}

// The ranges of every number (the model reader's among them: gait/gait_config.h), for a
// configuration however it was assembled.
void check_ranges(const GaitConfig& c) {
    const TdbnConfig& m = c.model;
    require(!c.turn_input || c.root_motion,
            "config.features.turn_input needs config.features.root_motion (the heading rate it is "
            "learned from is a root-motion channel)");
    require(c.sd_guard >= 0 && c.sd_guard <= kMaxSdGuard,
            "config.features.sd_guard must be in 0..1e6");
    require(c.data.bvh_unit >= kMinUnitMetres && c.data.bvh_unit <= kMaxUnitMetres,
            "config.data.bvh_unit (metres per BVH length unit) must be in 1e-6..1000");
    require(m.hidden_per_part >= 1 && m.hidden_per_part <= 10000,
            "config.layer1.hidden must be in 1..10000");
    check_schedule(m.layer1, "config.layer1");
    check_schedule(m.layer2, "config.layer2");
    require(m.history >= 1 && m.history <= 64, "config.layer2.history must be in 1..64");
    require(m.frame_step >= 1 && m.frame_step <= 1000,
            "config.layer2.frame_step must be in 1..1000");
    require(m.label_units >= 1 && m.label_units <= 1000,
            "config.layer2.label_units must be in 1..1000");
    require(m.free_hidden >= 1 && m.free_hidden <= 10000,
            "config.layer2.free_hidden must be in 1..10000");
    require(m.free_gibbs_steps >= 1 && m.free_gibbs_steps <= 1000,
            "config.layer2.free_gibbs_steps must be in 1..1000");
    require(m.feature_temperature >= kMinFeatureTemperature &&
                m.feature_temperature <= kMaxFeatureTemperature,
            "config.layer2.feature_temperature must be in 0.01..100");
    require(m.alpha_r >= 0 && m.alpha_r < 1, "config.sesm.alpha_r must be in [0, 1)");
    require(m.alpha_s >= 0 && m.alpha_s < 1, "config.sesm.alpha_s must be in [0, 1)");
    require(m.sesm_gain > 0 && m.sesm_gain <= kMaxSesmGain, "config.sesm.gain must be in (0, 1e6]");
    require(c.generation.temperature > 0 && c.generation.temperature <= kMaxTemperature,
            "config.generation.temperature must be in (0, 1000]");
}

// Every rule of a configuration: what parsing checks, and what gait_config_validate checks.
void check_all(const GaitConfig& c) {
    check_ranges(c);
    check_top_layer_size(c);
    check_data(c);
}

GaitConfig parse(const nlohmann::json& j) {
    GaitConfig c;
    Section top(j, "config");
    if (const auto* d = top.child("data")) read_data(*d, c.data);
    if (const auto* f = top.child("features")) {
        Section s(*f, "config.features");
        s.get("sd_guard", c.sd_guard);
        s.get("root_motion", c.root_motion);
        s.get("turn_input", c.turn_input);
        std::string angles(angle_encoding_name(c.angles));
        s.get("angles", angles);
        const auto encoding = angle_encoding_parse(angles);
        require(encoding.has_value(),
                "config.features.angles must be \"auto\", \"euler\" or "
                "\"relative\", not " +
                    quote_token(angles));
        c.angles = *encoding;
        if (const auto* parts = s.child("parts")) {
            require(parts->is_array(), "config.features.parts must be an array");
            c.parts.clear();
            for (const auto& p : *parts) {
                Section ps(p, "config.features.parts[]");
                BodyPart bp;
                ps.get("name", bp.name);
                ps.get("bones", bp.bones);
                ps.finish();
                require(!bp.name.empty() && !bp.bones.empty(),
                        "every body part needs a name and bones");
                c.parts.push_back(bp);
            }
        }
        s.finish();
    }
    TdbnConfig& m = c.model;
    if (const auto* l1 = top.child("layer1")) {
        Section s(*l1, "config.layer1");
        s.get("hidden", m.hidden_per_part);
        read_schedule(s, m.layer1, "config.layer1");
        s.finish();
    }
    if (const auto* l2 = top.child("layer2")) {
        Section s(*l2, "config.layer2");
        std::string mode = m.top_mode == TopLayerMode::kClamped ? "clamped" : "free";
        s.get("mode", mode);
        require(mode == "clamped" || mode == "free",
                "config.layer2.mode must be \"clamped\" or \"free\"");
        m.top_mode = mode == "clamped" ? TopLayerMode::kClamped : TopLayerMode::kFree;
        s.get("history", m.history);
        s.get("frame_step", m.frame_step);
        s.get("label_units", m.label_units);
        s.get("free_hidden", m.free_hidden);
        s.get("free_gibbs_steps", m.free_gibbs_steps);
        s.get("feature_temperature", m.feature_temperature);
        read_schedule(s, m.layer2, "config.layer2");
        s.finish();
    }
    if (const auto* se = top.child("sesm")) {
        Section s(*se, "config.sesm");
        s.get("alpha_r", m.alpha_r);
        s.get("alpha_s", m.alpha_s);
        s.get("gain", m.sesm_gain);
        s.finish();
    }
    if (const auto* g = top.child("generation")) {
        Section s(*g, "config.generation");
        s.get("temperature", c.generation.temperature);
        s.get("seed_clip", c.data.seed_clip);  // earlier versions kept the seed here
        s.get("seed_frames", c.data.seed_frames);
        s.finish();
    }
    check_all(c);
    top.finish();
    return c;
}

}  // namespace

double layer2_updates_over_reference(const TrainingSchedule& layer2, long frames) {
    const double windows = layer2.samples_per_epoch > 0 ? layer2.samples_per_epoch : frames;
    return windows / kReferenceTrainingFrames;
}

Result<GaitConfig> gait_config_parse(const nlohmann::json& j, const std::string& source) {
    try {
        return parse(j);
    } catch (const ConfigError& e) {
        return Error{source + ": " + e.what};
    }
}

Status gait_config_validate(const GaitConfig& c, const std::string& source) {
    try {
        check_all(c);
    } catch (const ConfigError& e) {
        return Error{source + ": " + e.what};
    }
    return Ok{};
}

GaitVocabulary DataConfig::vocabulary() const {
    GaitVocabulary v;
    for (const GaitClips& g : gaits) v.names.push_back(g.name);
    return v;
}

std::vector<int> DataConfig::seed_frames_or_default(int history, int frame_step) const {
    if (!seed_frames.empty()) return seed_frames;
    std::vector<int> frames;
    for (int k = 0; k < history; ++k) frames.push_back(k * frame_step);
    return frames;
}

const std::string& DataConfig::seed_clip_or_default() const {
    static const std::string none;
    if (!seed_clip.empty()) return seed_clip;
    return gaits.empty() || gaits.front().clips.empty() ? none : gaits.front().clips.front();
}

Result<GaitConfig> gait_config_load(const std::string& path) {
    auto text = file_read_all(path, 16u << 20);
    if (!text) return text.error();
    return gait_config_parse_text(text.value(), path);
}

// Byte offset of the `index`-th key (from 1) of JSON text `t`: the strings followed by ':'.
static std::size_t json_key_offset(std::string_view t, std::size_t index) {
    std::size_t seen = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] != '"') continue;
        const std::size_t open = i;
        for (++i; i < t.size() && t[i] != '"'; ++i)
            if (t[i] == '\\') ++i;
        std::size_t next = i + 1;
        while (next < t.size() && std::isspace(static_cast<unsigned char>(t[next]))) ++next;
        if (next < t.size() && t[next] == ':' && ++seen == index) return open;
    }
    return t.size();
}

Result<GaitConfig> gait_config_parse_text(std::string_view t, const std::string& path) {
    const auto line_at = [&](std::size_t byte) {
        return std::to_string(1 +
                              std::count(t.begin(), t.begin() + std::min(byte, t.size()), '\n'));
    };
    // A key given twice in one object would silently replace the first: refused, naming it and
    // the line of its second use (the how-manyth key of the text it is).
    std::vector<std::set<std::string>> keys;
    std::string twice;
    std::size_t key_count = 0, twice_index = 0;
    const auto on_event = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        if (event == E::object_start) keys.emplace_back();
        if (event == E::object_end && !keys.empty()) keys.pop_back();
        if (event == E::key) ++key_count;
        if (event == E::key && !keys.empty() &&
            !keys.back().insert(parsed.get<std::string>()).second && twice.empty()) {
            twice = parsed.get<std::string>();
            twice_index = key_count;
        }
        return true;
    };
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(t, on_event);
    } catch (const nlohmann::json::parse_error& e) {
        return Error{path + ":" + line_at(e.byte) + ": invalid JSON: " + e.what()};
    } catch (const nlohmann::json::out_of_range& e) {
        // "number overflow parsing '1e400'": the line of the first such token.
        const std::string what = e.what();
        const std::size_t q = what.find('\'');
        const std::string token = q == std::string::npos
                                      ? std::string()
                                      : what.substr(q + 1, what.find('\'', q + 1) - q - 1);
        const std::size_t at = token.empty() ? std::string::npos : t.find(token);
        return Error{path + (at == std::string::npos ? "" : ":" + line_at(at)) + ": the number " +
                     quote_token(token) + " is beyond the range of a double"};
    } catch (const nlohmann::json::exception& e) {
        return Error{path + ": invalid JSON: " + e.what()};
    }
    if (!twice.empty())
        return Error{path + ":" + line_at(json_key_offset(t, twice_index)) + ": the key " +
                     quote_token(twice) +
                     " is given twice in one object (the second would replace the first)"};
    return gait_config_parse(j, path);
}

nlohmann::json gait_config_to_json(const GaitConfig& c) {
    nlohmann::json parts = nlohmann::json::array();
    for (const auto& p : c.parts) parts.push_back({{"name", p.name}, {"bones", p.bones}});
    const TdbnConfig& m = c.model;
    nlohmann::json l1 = schedule_json(m.layer1);
    l1["hidden"] = m.hidden_per_part;
    nlohmann::json l2 = schedule_json(m.layer2);
    l2["mode"] = m.top_mode == TopLayerMode::kClamped ? "clamped" : "free";
    l2["history"] = m.history;
    l2["frame_step"] = m.frame_step;
    l2["label_units"] = m.label_units;
    l2["free_hidden"] = m.free_hidden;
    l2["free_gibbs_steps"] = m.free_gibbs_steps;
    l2["feature_temperature"] = m.feature_temperature;
    nlohmann::json gaits = nlohmann::json::array();
    for (const GaitClips& g : c.data.gaits)
        gaits.push_back({{"name", g.name}, {"clips", g.clips}, {"held_out", g.held_out}});
    nlohmann::json data = {{"skeleton", c.data.skeleton},
                           {"fps", c.data.fps},
                           {"gaits", gaits},
                           {"seed_clip", c.data.seed_clip},
                           {"seed_frames", c.data.seed_frames}};
    if (c.data.bvh_unit != DataConfig{}.bvh_unit) data["bvh_unit"] = c.data.bvh_unit;
    if (!c.data.labels.empty()) data["labels"] = c.data.labels;
    if (!c.data.styles.empty()) data["styles"] = c.data.styles;
    if (!c.data.held_out_labels.empty()) data["held_out"] = c.data.held_out_labels;
    if (!c.data.rig.empty()) {
        nlohmann::json rig = nlohmann::json::object();
        for (const RoleAssignment& a : c.data.rig) rig[a.role] = a.joint;
        data["rig"] = rig;
    }
    nlohmann::json features = {{"sd_guard", c.sd_guard}, {"root_motion", c.root_motion}};
    if (c.turn_input) features["turn_input"] = true;
    if (!c.parts.empty()) features["parts"] = parts;
    if (c.angles != AngleEncoding::kAuto) features["angles"] = angle_encoding_name(c.angles);
    return {{"data", data},
            {"features", features},
            {"layer1", l1},
            {"layer2", l2},
            {"sesm", {{"alpha_r", m.alpha_r}, {"alpha_s", m.alpha_s}, {"gain", m.sesm_gain}}},
            {"generation", {{"temperature", c.generation.temperature}}}};
}

}  // namespace tdbn
