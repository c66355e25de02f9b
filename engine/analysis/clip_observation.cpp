#include "analysis/clip_observation.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "mocap/motion_convert.h"
#include "mocap/skeleton_stats.h"

namespace tdbn {
namespace {

// Whether the model needs skeleton channel `c`: a non-constant feature reads it, or a
// root-motion feature does (root translations and rotations).
std::vector<bool> needed_channels(const GaitModel& m) {
    std::vector<bool> needed(static_cast<std::size_t>(m.skeleton.channel_count()), false);
    for (int k = 0; k < m.layout.feature_count(); ++k) {
        if (m.layout.channel[k] != kRootMotionFeature) {
            if (!m.normaliser.is_constant(k))
                needed[static_cast<std::size_t>(m.layout.channel[k])] = true;
        } else {
            const int root = rig_root_joint(m.skeleton);
            for (int c = m.skeleton.channel_begin(root); c < m.skeleton.channel_begin(root + 1);
                 ++c)
                needed[static_cast<std::size_t>(c)] = true;
        }
    }
    return needed;
}

// "" when the skeletons have the same joints, bone offsets (within 1 cm) and axis frames
// (within 1 degree); else what differs, for the warning.
std::string skeleton_difference(const Skeleton& model, const Skeleton& clip) {
    int missing = 0, moved = 0, turned = 0;
    double worst_cm = 0;
    std::string worst;
    for (int j = 0; j < model.joint_count(); ++j) {
        const int k = clip.find_joint(model.joint_name(j));
        if (k < 0) {
            ++missing;
            continue;
        }
        const double cm = 100 * (model.offset(j) * model.metres_per_unit() -
                                 clip.offset(k) * clip.metres_per_unit())
                                    .norm();
        if (cm > 1.0) ++moved;
        if (cm > worst_cm) worst_cm = cm, worst = model.joint_name(j);
        const double cos_angle =
            std::clamp(((model.axis(j).transpose() * clip.axis(k)).trace() - 1) / 2, -1.0, 1.0);
        if (std::acos(cos_angle) * 180 / std::numbers::pi > 1.0) ++turned;
    }
    if (missing == 0 && moved == 0 && turned == 0 && clip.joint_count() == model.joint_count())
        return "";
    std::string out;
    if (missing) out += std::to_string(missing) + " of the model's joints are not in it; ";
    if (moved) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "%d bone offsets differ by more than 1 cm (most: %s, %.1f cm); ", moved,
                      worst.c_str(), worst_cm);
        out += buf;
    }
    if (turned) out += std::to_string(turned) + " joint axis frames differ; ";
    if (clip.joint_count() != model.joint_count())
        out += std::to_string(clip.joint_count()) + " joints against the model's " +
               std::to_string(model.joint_count()) + "; ";
    return out.substr(0, out.size() - 2);
}

// Columns 0, step, 2 step, ... of `frames`.
Eigen::MatrixXd every_step(const Eigen::MatrixXd& frames, int step) {
    Eigen::MatrixXd out(frames.rows(), (frames.cols() + step - 1) / step);
    for (Eigen::Index s = 0; s < out.cols(); ++s) out.col(s) = frames.col(s * step);
    return out;
}

}  // namespace

