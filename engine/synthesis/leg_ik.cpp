#include "synthesis/leg_ik.h"

#include <Eigen/Dense>
#include <algorithm>

#include "mocap/forward_kinematics.h"

namespace tdbn {
namespace {

// Forward kinematics of the chain hip .. toe from the hip's parent, into positions/rotations.
void chain_fk(const Skeleton& s, const LegChain& leg, std::span<const double> frame,
              std::span<Vec3> p, std::span<Mat3> r) {
    const double unit = s.metres_per_unit();
    for (int i = 0; i < leg.path_length; ++i) {
        const int j = leg.path[static_cast<std::size_t>(i)];
        const std::size_t k = static_cast<std::size_t>(j),
                          q = static_cast<std::size_t>(s.parent(j));
        const Mat3& axis = s.axis(j);
        p[k] = p[q] + r[q] * (s.offset(j) * unit);
        r[k] = r[q] * (axis * joint_rotation(s, j, frame) * axis.transpose());
    }
}

// `v` within the channel's ASF limits, widened to take in `pose` (the value before IK): generated
// poses go a little past the limits at times, and IK must not be stricter than the pose.
double clamp_to_limit(const Skeleton& s, int c, double v, double pose) {
    const auto& limit = s.channel_limit(c);
    return limit ? std::clamp(v, std::min(limit->min, pose), std::max(limit->max, pose)) : v;
}

// The rotation channels of joint j, in file order, and the Euler axes (outermost first) that
// joint_rotation composes them with.
struct JointEuler {
    std::array<int, 3> channel{-1, -1, -1};
    std::array<int, 3> axes{};
    int count = 0;
};

JointEuler joint_euler(const Skeleton& s, int j) {
    JointEuler e;
    for (int c = s.channel_begin(j); c < s.channel_begin(j + 1) && e.count < 3; ++c)
        if (channel_is_rotation(s.channel(c))) e.channel[static_cast<std::size_t>(e.count++)] = c;
    const bool reversed =
        s.convention() ==
        EulerConvention::kFirstAppliedFirst;  // Acclaim: the first listed is innermost
    for (int k = 0; k < e.count; ++k)
        e.axes[static_cast<std::size_t>(k)] = channel_axis(
            s.channel(e.channel[static_cast<std::size_t>(reversed ? e.count - 1 - k : k)]));
    return e;
}

// Sets a three-DOF joint's channels so that its local rotation (in its axis frame) is `m`, on
// the Euler branch nearest its current angles.
void set_joint_rotation(const Skeleton& s, int j, const Mat3& m, std::span<double> frame) {
    const JointEuler e = joint_euler(s, j);
    const bool reversed = s.convention() == EulerConvention::kFirstAppliedFirst;
    Vec3 current;
    for (int k = 0; k < 3; ++k)
        current[k] = frame[static_cast<std::size_t>(
            e.channel[static_cast<std::size_t>(reversed ? 2 - k : k)])];
    const Vec3 angles = euler_nearest(euler_from_matrix(e.axes, m), current);
    for (int k = 0; k < 3; ++k) {
        const int c = e.channel[static_cast<std::size_t>(reversed ? 2 - k : k)];
        frame[static_cast<std::size_t>(c)] = clamp_to_limit(s, c, angles[k], current[k]);
    }
}

// Shortest-arc rotation taking direction a onto direction b.
Mat3 rotation_between(const Vec3& a, const Vec3& b) {
    const Vec3 u = a.normalized(), v = b.normalized();
    const Vec3 axis = u.cross(v);
    const double s = axis.norm(), c = u.dot(v);
    if (s < 1e-12) return Mat3::Identity();
    return Eigen::AngleAxisd(std::atan2(s, c), axis / s).toRotationMatrix();
}

// Bends the knee until the ankle is `reach` metres from the hip (or as near as the knee's limits
// allow).
void knee_for_reach(const Skeleton& s, const LegChain& leg, double reach, std::span<double> frame,
                    std::span<Vec3> p, std::span<Mat3> r) {
    const int c = leg.knee_channel;
    const auto distance = [&](double angle) {
        frame[static_cast<std::size_t>(c)] = angle;
        chain_fk(s, leg, frame, p, r);
        return (p[static_cast<std::size_t>(leg.foot)] - p[static_cast<std::size_t>(leg.femur)])
            .norm();
    };
    double angle = frame[static_cast<std::size_t>(c)];
    const double pose = angle;
    for (int iteration = 0; iteration < 12; ++iteration) {
        const double f = distance(angle) - reach;
        if (std::abs(f) < 1e-5) break;
        const double slope = (distance(angle + 0.5) - distance(angle - 0.5)) / 1.0;
        double step;
        if (std::abs(slope) > 1e-5) {
            step = std::clamp(-f / slope, -30.0, 30.0);
        } else {
            // Straight: bend whichever way shortens the leg when it is too long, else stay.
            const double bend = distance(angle + 5) < distance(angle - 5) ? 5.0 : -5.0;
            step = f > 0 ? bend : 0.0;
        }
        const double next = clamp_to_limit(s, c, angle + step, pose);
        if (next == angle) break;
        angle = next;
    }
    distance(angle);
}

// The point `offset` (metres, in the toe joint's frame) of the foot: the toe joint (zero) or the
// toe tip.
Vec3 foot_point(const LegChain& leg, const Vec3& offset, std::span<const Vec3> p,
                std::span<const Mat3> r) {
    const std::size_t toe = static_cast<std::size_t>(leg.toe);
    return p[toe] + r[toe] * offset;
}

// Turns the foot about the ankle, on its own channels, so its point `offset` (foot_point)
// reaches `target` (damped least squares; with the ankle in place the point only moves on a
// sphere about it, which the foot's two or three rotations cover).
double polish(const Skeleton& s, const LegChain& leg, const Vec3& target, const Vec3& offset,
              std::span<double> frame, std::span<Vec3> p, std::span<Mat3> r) {
    constexpr int kMaxDofs = 6;
    std::array<int, kMaxDofs> channels{};
    int n = 0;
    for (int c = s.channel_begin(leg.foot); c < s.channel_begin(leg.foot + 1) && n < kMaxDofs; ++c)
        if (channel_is_rotation(s.channel(c))) channels[static_cast<std::size_t>(n++)] = c;
    Eigen::Matrix<double, 3, kMaxDofs> jacobian = Eigen::Matrix<double, 3, kMaxDofs>::Zero();
    std::array<double, kMaxDofs> pose{};
    for (int d = 0; d < n; ++d)
        pose[static_cast<std::size_t>(d)] =
            frame[static_cast<std::size_t>(channels[static_cast<std::size_t>(d)])];
    Vec3 e = target - foot_point(leg, offset, p, r);
    for (int iteration = 0; iteration < 8 && e.norm() > 1e-4; ++iteration) {
        for (int d = 0; d < n; ++d) {
            const std::size_t c = static_cast<std::size_t>(channels[static_cast<std::size_t>(d)]);
            const double saved = frame[c];
            frame[c] = saved + 0.25;
            chain_fk(s, leg, frame, p, r);
            jacobian.col(d) = (foot_point(leg, offset, p, r) - (target - e)) / 0.25;
            frame[c] = saved;
        }
        const auto J = jacobian.leftCols(n);
        const Mat3 jjt =
            J * J.transpose() + 1e-8 * Mat3::Identity();  // damping: a tenth of a millimetre
        const Vec3 y = jjt.ldlt().solve(e);
        for (int d = 0; d < n; ++d) {
            const int c = channels[static_cast<std::size_t>(d)];
            frame[static_cast<std::size_t>(c)] = clamp_to_limit(
                s, c, frame[static_cast<std::size_t>(c)] + std::clamp(J.col(d).dot(y), -10.0, 10.0),
                pose[static_cast<std::size_t>(d)]);
        }
        chain_fk(s, leg, frame, p, r);
        e = target - foot_point(leg, offset, p, r);
    }
    return e.norm();
}

// Bends the knee and swings the hip so the ankle reaches `ankle_target`, then turns the foot
// back to the world orientation `foot_world` (as near as its channels allow).
void place_ankle(const Skeleton& s, const LegChain& leg, const Vec3& ankle_target,
                 const Mat3& foot_world, std::span<double> frame, std::span<Vec3> p,
                 std::span<Mat3> r) {
    const std::size_t femur = static_cast<std::size_t>(leg.femur),
                      tibia = static_cast<std::size_t>(leg.tibia),
                      foot = static_cast<std::size_t>(leg.foot);
    const Vec3 hip = p[femur];
    const double thigh = (p[tibia] - hip).norm(), shin = (p[foot] - p[tibia]).norm();
    const double reach =
        std::clamp((ankle_target - hip).norm(), std::abs(thigh - shin) + 1e-4, thigh + shin - 1e-4);
    knee_for_reach(s, leg, reach, frame, p, r);

    // Swing the femur so the hip-to-ankle line points at the ankle's target.
    const Mat3 swing = rotation_between(p[foot] - hip, ankle_target - hip);
    const Mat3& parent = r[static_cast<std::size_t>(s.parent(leg.femur))];
    const Mat3& axis = s.axis(leg.femur);
    set_joint_rotation(s, leg.femur,
                       axis.transpose() * parent.transpose() * swing * r[femur] * axis, frame);
    chain_fk(s, leg, frame, p, r);

    // The foot back to its orientation in the pose (as near as its channels allow).
    const JointEuler fe = joint_euler(s, leg.foot);
    if (fe.count == 3)
        set_joint_rotation(s, leg.foot,
                           s.axis(leg.foot).transpose() *
                               r[static_cast<std::size_t>(s.parent(leg.foot))].transpose() *
                               foot_world * s.axis(leg.foot),
                           frame);
    chain_fk(s, leg, frame, p, r);
}

}  // namespace

Result<std::array<LegChain, 2>> leg_chains_find(const Skeleton& s) {
    if (auto st = rig_require(s, roles_legs(), "leg IK (feet on the ground)"); !st)
        return st.error();
    std::array<LegChain, 2> legs;
    for (int k = 0; k < 2; ++k) {
        LegChain& leg = legs[static_cast<std::size_t>(k)];
        const std::string side = k == 0 ? "left" : "right";
        leg.femur = s.rig().joint(sided(Role::kLeftHip, k));
        leg.tibia = s.rig().joint(sided(Role::kLeftKnee, k));
        leg.foot = s.rig().joint(sided(Role::kLeftAnkle, k));
        leg.toe = s.rig().joint(sided(Role::kLeftToe, k));
        const std::vector<int> path = rig_chain(s, leg.femur, leg.toe);
        const auto on_path = [&](int j) {
            return std::find(path.begin(), path.end(), j) != path.end();
        };
        if (path.empty() || !on_path(leg.tibia) || !on_path(leg.foot) ||
            static_cast<int>(path.size()) > kMaxLegJoints ||
            std::find(path.begin(), path.end(), leg.tibia) >
                std::find(path.begin(), path.end(), leg.foot))
            return Error{"skeleton '" + s.name() + "': the " + side + " leg (" +
                         s.joint_name(leg.femur) + ", " + s.joint_name(leg.tibia) + ", " +
                         s.joint_name(leg.foot) + ", " + s.joint_name(leg.toe) +
                         ") is not one chain hip, knee, ankle, toe of at most " +
                         std::to_string(kMaxLegJoints) + " joints"};
        leg.path_length = static_cast<int>(path.size());
        std::copy(path.begin(), path.end(), leg.path.begin());
        leg.knee_channel = rig_flexion_channel(s, leg.tibia);
        leg.toe_channel = rig_flexion_channel(s, leg.toe);
        if (joint_euler(s, leg.femur).count != 3 || leg.knee_channel < 0)
            return Error{"skeleton '" + s.name() + "': leg IK needs three rotations on " +
                         s.joint_name(leg.femur) + " and one on " + s.joint_name(leg.tibia)};
        double length = 0;  // the bones from the hip to the ankle
        for (std::size_t i = 1; i < path.size() && path[i - 1] != leg.foot; ++i)
            length += s.offset(path[i]).norm();
        leg.length_m = length * s.metres_per_unit();
        int children = 0, child = -1;
        for (int j = leg.toe + 1; j < s.joint_count(); ++j)
            if (s.parent(j) == leg.toe) ++children, child = j;
        leg.tip = s.has_end_site(leg.toe) ? s.end_site(leg.toe)
                  : children == 1         ? s.offset(child)
                                          : Vec3::Zero();
    }
    return legs;
}

Vec3 leg_toe_tip(const Skeleton& s, const LegChain& leg, std::span<const Vec3> p,
                 std::span<const Mat3> r) {
    return foot_point(leg, leg.tip * s.metres_per_unit(), p, r);
}

double leg_ik_solve(const Skeleton& s, const LegChain& leg, const Vec3& toe_target,
                    std::span<double> frame, std::span<Vec3> p, std::span<Mat3> r) {
    const std::size_t foot = static_cast<std::size_t>(leg.foot),
                      toe = static_cast<std::size_t>(leg.toe);
    const Mat3 foot_world = r[foot];
    place_ankle(s, leg, toe_target + (p[foot] - p[toe]), foot_world, frame, p, r);
    return polish(s, leg, toe_target, Vec3::Zero(), frame, p, r);
}

double leg_ik_solve_foot(const Skeleton& s, const LegChain& leg, const Vec3& ankle_target,
                         const Vec3& point_target, std::span<double> frame, std::span<Vec3> p,
                         std::span<Mat3> r, FootPoint point) {
    const std::size_t foot = static_cast<std::size_t>(leg.foot);
    const Vec3 offset =
        point == FootPoint::kToeTip ? Vec3(leg.tip * s.metres_per_unit()) : Vec3(Vec3::Zero());
    // The pose's foot turned by the shortest arc that points its ankle-to-point line at the
    // targets': the start of the polish, so the foot keeps its roll.
    const Vec3 from = foot_point(leg, offset, p, r);
    const Mat3 foot_world = rotation_between(from - p[foot], point_target - ankle_target) * r[foot];
    place_ankle(s, leg, ankle_target, foot_world, frame, p, r);
    const double miss = polish(s, leg, point_target, offset, frame, p, r);
    return std::max(miss, (p[foot] - ankle_target).norm());
}

double leg_toe_lift(const Skeleton& s, const LegChain& leg, double floor_y, std::span<double> frame,
                    std::span<Vec3> p, std::span<Mat3> r) {
    const auto below = [&] { return floor_y - leg_toe_tip(s, leg, p, r).y(); };
    const int c = leg.toe_channel;
    if (c < 0 || below() <= 0) return std::max(0.0, below());
    const std::size_t k = static_cast<std::size_t>(c);
    const double pose = frame[k];
    const auto height = [&](double angle) {
        frame[k] = angle;
        chain_fk(s, leg, frame, p, r);
        return leg_toe_tip(s, leg, p, r).y();
    };
    double angle = pose;
    for (int iteration = 0; iteration < 8; ++iteration) {
        const double f = floor_y - height(angle);
        if (f <= 1e-5) break;
        const double slope = (height(angle + 0.5) - height(angle - 0.5)) / 1.0;
        if (std::abs(slope) < 1e-6) break;
        const double next = clamp_to_limit(s, c, angle + std::clamp(f / slope, -30.0, 30.0), pose);
        if (next == angle) break;
        angle = next;
    }
    height(angle);
    return std::max(0.0, below());
}

}  // namespace tdbn
