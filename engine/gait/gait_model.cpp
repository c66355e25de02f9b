#include "gait/gait_model.h"

#include "core/text_scanner.h"
#include "mocap/motion.h"
#include "models/model_file.h"

namespace tdbn {
namespace {

// Metadata that the generator cannot run on: the key, its value and the limit.
struct BadMetadata {
    std::string what;
};

[[noreturn]] void bad_metadata(const char* key, const nlohmann::json& v, const std::string& limit) {
    const std::string shown =
        v.is_primitive() ? quote_token(v.dump()) : std::string("an ") + v.type_name();
    throw BadMetadata{"metadata " + std::string(key) + " is " + shown + ", " + limit};
}

int whole_in(const nlohmann::json& meta, const char* key, int lo, int hi) {
    const nlohmann::json& v = meta.at(key);
    // Unsigned values above `hi` are out before the signed read could wrap them.
    const bool whole =
        v.is_number_integer() &&
        !(v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi));
    if (!whole || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi)
        bad_metadata(key, v,
                     "not a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v.get<std::int64_t>());
}

double real_in(const nlohmann::json& meta, const char* key, double lo, double hi) {
    const nlohmann::json& v = meta.at(key);
    if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi))
        bad_metadata(key, v, "not a number in " + short_number(lo) + ".." + short_number(hi));
    return v.get<double>();
}

// The settings of the temporal layer and the rates, checked once where they enter: ranges that
// keep memory, loops and divisions sane, and agreement with the configuration the layout and the
// tensor shapes come from.
void read_settings(const nlohmann::json& meta, GaitModel& m) {
    TopLayer& t = m.network.top;
    const TdbnConfig& cfg = m.config.model;
    m.fps = real_in(meta, "fps", kMinFps, kMaxFps);
    t.frame_step = whole_in(meta, "frame_step", 1, 1000);
    t.history = whole_in(meta, "history", 1, 64);
    t.label_units = whole_in(meta, "label_units", 1, 1000);
    t.gibbs_steps = meta.contains("gibbs_steps") ? whole_in(meta, "gibbs_steps", 1, 1000) : 10;
    const nlohmann::json& mode = meta.at("top_mode");
    if (mode != "clamped" && mode != "free")
        bad_metadata("top_mode", mode, "neither \"clamped\" nor \"free\"");
    t.mode = mode == "free" ? TopLayerMode::kFree : TopLayerMode::kClamped;
    m.network.feature_temperature = static_cast<Real>(
        real_in(meta, "feature_temperature", kMinFeatureTemperature, kMaxFeatureTemperature));
    m.normaliser.guard = real_in(meta, "normaliser_guard", 0, kMaxSdGuard);
    if (!(m.step_rate() >= kMinFps))
        bad_metadata("fps", meta.at("fps"),
                     "too low for frame_step " + std::to_string(t.frame_step) + " (under " +
                         short_number(kMinFps) + " steps per second)");
    const auto agree = [&](const char* key, bool same) {
        if (!same)
            bad_metadata(key, meta.at(key),
                         "which disagrees with the model's configuration (config.layer2)");
    };
    agree("frame_step", t.frame_step == cfg.frame_step);
    agree("history", t.history == cfg.history);
    agree("label_units", t.label_units == cfg.label_units);
    agree("top_mode", t.mode == cfg.top_mode);
}

// The name of the first tensor holding NaN or Inf once converted to the network's precision.
std::string first_non_finite_tensor(const GaitModel& m) {
    std::string bad;
    const auto check = [&bad](const std::string& name, const auto& x) {
        if (bad.empty() && !x.allFinite()) bad = name;
    };
    for (std::size_t p = 0; p < m.network.rbms.size(); ++p) {
        const std::string k = "rbm." + std::to_string(p) + ".";
        check(k + "W", m.network.rbms[p].W);
        check(k + "b", m.network.rbms[p].b);
        check(k + "c", m.network.rbms[p].c);
    }
    const TopLayer& t = m.network.top;
    check("top.A", t.A);
    check("top.W", t.W);
    check("top.b", t.b);
    check("top.B", t.B);
    check("top.V", t.V);
    check("top.c", t.c);
    check("normaliser.mean", m.normaliser.mean);
    check("normaliser.sd", m.normaliser.sd);
    check("decode.fill", m.fill);
    check("seed.features", m.seed_features);
    return bad;
}

Eigen::MatrixXd to_d(const Mat& m) { return m.cast<double>(); }
Eigen::MatrixXd to_d(const Vec& v) { return v.cast<double>(); }

