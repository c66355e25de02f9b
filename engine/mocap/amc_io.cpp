#include "mocap/amc_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <unordered_map>

#include "core/atomic_file.h"
#include "core/text_scanner.h"

namespace tdbn {
namespace {

[[noreturn]] void fail(std::size_t line, std::string what) {
    throw ParseFailure{line, std::move(what)};
}

bool is_frame_number(std::string_view t) {
    return !t.empty() &&
           std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Most degrees an angle and most units (the skeleton's length unit) a translation of a frame
// may hold: beyond them a value cannot be motion (and its square overflows in the statistics).
constexpr double kMaxAngleDegrees = 1e6, kMaxLength = 1e6;

template <class Lines>
Motion parse(Lines& scan, const Skeleton& s, const AmcReadOptions& opt) {
    std::unordered_map<std::string_view, int> joint_by_name;
    for (int j = 0; j < s.joint_count(); ++j)
        if (s.joint_channel_count(j) > 0) joint_by_name.emplace(s.joint_name(j), j);
    const int required = static_cast<int>(joint_by_name.size());
    const int nc = s.channel_count();

    bool degrees = true;
    std::string_view line;
    std::vector<std::string_view> f;
    // Header.
    while (scan.next_line(line)) {
        const std::string_view t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        if (t[0] == ':') {
            if (t == ":FULLY-SPECIFIED" || t == ":fully-specified") continue;
            if (t == ":DEGREES" || t == ":degrees") {
                degrees = true;
                continue;
            }
            if (t == ":RADIANS" || t == ":radians") {
                degrees = false;
                continue;
            }
            fail(scan.line_number(), "unknown keyword " + quote_token(t));
        }
        scan.unread();
        break;
    }
    const double to_deg = degrees ? 1.0 : 180.0 / std::numbers::pi;

    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(nc) * 512);
    std::vector<int> seen_in_frame(s.joint_count(), -1);
    long expected_number = -1;
    int frames = 0, bones_in_frame = 0;
    std::size_t frame_line = 0;
    auto close_frame = [&](std::size_t ln) {
        if (frames > 0 && bones_in_frame != required) {
            for (const auto& [name, j] : joint_by_name)
                if (seen_in_frame[j] != frames - 1)
                    fail(ln, "frame " + std::to_string(expected_number - 1) + " (line " +
                                 std::to_string(frame_line) + ") has no line for bone '" +
                                 std::string(name) + "'");
        }
    };
    while (scan.next_line(line)) {
        const std::string_view t = trim(line);
        const std::size_t ln = scan.line_number();
        if (t.empty() || t[0] == '#') continue;
        split_fields(t, f);
        if (f.size() == 1 && is_frame_number(f[0])) {
            close_frame(ln);
            const long number = parse_count(f[0], ln, "frame number", 1L << 40);
            if (expected_number >= 0 && number != expected_number)
                fail(ln, "frame number " + std::to_string(number) + " where " +
                             std::to_string(expected_number) + " was expected");
            if (frames >= opt.max_frames)
                fail(ln, "more than " + std::to_string(opt.max_frames) + " frames");
            expected_number = number + 1;
            ++frames;
            frame_line = ln;
            bones_in_frame = 0;
            values.resize(values.size() + nc, 0.0);
            continue;
        }
        if (frames == 0) fail(ln, "expected a frame number, found " + quote_token(t));
        auto it = joint_by_name.find(f[0]);
        if (it == joint_by_name.end()) {
            if (s.find_joint(f[0]) >= 0 && f.size() == 1)
                continue;  // a DOF-less bone: nothing to set
            fail(ln,
                 "unknown bone " + quote_token(f[0]) + " (not in the skeleton, or it has no DOFs)");
        }
        const int j = it->second;
        if (seen_in_frame[j] == frames - 1)
            fail(ln, "bone '" + std::string(f[0]) + "' appears twice in frame " +
                         std::to_string(expected_number - 1));
        seen_in_frame[j] = frames - 1;
        ++bones_in_frame;
        const int begin = s.channel_begin(j), count = s.joint_channel_count(j);
        if (static_cast<int>(f.size()) - 1 != count)
            fail(ln, "bone '" + std::string(f[0]) + "' has " + std::to_string(f.size() - 1) +
                         " values, the skeleton gives it " + std::to_string(count));
        double* out = values.data() + static_cast<std::size_t>(frames - 1) * nc + begin;
        for (int k = 0; k < count; ++k) {
            const double v = parse_finite(f[k + 1], ln, "a channel value");
            const bool angle = channel_is_rotation(s.channel(begin + k));
            out[k] = angle ? v * to_deg : v;
            if (!(std::fabs(out[k]) <= (angle ? kMaxAngleDegrees : kMaxLength)))
                fail(ln, "bone '" + std::string(f[0]) + "' channel " + s.channel_label(begin + k) +
                             " value " + quote_token(f[k + 1]) +
                             (angle ? " is beyond any angle of motion (at most 1e6 degrees)"
                                    : " is beyond any length of motion (at most 1e6 units)"));
        }
    }
    close_frame(scan.line_number());
    if (frames == 0) fail(std::max<std::size_t>(scan.line_number(), 1), "no frames");
    Motion m;
    m.fps = opt.fps;
    m.values = Eigen::Map<Eigen::MatrixXd>(values.data(), nc, frames);
    return m;
}

std::optional<Error> fps_problem(const AmcReadOptions& options, const std::string& source) {
    if (options.fps >= kMinFps && options.fps <= kMaxFps) return std::nullopt;
    return Error{source + ": frame rate " + short_number(options.fps) + " is outside " +
                 short_number(kMinFps) + ".." + short_number(kMaxFps)};
}

template <class Lines>
Result<Motion> parse_lines(Lines& lines, const Skeleton& skeleton, const std::string& source,
                           const AmcReadOptions& options) {
    try {
        return parse(lines, skeleton, options);
    } catch (const ParseFailure& f) {
        return Error{source + ":" + std::to_string(f.line) + ": " + f.what};
    }
}

}  // namespace

Result<Motion> amc_parse(std::string_view text, const Skeleton& skeleton, const std::string& source,
                         const AmcReadOptions& options) {
    if (auto bad = fps_problem(options, source)) return *bad;
    if (auto binary = text_reject_binary(text, source)) return *binary;
    if (auto cut = text_reject_unterminated(text, source)) return *cut;
    TextScanner lines(text);
    return parse_lines(lines, skeleton, source, options);
}

Result<Motion> amc_read(const std::string& path, const Skeleton& skeleton,
                        const AmcReadOptions& options) {
    // Streamed: a huge file is never held whole, and its first error ends the reading.
    if (auto bad = fps_problem(options, path)) return *bad;
    FileLines lines;
    if (auto st = lines.open(path); !st) return st.error();
    if (lines.size() == 0) return Error{path + ":1: empty file"};
    return parse_lines(lines, skeleton, path, options);
}

std::string amc_format(const Skeleton& s, const Motion& m) {
    std::string out;
    out.reserve(static_cast<std::size_t>(m.frame_count()) * (s.channel_count() * 12 + 200));
    out += "# written by tdbn\n:FULLY-SPECIFIED\n:DEGREES\n";
    for (int f = 0; f < m.frame_count(); ++f) {
        out += std::to_string(f + 1);
        out += '\n';
        for (int j = 0; j < s.joint_count(); ++j) {
            const int n = s.joint_channel_count(j);
            if (n == 0) continue;
            out += s.joint_name(j);
            for (int k = 0; k < n; ++k) {
                out += ' ';
                append_shortest(out, m.values(s.channel_begin(j) + k, f));
            }
            out += '\n';
        }
    }
    return out;
}

Status amc_write(const std::string& path, const Skeleton& skeleton, const Motion& motion,
                 bool overwrite) {
    if (motion.channel_count() != skeleton.channel_count())
        return Error{path + ": motion has " + std::to_string(motion.channel_count()) +
                     " channels, the skeleton " + std::to_string(skeleton.channel_count())};
    return file_write_atomic(path, amc_format(skeleton, motion), overwrite);
}

}  // namespace tdbn
