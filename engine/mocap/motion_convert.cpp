#include "mocap/motion_convert.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <string>

#include "core/text_scanner.h"
#include "mocap/amc_io.h"
#include "mocap/forward_kinematics.h"

namespace tdbn {
namespace {

// "at frame F, channel C is not finite (X)" for the first non-finite value, if any.
std::optional<std::string> first_non_finite(const Motion& m) {
    if (m.values.allFinite()) return std::nullopt;
    for (int f = 0; f < m.frame_count(); ++f)
        for (int c = 0; c < m.channel_count(); ++c)
            if (!std::isfinite(m.values(c, f)))
                return "has a non-finite value (" + short_number(m.values(c, f)) + ") at frame " +
                       std::to_string(f) + ", channel " + std::to_string(c) +
                       ": a value of the input is too large";
    return std::nullopt;
}

constexpr std::array<int, 3> kZyx = {2, 1, 0};

// Outer-to-inner Euler axes for a joint's rotation channels (application order `applied`),
// completed to a permutation of xyz with the missing axes (whose angles come out ~0).
std::array<int, 3> completed_axes(const std::vector<int>& applied) {
    std::array<int, 3> out{};
    bool used[3] = {false, false, false};
    for (int a : applied) used[a] = true;
    std::vector<int> missing;
    for (int a = 0; a < 3; ++a)
        if (!used[a]) missing.push_back(a);
    if (applied.size() == 3)
        out = {applied[2], applied[1], applied[0]};
    else if (applied.size() == 2)
        out = {applied[1], missing[0], applied[0]};
    else
        out = {missing[0], missing[1], applied[0]};
    return out;
}

// The largest distance between the rest positions of matched joints (root at the origin), the
// ASF at rest or, with `along_axes`, posed with every joint's world rotation C_j^T (each bone
// along its axis frame), and the joint where it is.
struct RestMismatch {
    double metres = 0;
    int joint = 0;
};
RestMismatch rest_mismatch(const Skeleton& asf, const Skeleton& b, const std::vector<int>& match,
                           bool along_axes) {
    const int nj = asf.joint_count();
    std::vector<double> zb(b.channel_count(), 0.0);
    std::vector<Vec3> pa(nj), pb(b.joint_count());
    std::vector<Mat3> rb(b.joint_count());
    fk_pose(b, zb, pb, rb);
    RestMismatch worst;
    for (int j = 0; j < nj; ++j) {
        const int parent = asf.parent(j);
        pa[j] = j == 0 ? Vec3::Zero()
                       : Vec3(pa[parent] +
                              (along_axes ? Mat3(asf.axis(parent).transpose()) : Mat3::Identity()) *
                                  asf.offset(j) * asf.metres_per_unit());
        if (match[j] < 0) continue;
        const double err = (pa[j] - (pb[match[j]] - pb[0])).norm();
        if (err > worst.metres) worst = {err, j};
    }
    return worst;
}

}  // namespace

Result<BvhData> bvh_from_acclaim(const Skeleton& asf, const Motion& motion,
                                 double metres_per_unit_out) {
    const double k = asf.metres_per_unit() / metres_per_unit_out;
    SkeletonDesc d;
    d.name = asf.name();
    d.metres_per_unit = metres_per_unit_out;
    d.convention = EulerConvention::kFirstOutermost;
    std::vector<bool> translated(asf.joint_count(), false);
    for (int j = 0; j < asf.joint_count(); ++j) {
        JointDesc jd;
        jd.name = asf.joint_name(j);
        jd.parent = asf.parent(j);
        jd.offset = asf.offset(j) * k;
        if (asf.has_end_site(j)) jd.end_site = asf.end_site(j) * k;
        for (int c = asf.channel_begin(j); c < asf.channel_begin(j + 1); ++c)
            if (!channel_is_rotation(asf.channel(c))) translated[j] = true;
        if (translated[j]) jd.channels = {Channel::kTx, Channel::kTy, Channel::kTz};
        jd.channels.insert(jd.channels.end(), {Channel::kRz, Channel::kRy, Channel::kRx});
        d.joints.push_back(std::move(jd));
    }
    BvhData out;
    auto built = skeleton_build(d, "the skeleton converted to BVH units");
    if (!built) return built.error();
    out.skeleton = std::move(built).value();
    const Skeleton& b = out.skeleton;
    out.motion.fps = motion.fps;
    out.motion.values.resize(b.channel_count(), motion.frame_count());
    for (int f = 0; f < motion.frame_count(); ++f) {
        const std::span<const double> frame = motion.frame(f);
        for (int j = 0; j < asf.joint_count(); ++j) {
            int c = b.channel_begin(j);
            if (translated[j]) {
                Vec3 local = asf.offset(j);
                for (int a = asf.channel_begin(j); a < asf.channel_begin(j + 1); ++a)
                    if (!channel_is_rotation(asf.channel(a)))
                        local[channel_axis(asf.channel(a))] = frame[a];
                for (int i = 0; i < 3; ++i) out.motion.values(c++, f) = local[i] * k;
            }
            const Mat3 local_rot =
                asf.axis(j) * joint_rotation(asf, j, frame) * asf.axis(j).transpose();
            const Vec3 zyx = euler_from_matrix(kZyx, local_rot);
            for (int i = 0; i < 3; ++i, ++c) {
                const double prev = f > 0 ? out.motion.values(c, f - 1) : 0.0;
                out.motion.values(c, f) = angle_unwrap_near(zyx[i], prev);
            }
        }
    }
    if (auto bad = first_non_finite(out.motion))
        return Error{"the motion converted to BVH " + *bad};
    return out;
}

Result<Motion> acclaim_from_bvh(const Skeleton& asf, const BvhData& bvh, double tolerance_m) {
    const Skeleton& b = bvh.skeleton;
    const int nj = asf.joint_count();
    std::vector<int> match(nj, -1);
    for (int j = 0; j < nj; ++j) {
        match[j] = b.find_joint(asf.joint_name(j));
        if (match[j] < 0 && asf.joint_channel_count(j) > 0)
            return Error{"BVH has no joint '" + asf.joint_name(j) +
                         "' for the ASF bone of that name"};
        for (int c = asf.channel_begin(j); c < asf.channel_begin(j + 1); ++c)
            if (j > 0 && !channel_is_rotation(asf.channel(c)))
                return Error{"ASF bone '" + asf.joint_name(j) +
                             "' has translation DOFs; BVH import supports them on the root only"};
    }
    // Rest poses must agree where joints match: the BVH's rest pose is the ASF's (as
    // bvh_from_acclaim writes it), or has every bone along its ASF axis frame (as CMU's BVH
    // conversions do).
    const RestMismatch same = rest_mismatch(asf, b, match, false),
                       along_axes = rest_mismatch(asf, b, match, true);
    const bool axis_rest = same.metres > tolerance_m && along_axes.metres <= tolerance_m;
    if (same.metres > tolerance_m && !axis_rest)
        return Error{"skeletons do not match: joint '" + asf.joint_name(same.joint) +
                     "' rest position differs by " + short_number(same.metres * 1000.0) +
                     " mm (by " + short_number(along_axes.metres * 1000.0) +
                     " mm at most with the bones along the ASF axis frames)"};
    Motion out;
    out.fps = bvh.motion.fps;
    out.values.setZero(asf.channel_count(), bvh.motion.frame_count());
    std::vector<Vec3> pb(b.joint_count());
    std::vector<Mat3> rb(b.joint_count()), ra(nj);
    std::vector<std::vector<int>> applied(nj);
    for (int j = 0; j < nj; ++j)
        for (int c = asf.channel_begin(j); c < asf.channel_begin(j + 1); ++c)
            if (channel_is_rotation(asf.channel(c)))
                applied[j].push_back(channel_axis(asf.channel(c)));
    for (int f = 0; f < bvh.motion.frame_count(); ++f) {
        const std::span<const double> frame = bvh.motion.frame(f);
        fk_pose(b, frame, pb, rb);
        std::span<double> dst(out.values.col(f).data(), asf.channel_count());
        for (int j = 0; j < nj; ++j) {
            const Mat3 parent_world = j == 0 ? Mat3::Identity() : ra[asf.parent(j)];
            const Mat3& axis = asf.axis(j);
            // With the bones along the axis frames, the BVH joint's frame is the ASF joint's times
            // C_j.
            const Mat3 target = match[j] < 0 ? parent_world
                                : axis_rest  ? Mat3(rb[match[j]] * axis.transpose())
                                             : rb[match[j]];
            const Mat3 m = axis.transpose() * parent_world.transpose() * target * axis;
            if (!applied[j].empty()) {
                const std::array<int, 3> axes = completed_axes(applied[j]);
                const Vec3 ang = euler_from_matrix(axes, m);
                for (int c = asf.channel_begin(j); c < asf.channel_begin(j + 1); ++c) {
                    const Channel ch = asf.channel(c);
                    if (!channel_is_rotation(ch)) continue;
                    const int slot = static_cast<int>(
                        std::find(axes.begin(), axes.end(), channel_axis(ch)) - axes.begin());
                    const double prev = f > 0 ? out.values(c, f - 1) : 0.0;
                    dst[c] = angle_unwrap_near(ang[slot], prev);
                }
            }
            if (j == 0)
                for (int c = asf.channel_begin(0); c < asf.channel_begin(1); ++c)
                    if (!channel_is_rotation(asf.channel(c)))
                        dst[c] = pb[0][channel_axis(asf.channel(c))] / asf.metres_per_unit();
            ra[j] = parent_world * axis * joint_rotation(asf, j, dst) * axis.transpose();
        }
    }
    if (auto bad = first_non_finite(out)) return Error{"the motion converted to AMC " + *bad};
    return out;
}

Result<int> motion_resample_frames(const Motion& m, double fps) {
    if (!(fps >= kMinFps && fps <= kMaxFps))
        return Error{"frame rate " + short_number(fps) + " is outside " + short_number(kMinFps) +
                     ".." + short_number(kMaxFps)};
    if (m.frame_count() == 0) return 0;
    const double frames = std::floor((m.frame_count() - 1) / m.fps * fps + 1e-9) + 1;
    const int channels = std::max(1, m.channel_count());
    if (!(frames * channels <= kMaxResampledValues))
        return Error{"resampling " + std::to_string(m.frame_count()) + " frames at " +
                     short_number(m.fps) + " fps to " + short_number(fps) + " fps would give " +
                     (frames < 1e15 ? std::to_string(static_cast<long long>(frames))
                                    : short_number(frames)) +
                     " frames of " + std::to_string(channels) +
                     " channels, more than the limit of " +
                     std::to_string(static_cast<long long>(kMaxResampledValues)) + " values"};
    return static_cast<int>(frames);
}

Motion motion_resample(const Skeleton& s, const Motion& m, double fps) {
    const auto frames = motion_resample_frames(m, fps);
    assert(frames.ok());
    Motion out;
    out.fps = fps;
    const int n = frames.ok() ? frames.value() : 0;
    out.values.resize(m.channel_count(), n);
    for (int k = 0; k < n; ++k) {
        const double src = k * m.fps / fps;
        const int i0 = std::min(static_cast<int>(std::floor(src)), m.frame_count() - 1);
        const int i1 = std::min(i0 + 1, m.frame_count() - 1);
        const double w = src - i0;
        for (int c = 0; c < m.channel_count(); ++c) {
            const double a = m.values(c, i0);
            double bval = m.values(c, i1);
            if (channel_is_rotation(s.channel(c))) bval = angle_unwrap_near(bval, a);
            out.values(c, k) = a + w * (bval - a);
        }
    }
    return out;
}

Result<std::string> motion_bvh_text(const Skeleton& s, const Motion& motion,
                                    double metres_per_unit_out) {
    if (s.convention() == EulerConvention::kFirstOutermost) return bvh_format(s, motion);
    auto bvh = bvh_from_acclaim(s, motion, metres_per_unit_out);
    if (!bvh) return bvh.error();
    return bvh_format(bvh.value().skeleton, bvh.value().motion);
}

Result<std::string> motion_amc_text(const Skeleton& s, const Motion& motion) {
    if (s.convention() == EulerConvention::kFirstOutermost)
        return Error{"AMC output needs an Acclaim (ASF) skeleton; skeleton '" + s.name() +
                     "' was read from BVH: write BVH instead"};
    return amc_format(s, motion);
}

}  // namespace tdbn
