#pragma once
// Reads exported motion files back and compares their numbers with the motion they should hold.
// The writers print shortest round-trip numbers, so channel values must come back exactly; each
// check returns "" when the file holds `expected`, else the first difference found.

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gait/gait_vocabulary.h"
#include "mocap/amc_io.h"
#include "mocap/bvh_io.h"
#include "mocap/forward_kinematics.h"
#include "mocap/motion_convert.h"

namespace tdbn::test {

namespace detail {
inline std::string value_mismatch(const std::string& path, int frame, const std::string& what,
                                  double got, double want) {
    std::ostringstream s;
    s.precision(17);
    s << path << ": frame " << frame << ", " << what << " is " << got
      << ", the generated motion has " << want;
    return s.str();
}

// The first channel value of `got` that differs from `want` (same shape required), or "".
inline std::string values_differ(const std::string& path, const Skeleton& s,
                                 const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
    if (got.rows() != want.rows() || got.cols() != want.cols())
        return path + ": " + std::to_string(got.rows()) + " channels x " +
               std::to_string(got.cols()) + " frames, expected " + std::to_string(want.rows()) +
               " x " + std::to_string(want.cols());
    for (Eigen::Index f = 0; f < got.cols(); ++f)
        for (Eigen::Index c = 0; c < got.rows(); ++c)
            if (got(c, f) != want(c, f))
                return value_mismatch(path, static_cast<int>(f),
                                      s.channel_label(static_cast<int>(c)), got(c, f), want(c, f));
    return "";
}
}  // namespace detail

// An AMC file for `skeleton` holding `expected`.
inline std::string amc_file_check(const std::string& path, const Skeleton& skeleton,
                                  const Motion& expected) {
    auto m = amc_read(path, skeleton, AmcReadOptions{expected.fps});
    if (!m) return m.error().message;
    return detail::values_differ(path, skeleton, m.value().values, expected.values);
}

// A BVH file (`metres_per_unit` per file unit) holding `expected` (an Acclaim motion of
// `skeleton`): the same channel values as its conversion, the same rate, and the same joint
// positions.
inline std::string bvh_file_check(const std::string& path, const Skeleton& skeleton,
                                  const Motion& expected, double metres_per_unit) {
    auto b = bvh_read(path, BvhReadOptions{metres_per_unit});
    if (!b) return b.error().message;
    auto converted = bvh_from_acclaim(skeleton, expected, metres_per_unit);
    if (!converted) return "the generated motion does not convert: " + converted.error().message;
    const BvhData& want = converted.value();
    if (std::abs(b.value().motion.fps - expected.fps) > 1e-9 * expected.fps)
        return path + ": " + std::to_string(b.value().motion.fps) +
               " fps, the generated motion has " + std::to_string(expected.fps);
    if (auto d =
            detail::values_differ(path, want.skeleton, b.value().motion.values, want.motion.values);
        !d.empty())
        return d;
    const Eigen::MatrixXd got_points = fk_motion_points(b.value().skeleton, b.value().motion);
    const Eigen::MatrixXd want_points = fk_motion_points(skeleton, expected);
    if (got_points.rows() != want_points.rows())
        return path + ": a different number of joints and end sites";
    const double worst = (got_points - want_points).cwiseAbs().maxCoeff();
    if (!(worst < 1e-5))
        return path + ": joint positions differ from the generated motion's by " +
               std::to_string(worst) + " m";
    return "";
}

// A CSV file (step,time_s,command.<gait> per gait,<channel labels>) holding `expected` and its
// per-step commands over `gaits`.
inline std::string csv_file_check(const std::string& path, const Skeleton& skeleton,
                                  const Motion& expected, const GaitVocabulary& gaits,
                                  const std::vector<GaitCommand>& commands) {
    if (static_cast<int>(commands.size()) != expected.frame_count())
        return path + ": give one command per generated step";
    std::ifstream in(path);
    if (!in) return path + ": cannot open";
    std::string line, header = "step,time_s";
    for (const std::string& g : gaits.names) header += ",command." + g;
    for (int c = 0; c < skeleton.channel_count(); ++c) header += "," + skeleton.channel_label(c);
    if (!std::getline(in, line) || line != header)
        return path + ": header is '" + line.substr(0, 80) + "...'";
    const int k = gaits.count(), first_channel = 2 + k;
    int f = 0;
    for (; std::getline(in, line); ++f) {
        if (f >= expected.frame_count())
            return path + ": more rows than the " + std::to_string(expected.frame_count()) +
                   " generated steps";
        std::vector<double> v;
        std::stringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) {
            char* end = nullptr;
            v.push_back(std::strtod(field.c_str(), &end));
            if (field.empty() || *end != '\0')
                return path + ": row " + std::to_string(f + 1) + ": '" + field +
                       "' is not a number";
        }
        if (static_cast<int>(v.size()) != first_channel + skeleton.channel_count())
            return path + ": row " + std::to_string(f + 1) + " has " + std::to_string(v.size()) +
                   " fields";
        if (v[0] != f) return detail::value_mismatch(path, f, "step", v[0], f);
        if (v[1] != f / expected.fps)
            return detail::value_mismatch(path, f, "time_s", v[1], f / expected.fps);
        const GaitCommand& command = commands[static_cast<std::size_t>(f)];
        for (int g = 0; g < k; ++g)
            if (v[static_cast<std::size_t>(2 + g)] != command.weight[static_cast<std::size_t>(g)])
                return detail::value_mismatch(path, f,
                                              "command." + gaits.names[static_cast<std::size_t>(g)],
                                              v[static_cast<std::size_t>(2 + g)],
                                              command.weight[static_cast<std::size_t>(g)]);
        for (int c = 0; c < skeleton.channel_count(); ++c)
            if (v[static_cast<std::size_t>(first_channel + c)] != expected.values(c, f))
                return detail::value_mismatch(path, f, skeleton.channel_label(c),
                                              v[static_cast<std::size_t>(first_channel + c)],
                                              expected.values(c, f));
    }
    if (f != expected.frame_count())
        return path + ": " + std::to_string(f) + " rows, " +
               std::to_string(expected.frame_count()) + " generated steps";
    return "";
}

}  // namespace tdbn::test
