#include "mocap/bvh_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/atomic_file.h"
#include "core/text_scanner.h"

namespace tdbn {
namespace {

[[noreturn]] void fail(std::size_t line, std::string what) {
    throw ParseFailure{line, std::move(what)};
}

struct Token {
    std::string_view text;
    std::size_t line;
};

// Hierarchy tokens: words and braces, braces split off even when glued to words.
class TokenStream {
  public:
    explicit TokenStream(TextScanner& scan) : scan_(scan) {}

    Token next() {
        while (pos_ >= tokens_.size()) {
            std::string_view line;
            if (!scan_.next_line(line)) fail(scan_.line_number(), "file ends inside HIERARCHY");
            tokens_.clear();
            pos_ = 0;
            split_fields(line, fields_);
            for (auto f : fields_) {
                std::size_t i = 0;
                while (i < f.size()) {
                    if (f[i] == '{' || f[i] == '}') {
                        tokens_.push_back({f.substr(i, 1), scan_.line_number()});
                        ++i;
                        continue;
                    }
                    std::size_t j = i;
                    while (j < f.size() && f[j] != '{' && f[j] != '}') ++j;
                    tokens_.push_back({f.substr(i, j - i), scan_.line_number()});
                    i = j;
                }
            }
        }
        return tokens_[pos_++];
    }
    Token expect(std::string_view word) {
        Token t = next();
        if (t.text != word)
            fail(t.line, "expected '" + std::string(word) + "', found " + quote_token(t.text));
        return t;
    }
    // True when all tokens of the current line are consumed.
    bool line_done() const { return pos_ >= tokens_.size(); }