Result<Motion> clip_on_model_skeleton(const GaitModel& m, const Skeleton& clip_skeleton,
                                      const Motion& clip, const std::string& source,
                                      std::vector<std::string>& warnings) {
    const Skeleton& ms = m.skeleton;
    const std::vector<bool> needed = needed_channels(m);
    std::vector<int> source_channel(static_cast<std::size_t>(ms.channel_count()), -1);
    std::string missing;
    int missing_count = 0;
    for (int c = 0; c < ms.channel_count(); ++c) {
        source_channel[static_cast<std::size_t>(c)] =
            clip_skeleton.find_channel(ms.joint_name(ms.channel_joint(c)), ms.channel(c));
        if (source_channel[static_cast<std::size_t>(c)] < 0 &&
            needed[static_cast<std::size_t>(c)]) {
            if (missing_count < 8) missing += (missing.empty() ? "" : ", ") + ms.channel_label(c);
            ++missing_count;
        }
    }
    if (missing_count > 0)
        return Error{source + ": the clip lacks " + std::to_string(missing_count) + " channel" +
                     (missing_count > 1 ? "s" : "") + " the model needs: " + missing +
                     (missing_count > 8 ? ", ..." : "") +
                     " (channels are matched by joint name and kind)"};
    if (const std::string diff = skeleton_difference(ms, clip_skeleton); !diff.empty())
        warnings.push_back(source + ": warning: the clip's skeleton differs from the model's (" +
                           diff +
                           "); it is analysed through the model's channels, matched by joint name");
    Motion out;
    out.fps = clip.fps;
    out.values.resize(ms.channel_count(), clip.frame_count());
    Eigen::VectorXd scale(ms.channel_count());
    for (int c = 0; c < ms.channel_count(); ++c)
        scale[c] = channel_is_rotation(ms.channel(c))
                       ? 1.0
                       : clip_skeleton.metres_per_unit() / ms.metres_per_unit();
    for (int f = 0; f < clip.frame_count(); ++f)  // frame by frame: both matrices are column-major
        for (int c = 0; c < ms.channel_count(); ++c) {
            const int from = source_channel[static_cast<std::size_t>(c)];
            out.values(c, f) = from < 0 ? m.fill[c] : clip.values(from, f) * scale[c];
        }
    return out;
}

ObservedClip clip_observe_model_motion(const GaitModel& m, const Motion& motion) {
    ObservedClip out;
    const int step = m.network.top.frame_step;
    out.step_rate = m.step_rate();
    out.frames = Motion{every_step(motion.values, step), out.step_rate};
    // Root-motion features difference neighbouring frames, so they need every frame.
    Eigen::MatrixXd raw;
    if (m.layout.has_root_motion()) {
        const Eigen::MatrixXd all = features_from_motion(m.layout, motion);
        raw = every_step(all, step);
        if (m.config.turn_input) {
            const Eigen::RowVectorXd turn = turn_rate_smoothed(
                all.row(m.layout.root_motion_begin + 2), m.fps, kTurnSmoothingSeconds);
            for (Eigen::Index f = 0; f < turn.size(); f += step) out.turn_rate.push_back(turn[f]);
        }
    } else {
        raw = features_from_motion(m.layout, out.frames);
    }
    out.hidden = tdbn_encode(m.network, m.normaliser.encode(raw).cast<Real>(),
                             m.network.feature_temperature);
    return out;
}

Result<ObservedClip> clip_observe(const GaitModel& m, const Skeleton& clip_skeleton,
                                  const Motion& clip, const std::string& source) {
    if (clip.frame_count() == 0) return Error{source + ": the clip has no frames"};
    if (!(clip.fps > 0) || !std::isfinite(clip.fps))
        return Error{source + ": the clip's frame rate is not positive"};
    if (clip.channel_count() != clip_skeleton.channel_count())
        return Error{source + ": the clip has " + std::to_string(clip.channel_count()) +
                     " channels, its skeleton " + std::to_string(clip_skeleton.channel_count())};
    std::vector<std::string> warnings;
    auto mapped = clip_on_model_skeleton(m, clip_skeleton, clip, source, warnings);
    if (!mapped) return mapped.error();
    // The floor fit reads a percentile over frames: every frame_step-th frame is enough.
    const Motion sparse{every_step(clip.values, m.network.top.frame_step),
                        clip.fps / m.network.top.frame_step};
    if (std::string w = motion_fit_warning(clip_skeleton, sparse, source); !w.empty())
        warnings.push_back(std::move(w));
    Motion motion = std::move(mapped).value();
    if (std::abs(motion.fps - m.fps) > 1e-6 * m.fps) {
        if (auto frames = motion_resample_frames(motion, m.fps); !frames)
            return Error{source + ": at the model's rate: " + frames.error().message};
        motion = motion_resample(m.skeleton, motion, m.fps);
    }
    const TopLayer& top = m.network.top;
    const int need = top.history * top.frame_step + 1;
    if (motion.frame_count() < need)
        return Error{source + ": the clip is too short: " + std::to_string(motion.frame_count()) +
                     " frames at " + std::to_string(static_cast<int>(std::lround(m.fps))) +
                     " fps, and the model needs " + std::to_string(need) + " (its history of " +
                     std::to_string(top.history) + " steps and one step to predict)"};
    ObservedClip out = clip_observe_model_motion(m, motion);
    out.warnings = std::move(warnings);
    return out;
}

}  // namespace tdbn