nlohmann::json vec3_json(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 vec3_from(const nlohmann::json& j) {
    return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

}  // namespace

nlohmann::json skeleton_to_json(const Skeleton& s) {
    const SkeletonDesc d = s.describe();
    nlohmann::json joints = nlohmann::json::array();
    for (const JointDesc& j : d.joints) {
        nlohmann::json jj;
        jj["name"] = j.name;
        jj["parent"] = j.parent;
        jj["offset"] = vec3_json(j.offset);
        std::vector<double> axis(j.axis.data(), j.axis.data() + 9);
        jj["axis"] = axis;
        std::vector<std::string> ch;
        for (Channel c : j.channels) ch.emplace_back(channel_name(c));
        jj["channels"] = ch;
        if (!j.limits.empty()) {
            nlohmann::json lim = nlohmann::json::array();
            for (const auto& l : j.limits) lim.push_back({l.min, l.max});
            jj["limits"] = lim;
        }
        if (j.end_site) jj["end_site"] = vec3_json(*j.end_site);
        joints.push_back(jj);
    }
    nlohmann::json out = {
        {"name", d.name},
        {"metres_per_unit", d.metres_per_unit},
        {"convention", d.convention == EulerConvention::kFirstAppliedFirst ? "acclaim" : "bvh"},
        {"joints", joints}};
    // Roles found by name are found again on loading; those the data description named are kept.
    if (!d.rig.empty()) {
        nlohmann::json rig = nlohmann::json::object();
        for (const RoleAssignment& a : d.rig) rig[a.role] = a.joint;
        out["rig"] = rig;
    }
    return out;
}

Result<Skeleton> skeleton_from_json(const nlohmann::json& j, const std::string& source) {
    SkeletonDesc d;
    try {
        d.name = j.at("name").get<std::string>();
        d.metres_per_unit = j.at("metres_per_unit").get<double>();
        const std::string convention = j.at("convention").get<std::string>();
        if (convention != "acclaim" && convention != "bvh")
            return Error{source + ": skeleton convention " + quote_token(convention) +
                         " is neither acclaim nor bvh"};
        d.convention = convention == "acclaim" ? EulerConvention::kFirstAppliedFirst
                                               : EulerConvention::kFirstOutermost;
        for (const auto& jj : j.at("joints")) {
            JointDesc jd;
            jd.name = jj.at("name").get<std::string>();
            jd.parent = jj.at("parent").get<int>();
            jd.offset = vec3_from(jj.at("offset"));
            const auto axis = jj.at("axis").get<std::vector<double>>();
            if (axis.size() != 9) return Error{source + ": skeleton axis needs 9 numbers"};
            jd.axis = Eigen::Map<const Mat3>(axis.data());
            for (const auto& c : jj.at("channels").get<std::vector<std::string>>()) {
                static const char* kNames[] = {"TX", "TY", "TZ", "RX", "RY", "RZ"};
                int k = 0;
                while (k < 6 && c != kNames[k]) ++k;
                if (k == 6) return Error{source + ": unknown channel '" + c + "' in skeleton"};
                jd.channels.push_back(static_cast<Channel>(k));
            }
            if (jj.contains("limits"))
                for (const auto& l : jj.at("limits"))
                    jd.limits.push_back({l.at(0).get<double>(), l.at(1).get<double>()});
            if (jj.contains("end_site")) jd.end_site = vec3_from(jj.at("end_site"));
            d.joints.push_back(std::move(jd));
        }
        if (j.contains("rig"))
            for (const auto& [role, joint] : j.at("rig").items())
                d.rig.push_back({role, joint.get<std::string>()});
    } catch (const nlohmann::json::exception& e) {
        return Error{source + ": skeleton metadata is malformed: " + e.what()};
    }
    return skeleton_build(d, source);
}

Mat GaitModel::clip_controls(const GaitCommand& command, const Eigen::MatrixXd& raw) const {
    if (!config.turn_input || !layout.has_root_motion()) return {};
    const Eigen::RowVectorXd turn =
        turn_rate_smoothed(raw.row(layout.root_motion_begin + 2), fps, kTurnSmoothingSeconds);
    Mat out(control_count(), raw.cols());
    Vec u(control_count());
    GaitCommand c = command;
    for (Eigen::Index f = 0; f < raw.cols(); ++f) {
        c.turn_rate = turn[f];
        command_controls(c, u);
        out.col(f) = u;
    }
    return out;
}

ModelFileContents gait_model_to_file(const GaitModel& m) {
    ModelFileContents c;
    auto& meta = c.metadata;
    // Format 3 only adds the skeleton's named roles, 4 the styles: without them the file is
    // format 2.
    c.version = m.styles.count() > 0 || m.config.turn_input ? 4
                : m.skeleton.rig().assigned.empty()         ? 2
                                                            : 3;
    meta["kind"] = "tdbn-gait";
    meta["variant"] = variant_name(m.variant);
    meta["gaits"] = m.gaits.names;
    if (m.styles.count() > 0) meta["styles"] = m.styles.names;
    meta["seed"] = m.seed;
    meta["config"] = gait_config_to_json(m.config);
    meta["skeleton"] = skeleton_to_json(m.skeleton);
    nlohmann::json parts = nlohmann::json::array();
    for (std::size_t p = 0; p < m.layout.part_names.size(); ++p) {
        std::vector<std::string> labels;
        int begin = 0;
        for (std::size_t q = 0; q < p; ++q) begin += m.layout.part_sizes[q];
        for (int k = begin; k < begin + m.layout.part_sizes[p]; ++k)
            labels.push_back(feature_label(m.skeleton, m.layout, k));
        parts.push_back({{"name", m.layout.part_names[p]}, {"channels", labels}});
    }
    meta["parts"] = parts;
    meta["fps"] = m.fps;
    meta["frame_step"] = m.network.top.frame_step;
    meta["history"] = m.network.top.history;
    meta["label_units"] = m.network.top.label_units;
    meta["top_mode"] = m.network.top.mode == TopLayerMode::kClamped ? "clamped" : "free";
    meta["gibbs_steps"] = m.network.top.gibbs_steps;
    meta["feature_temperature"] = m.network.feature_temperature;
    meta["normaliser_guard"] = m.normaliser.guard;
    meta["provenance"] = m.provenance;
    meta["created_by"] = "tdbn 0.1.0";
    for (std::size_t p = 0; p < m.network.rbms.size(); ++p) {
        const std::string k = "rbm." + std::to_string(p) + ".";
        c.tensors.push_back({k + "W", to_d(m.network.rbms[p].W), true});
        c.tensors.push_back({k + "b", to_d(m.network.rbms[p].b), true});
        c.tensors.push_back({k + "c", to_d(m.network.rbms[p].c), true});
    }
    const TopLayer& t = m.network.top;
    c.tensors.push_back({"top.A", to_d(t.A), true});
    c.tensors.push_back({"top.b", to_d(t.b), true});
    if (t.mode == TopLayerMode::kClamped) {
        c.tensors.push_back({"top.W", to_d(t.W), true});
    } else {
        c.tensors.push_back({"top.B", to_d(t.B), true});
        c.tensors.push_back({"top.V", to_d(t.V), true});
        c.tensors.push_back({"top.c", to_d(t.c), true});
    }
    c.tensors.push_back({"normaliser.mean", m.normaliser.mean, false});
    c.tensors.push_back({"normaliser.sd", m.normaliser.sd, false});
    c.tensors.push_back({"decode.fill", m.fill, false});
    c.tensors.push_back({"seed.features", m.seed_features, false});
    return c;
}

Result<GaitModel> gait_model_from_file(const ModelFileContents& c, const std::string& src) {
    auto fail = [&](const std::string& what) { return Error{src + ": " + what}; };
    const auto& meta = c.metadata;
    if (meta.value("kind", "") != "tdbn-gait")
        return fail("not a gait model (metadata kind is not tdbn-gait)");
    GaitModel m;
    try {
        if (!variant_parse(meta.at("variant").get<std::string>(), m.variant))
            return fail("unknown variant");
        m.seed = meta.at("seed").get<std::uint64_t>();
        auto cfg = gait_config_parse(meta.at("config"), src + " (config)");
        if (!cfg) return cfg.error();
        m.config = cfg.value();
        // Format 1 files have no "gaits": they are the paper's walk and run.
        m.gaits = meta.contains("gaits")
                      ? GaitVocabulary{meta.at("gaits").get<std::vector<std::string>>()}
                      : gait_vocabulary_reference();
        if (auto st = gait_vocabulary_validate(m.gaits, src + ": metadata gaits"); !st)
            return st.error();
        if (m.gaits.names != m.config.data.vocabulary().names)
            return fail("metadata gaits (" + m.gaits.listed() +
                        ") disagree with its configuration's (" +
                        m.config.data.vocabulary().listed() + ")");
        m.styles = GaitVocabulary{meta.value("styles", std::vector<std::string>{})};
        if (auto st = style_vocabulary_validate(m.styles, m.gaits, src + ": metadata styles"); !st)
            return st.error();
        if (m.styles.names != m.config.data.styles)
            return fail("metadata styles disagree with its configuration's");
        auto skel = skeleton_from_json(meta.at("skeleton"), src);
        if (!skel) return skel.error();
        m.skeleton = skel.value();
        auto layout = feature_layout_build(m.skeleton, m.config.parts, m.config.root_motion,
                                           m.config.model.frame_step,
                                           angle_encoding_resolve(m.config.angles, m.skeleton));
        if (!layout) return fail(layout.error().message);
        m.layout = layout.value();
        m.provenance = meta.value("provenance", nlohmann::json::object());
        read_settings(meta, m);
        m.network.top.control_channels = m.control_count();
    } catch (const nlohmann::json::exception& e) {
        return fail(std::string("metadata is incomplete: ") + e.what());
    } catch (const BadMetadata& e) {
        return fail(e.what);
    }
    auto tensor = [&](const std::string& name, Eigen::Index rows,
                      Eigen::Index cols) -> const Eigen::MatrixXd* {
        const NamedTensor* t = c.find(name);
        if (!t || t->values.rows() != rows || t->values.cols() != cols) return nullptr;
        return &t->values;
    };
    const int nf = m.layout.feature_count();
    const int nh = m.config.model.hidden_per_part;
    m.network.part_sizes = m.layout.part_sizes;
    for (std::size_t p = 0; p < m.layout.part_sizes.size(); ++p) {
        const std::string k = "rbm." + std::to_string(p) + ".";
        const int nv = m.layout.part_sizes[p];
        const auto *W = tensor(k + "W", nv, nh), *b = tensor(k + "b", nv, 1),
                   *cc = tensor(k + "c", nh, 1);
        if (!W || !b || !cc) return fail("tensor " + k + "* is missing or has the wrong shape");
        m.network.rbms.push_back({W->cast<Real>(), b->cast<Real>(), cc->cast<Real>()});
    }
    const int nv = m.network.hidden_count();
    TopLayer& t = m.network.top;
    const int nx = t.history * nv;
    if (t.mode == TopLayerMode::kClamped) {
        const auto *A = tensor("top.A", nv, nx), *W = tensor("top.W", nv, t.control_units()),
                   *b = tensor("top.b", nv, 1);
        if (!A || !W || !b) return fail("top-layer tensors are missing or have the wrong shape");
        t.A = A->cast<Real>();
        t.W = W->cast<Real>();
        t.b = b->cast<Real>();
    } else {
        const NamedTensor* B = c.find("top.B");
        if (!B) return fail("tensor top.B is missing");
        const int fh = static_cast<int>(B->values.rows());
        const auto *A = tensor("top.A", nv, nx + t.control_units()),
                   *Bv = tensor("top.B", fh, nx + t.control_units()), *V = tensor("top.V", nv, fh),
                   *b = tensor("top.b", nv, 1), *cc = tensor("top.c", fh, 1);
        if (!A || !Bv || !V || !b || !cc)
            return fail("free top-layer tensors are missing or have the wrong shape");
        t.A = A->cast<Real>();
        t.B = Bv->cast<Real>();
        t.V = V->cast<Real>();
        t.b = b->cast<Real>();
        t.c = cc->cast<Real>();
    }
    const auto *mean = tensor("normaliser.mean", nf, 1), *sd = tensor("normaliser.sd", nf, 1),
               *fill = tensor("decode.fill", m.skeleton.channel_count(), 1),
               *seedf = tensor("seed.features", nf, t.history);
    if (!mean || !sd || !fill || !seedf)
        return fail("normaliser, fill or seed tensors are missing or have the wrong shape");
    m.normaliser.mean = *mean;
    m.normaliser.sd = *sd;
    m.fill = *fill;
    m.seed_features = *seedf;
    if (const std::string bad = first_non_finite_tensor(m); !bad.empty())
        return fail("tensor " + bad +
                    " holds a value that is NaN, infinite or too large for its precision");
    relative_references_set(m.layout, {m.fill.data(), static_cast<std::size_t>(m.fill.size())});
    return m;
}

Status gait_model_save(const std::string& path, const GaitModel& model, bool overwrite) {
    return model_file_write(path, gait_model_to_file(model), overwrite);
}

Result<GaitModel> gait_model_load(const std::string& path) {
    auto c = model_file_read(path);
    if (!c) return c.error();
    return gait_model_from_file(c.value(), path);
}

}  // namespace tdbn
