#include "features/root_motion.h"

#include <cmath>
#include <numbers>

namespace tdbn {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// World rotation of the root: C M C^T (the root has no parent).
Mat3 root_rotation(const RootChannels& r, std::span<const double> frame) {
    const Vec3 angles(frame[r.rotation[0]], frame[r.rotation[1]], frame[r.rotation[2]]);
    return r.axis * euler_to_matrix(r.euler_axes, angles) * r.axis.transpose();
}

double heading_of(const Mat3& world) {
    const Vec3 forward = world.col(2);
    return std::atan2(forward.x(), forward.z()) * kDegrees;
}

}  // namespace

Result<RootChannels> root_channels_find(const Skeleton& s) {
    RootChannels r;
    const int root = rig_root_joint(s);
    r.axis = s.axis(root);
    std::array<int, 3> rotations{};
    int count = 0;
    for (int c = s.channel_begin(root); c < s.channel_begin(root + 1); ++c) {
        switch (s.channel(c)) {
            case Channel::kTx:
                r.tx = c;
                break;
            case Channel::kTy:
                r.ty = c;
                break;
            case Channel::kTz:
                r.tz = c;
                break;
            default:
                if (count < 3) rotations[count] = c;
                ++count;
        }
    }
    if (r.tx < 0 || r.ty < 0 || r.tz < 0)
        return Error{"root motion needs the root's TX, TY and TZ channels; skeleton '" + s.name() +
                     "' lacks one on " + s.joint_name(root)};
    if (count != 3)
        return Error{"root motion needs exactly three root rotation channels; skeleton '" +
                     s.name() + "' has " + std::to_string(count)};
    // Acclaim: the first listed rotation is applied first (innermost); BVH: it is outermost.
    const bool reverse = s.convention() == EulerConvention::kFirstAppliedFirst;
    for (int k = 0; k < 3; ++k) {
        r.rotation[k] = rotations[reverse ? 2 - k : k];
        r.euler_axes[k] = channel_axis(s.channel(r.rotation[k]));
    }
    return r;
}

double root_heading(const RootChannels& root, std::span<const double> frame) {
    return heading_of(root_rotation(root, frame));
}

Eigen::MatrixXd root_motion_from_motion(const RootChannels& root, const Motion& m, int span) {
    const int n = m.frame_count();
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(kRootMotionChannels, n);
    std::vector<double> heading(static_cast<std::size_t>(n));
    for (int t = 0; t < n; ++t) {
        const double h = root_heading(root, m.frame(t));
        heading[static_cast<std::size_t>(t)] =
            t == 0 ? h : angle_unwrap_near(h, heading[static_cast<std::size_t>(t) - 1]);
    }
    for (int t = 0; t < n; ++t) {
        out(3, t) = m.values(root.ty, t);
        if (n < 2) continue;
        const int a = std::max(0, t - span), b = std::min(n - 1, t + span);
        const double dt = (b - a) / m.fps;
        const double vx = (m.values(root.tx, b) - m.values(root.tx, a)) / dt;
        const double vz = (m.values(root.tz, b) - m.values(root.tz, a)) / dt;
        const double h = heading[static_cast<std::size_t>(t)] / kDegrees;
        out(0, t) = vx * std::sin(h) + vz * std::cos(h);
        out(1, t) = vx * std::cos(h) - vz * std::sin(h);
        out(2, t) =
            (heading[static_cast<std::size_t>(b)] - heading[static_cast<std::size_t>(a)]) / dt;
    }
    return out;
}

void RootIntegrator::reset(double x, double z, double heading_degrees) {
    x_ = x;
    z_ = z;
    heading_ = heading_degrees;
    has_previous_ = false;
}

void RootIntegrator::apply(std::span<const double> ch, double dt, std::span<double> frame) {
    // Velocity along the heading at the middle of the step.
    const double mid = (heading_ + 0.5 * ch[2] * dt) / kDegrees;
    heading_ += ch[2] * dt;
    x_ += (std::sin(mid) * ch[0] + std::cos(mid) * ch[1]) * dt;
    z_ += (std::cos(mid) * ch[0] - std::sin(mid) * ch[1]) * dt;
    frame[root_.tx] = x_;
    frame[root_.ty] = ch[3];
    frame[root_.tz] = z_;
    // Turn the pose about the vertical so that its heading is the integrated one.
    previous_ = root_turn_to_heading(root_, heading_, frame, has_previous_ ? &previous_ : nullptr);
    has_previous_ = true;
}

Vec3 root_turn_to_heading(const RootChannels& root, double heading_degrees, std::span<double> frame,
                          const Vec3* reference) {
    const Mat3 world = root_rotation(root, frame);
    const Mat3 turned = axis_rotation(1, heading_degrees - heading_of(world)) * world;
    const Vec3 angles =
        euler_from_matrix(root.euler_axes, root.axis.transpose() * turned * root.axis);
    const Vec3 model(frame[root.rotation[0]], frame[root.rotation[1]], frame[root.rotation[2]]);
    const Vec3 out = euler_nearest(angles, reference ? *reference : model);
    for (int k = 0; k < 3; ++k) frame[root.rotation[k]] = out[k];
    return out;
}

Eigen::RowVectorXd turn_rate_smoothed(const Eigen::RowVectorXd& rate, double fps, double seconds) {
    const Eigen::Index n = rate.size();
    const Eigen::Index half = std::max<Eigen::Index>(0, std::lround(0.5 * seconds * fps));
    Eigen::RowVectorXd sums(n + 1);
    sums[0] = 0;
    for (Eigen::Index i = 0; i < n; ++i) sums[i + 1] = sums[i] + rate[i];
    Eigen::RowVectorXd out(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index a = std::max<Eigen::Index>(0, i - half), b = std::min(n, i + half + 1);
        out[i] = (sums[b] - sums[a]) / static_cast<double>(b - a);
    }
    return out;
}

}  // namespace tdbn