  private:
    TextScanner& scan_;
    std::vector<std::string_view> fields_;
    std::vector<Token> tokens_;
    std::size_t pos_ = 0;
};

Channel channel_from_bvh(const Token& t) {
    static constexpr std::pair<std::string_view, Channel> kMap[] = {
        {"Xposition", Channel::kTx}, {"Yposition", Channel::kTy}, {"Zposition", Channel::kTz},
        {"Xrotation", Channel::kRx}, {"Yrotation", Channel::kRy}, {"Zrotation", Channel::kRz}};
    for (const auto& [name, c] : kMap)
        if (t.text == name) return c;
    fail(t.line, "unknown channel " + quote_token(t.text));
}

double number(const Token& t, std::string_view what) { return parse_finite(t.text, t.line, what); }

void parse_joint(TokenStream& ts, SkeletonDesc& d, int parent, std::string name, std::size_t line) {
    if (static_cast<int>(d.joints.size()) >= kMaxJoints)
        fail(line, "more than " + std::to_string(kMaxJoints) + " joints");
    const int self = static_cast<int>(d.joints.size());
    d.joints.push_back({});
    d.joints[self].name = std::move(name);
    d.joints[self].parent = parent;
    ts.expect("{");
    bool have_offset = false, have_channels = false;
    for (;;) {
        Token t = ts.next();
        if (t.text == "}") break;
        if (t.text == "OFFSET") {
            if (have_offset) fail(t.line, "second OFFSET in joint '" + d.joints[self].name + "'");
            Vec3 o;
            for (int k = 0; k < 3; ++k) o[k] = number(ts.next(), "OFFSET");
            d.joints[self].offset = o;
            have_offset = true;
        } else if (t.text == "CHANNELS") {
            if (have_channels)
                fail(t.line, "second CHANNELS in joint '" + d.joints[self].name + "'");
            const Token n = ts.next();
            const long count = parse_count(n.text, n.line, "channel count", kMaxJointChannels);
            for (long k = 0; k < count; ++k)
                d.joints[self].channels.push_back(channel_from_bvh(ts.next()));
            have_channels = true;
        } else if (t.text == "JOINT") {
            const Token n = ts.next();
            if (n.text == "{" || n.text == "}") fail(n.line, "JOINT without a name");
            parse_joint(ts, d, self, std::string(n.text), n.line);
        } else if (t.text == "End") {
            ts.expect("Site");
            ts.expect("{");
            ts.expect("OFFSET");
            Vec3 o;
            for (int k = 0; k < 3; ++k) o[k] = number(ts.next(), "End Site OFFSET");
            ts.expect("}");
            if (d.joints[self].end_site)
                fail(t.line, "second End Site in joint '" + d.joints[self].name + "'");
            d.joints[self].end_site = o;
        } else {
            fail(t.line,
                 "unexpected " + quote_token(t.text) + " in joint '" + d.joints[self].name + "'");
        }
    }
    if (!have_offset) fail(line, "joint '" + d.joints[self].name + "' has no OFFSET");
}

BvhData parse(std::string_view text, const std::string& source, const BvhReadOptions& opt) {
    TextScanner scan(text);
    TokenStream ts(scan);
    SkeletonDesc d;
    d.metres_per_unit = opt.metres_per_unit;
    d.convention = EulerConvention::kFirstOutermost;
    ts.expect("HIERARCHY");
    const Token root = ts.expect("ROOT");
    const Token name = ts.next();
    parse_joint(ts, d, -1, std::string(name.text), root.line);
    if (!ts.line_done()) {
        const Token extra = ts.next();
        fail(extra.line, "unexpected " + quote_token(extra.text) + " after the root joint");
    }
    auto built = skeleton_build(d, source);
    if (!built) throw ParseFailure{root.line, built.error().message.substr(source.size() + 2)};
    BvhData out;
    out.skeleton = std::move(built).value();

    std::string_view line;
    std::vector<std::string_view> f;
    auto next_content = [&](const char* what) {
        while (scan.next_line(line)) {
            if (!trim(line).empty()) return;
        }
        fail(scan.line_number(), std::string("file ends before ") + what);
    };
    next_content("MOTION");
    if (trim(line) != "MOTION")
        fail(scan.line_number(), "expected 'MOTION', found " + quote_token(trim(line)));
    next_content("'Frames:'");
    split_fields(line, f);
    if (f.size() != 2 || f[0] != "Frames:")
        fail(scan.line_number(), "expected 'Frames: N', found " + quote_token(trim(line)));
    const std::size_t frames_line = scan.line_number();
    const long frames = parse_count(f[1], frames_line, "frame count", opt.max_frames);
    next_content("'Frame Time:'");
    split_fields(line, f);
    if (f.size() != 3 || f[0] != "Frame" || f[1] != "Time:")
        fail(scan.line_number(),
             "expected 'Frame Time: seconds', found " + quote_token(trim(line)));
    const double dt = parse_finite(f[2], scan.line_number(), "frame time");
    if (!(dt > 0)) fail(scan.line_number(), "frame time must be positive");
    if (!(1.0 / dt >= kMinFps && 1.0 / dt <= kMaxFps))
        fail(scan.line_number(), "frame time " + quote_token(f[2]) + " is " +
                                     short_number(1.0 / dt) + " frames per second, outside " +
                                     short_number(kMinFps) + ".." + short_number(kMaxFps));
    const int nc = out.skeleton.channel_count();
    // Each frame takes at least one character and one separator per channel: the frame count
    // cannot exceed what the rest of the file holds, so a lying count allocates nothing.
    const std::size_t rest = text.size() - std::min(text.size(), scan.position());
    const std::size_t room = nc > 0 ? (rest + 1) / (2 * static_cast<std::size_t>(nc)) : 0;
    if (static_cast<std::size_t>(frames) > room)
        fail(frames_line, "Frames: " + std::to_string(frames) + " is more than the " +
                              std::to_string(rest) + " bytes after it can hold (at most " +
                              std::to_string(room) + " frames of " + std::to_string(nc) +
                              " channels)");
    out.motion.fps = 1.0 / dt;
    out.motion.values.resize(nc, frames);
    for (long fr = 0; fr < frames; ++fr) {
        next_content("all frames are read");
        split_fields(line, f);
        if (static_cast<int>(f.size()) != nc)
            fail(scan.line_number(), "frame " + std::to_string(fr) + " has " +
                                         std::to_string(f.size()) + " values, the hierarchy has " +
                                         std::to_string(nc) + " channels");
        for (int c = 0; c < nc; ++c) {
            const double v = parse_finite(f[c], scan.line_number(), "a channel value");
            // Beyond 1e6 degrees or units a value cannot be motion (issue 27, as in AMC).
            const bool angle = channel_is_rotation(out.skeleton.channel(c));
            if (!(std::fabs(v) <= 1e6))
                fail(scan.line_number(),
                     "channel " + out.skeleton.channel_label(c) + " value " + quote_token(f[c]) +
                         (angle ? " is beyond any angle of motion (at most 1e6 degrees)"
                                : " is beyond any length of motion (at most 1e6 units)"));
            out.motion.values(c, fr) = v;
        }
    }
    while (scan.next_line(line))
        if (!trim(line).empty())
            fail(scan.line_number(),
                 "data after the last frame (Frames: says " + std::to_string(frames) + ")");
    return out;
}

std::string_view bvh_channel_name(Channel c) {
    static constexpr std::string_view kNames[] = {"Xposition", "Yposition", "Zposition",
                                                  "Xrotation", "Yrotation", "Zrotation"};
    return kNames[static_cast<int>(c)];
}

void format_joint(const Skeleton& s, int j, int depth, std::string& out) {
    const std::string pad(static_cast<std::size_t>(depth) * 2, ' ');
    out += pad + (j == 0 ? "ROOT " : "JOINT ") + s.joint_name(j) + "\n" + pad + "{\n";
    out += pad + "  OFFSET";
    for (int k = 0; k < 3; ++k) {
        out += ' ';
        append_shortest(out, s.offset(j)[k]);
    }
    out += "\n" + pad + "  CHANNELS " + std::to_string(s.joint_channel_count(j));
    for (int c = s.channel_begin(j); c < s.channel_begin(j + 1); ++c) {
        out += ' ';
        out += bvh_channel_name(s.channel(c));
    }
    out += '\n';
    for (int k = j + 1; k < s.joint_count(); ++k)
        if (s.parent(k) == j) format_joint(s, k, depth + 1, out);
    if (s.has_end_site(j)) {
        out += pad + "  End Site\n" + pad + "  {\n" + pad + "    OFFSET";
        for (int k = 0; k < 3; ++k) {
            out += ' ';
            append_shortest(out, s.end_site(j)[k]);
        }
        out += "\n" + pad + "  }\n";
    }
    out += pad + "}\n";
}

}  // namespace

Result<BvhData> bvh_parse(std::string_view text, const std::string& source,
                          const BvhReadOptions& options) {
    if (!(options.metres_per_unit > 0) || !std::isfinite(options.metres_per_unit))
        return Error{source + ": unit must be positive"};
    if (auto binary = text_reject_binary(text, source)) return *binary;
    if (auto cut = text_reject_unterminated(text, source)) return *cut;
    try {
        return parse(text, source, options);
    } catch (const ParseFailure& f) {
        return Error{source + ":" + std::to_string(f.line) + ": " + f.what};
    }
}

Result<BvhData> bvh_read(const std::string& path, const BvhReadOptions& options) {
    auto text = file_read_all(path);
    if (!text) return text.error();
    if (text.value().empty()) return Error{path + ":1: empty file"};
    return bvh_parse(text.value(), path, options);
}

Result<std::string> bvh_format(const Skeleton& s, const Motion& m) {
    if (s.convention() != EulerConvention::kFirstOutermost)
        return Error{"BVH writer needs a BVH-convention skeleton (convert with bvh_from_acclaim)"};
    for (int j = 0; j < s.joint_count(); ++j)
        if (!s.axis(j).isIdentity(1e-12))
            return Error{"BVH writer: joint '" + s.joint_name(j) + "' has a local axis frame"};
    if (m.channel_count() != s.channel_count())
        return Error{"BVH writer: motion does not match skeleton"};
    std::string out = "HIERARCHY\n";
    format_joint(s, 0, 0, out);
    out += "MOTION\nFrames: " + std::to_string(m.frame_count()) + "\nFrame Time: ";
    append_shortest(out, 1.0 / m.fps);
    out += '\n';
    for (int f = 0; f < m.frame_count(); ++f) {
        for (int c = 0; c < m.channel_count(); ++c) {
            if (c) out += ' ';
            append_shortest(out, m.values(c, f));
        }
        out += '\n';
    }
    return out;
}

Status bvh_write(const std::string& path, const Skeleton& skeleton, const Motion& motion,
                 bool overwrite) {
    auto text = bvh_format(skeleton, motion);
    if (!text) return Error{path + ": " + text.error().message};
    return file_write_atomic(path, text.value(), overwrite);
}

}  // namespace tdbn
