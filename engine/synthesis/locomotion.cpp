#include "synthesis/locomotion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mocap/forward_kinematics.h"
#include "synthesis/gait_generator.h"

namespace tdbn {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kMaxLowering =
    0.05;  // metres the pelvis may drop so that a planted leg reaches its toe
constexpr double kLoweringKept = 0.5;   // share of last step's lowering kept when none is needed
constexpr double kReleaseReach = 0.05;  // metres a released foot's blend covers per step, at most
constexpr double kHoldSlip = 0.02;      // metres a held toe may miss its place before it lets go
constexpr double kFollowForward = 0.5,
                 kFollowLateral = 0.25;  // shares of the gap to the feet's root closed per step

// From world to the heading frame (x lateral, z forward) and back, about +y.
Vec3 to_heading_frame(const Vec3& v, double heading_degrees) {
    const double h = heading_degrees / kDeg, c = std::cos(h), s = std::sin(h);
    return {c * v.x() - s * v.z(), v.y(), s * v.x() + c * v.z()};
}
Vec3 rotate_about_y(const Vec3& v, double degrees) {
    const double a = degrees / kDeg, c = std::cos(a), s = std::sin(a);
    return {c * v.x() + s * v.z(), v.y(), -s * v.x() + c * v.z()};
}

// The other side of a right triangle with hypotenuse `hypotenuse` and a side `side` (|side| at
// most the hypotenuse): never the square root of a difference rounded below zero (with FMA
// contraction, h * h - s * s for s == h can be -1e-18, and its root NaN).
double other_side(double hypotenuse, double side) {
    const double d = hypotenuse * hypotenuse - side * side;
    return std::sqrt(d < 0 ? 0.0 : d);  // NaN stays NaN
}

// The toe tip of a foot lying flat with its ankle at `ankle` (heel height), `length` from the
// ankle to the tip, pointing along the horizontal unit `forward`: on the floor (height 0).
Vec3 flat_tip(const Vec3& ankle, const Vec3& forward, double length) {
    const double drop = std::min(ankle.y(), length);
    return ankle + forward * other_side(length, drop) - Vec3(0, drop, 0);
}

// The horizontal unit direction of `v`, or +z when it is vertical.
Vec3 horizontal_direction(const Vec3& v) {
    const Vec3 h(v.x(), 0, v.z());
    return h.norm() > 1e-9 ? Vec3(h.normalized()) : Vec3(Vec3::UnitZ());
}

}  // namespace

bool travel_mode_parse(const std::string& text, TravelMode& out) {
    if (text == "none")
        out = TravelMode::kNone;
    else if (text == "model")
        out = TravelMode::kModel;
    else if (text == "feet")
        out = TravelMode::kFeet;
    else
        return false;
    return true;
}

const char* travel_mode_name(TravelMode mode) {
    switch (mode) {
        case TravelMode::kNone:
            return "none";
        case TravelMode::kModel:
            return "model";
        case TravelMode::kFeet:
            return "feet";
    }
    return "?";
}

TravelMode travel_mode_default(const GaitModel& model) {
    return model.layout.has_root_motion() ? TravelMode::kModel : TravelMode::kFeet;
}

Result<Locomotion> Locomotion::create(const GaitModel& model, const LocomotionOptions& options) {
    Locomotion l;
    l.skeleton_ = &model.skeleton;
    l.options_ = options;
    if (options.travel == TravelMode::kModel && !model.layout.has_root_motion())
        return Error{
            "travel by the model's channels needs a root-motion model (this one walks in place: "
            "use --travel feet)"};
    auto root = root_channels_find(model.skeleton);
    if (!root) return root.error();
    l.root_channels_ = root.value();
    l.root_joint_ = static_cast<std::size_t>(rig_root_joint(model.skeleton));
    auto legs = leg_chains_find(model.skeleton);
    if (legs) {
        l.legs_ = legs.value();
        l.has_legs_ = true;
    } else if (options.foot_ik || options.travel == TravelMode::kFeet) {
        return legs.error();
    }
    if (l.has_legs_)
        l.heel_ = options.heel_height_m > 0 ? options.heel_height_m
                                            : heel_height_from_stance(model, l.legs_);
    const int nj = model.skeleton.joint_count();
    l.positions_.resize(static_cast<std::size_t>(nj));
    l.rotations_.resize(static_cast<std::size_t>(nj));
    l.frame_.resize(static_cast<std::size_t>(model.skeleton.channel_count()));
    return l;
}

void Locomotion::reset(std::span<const double> first) {
    const double unit = skeleton_->metres_per_unit();
    model_heading_ = facing_reference_ = heading_ = target_heading_ =
        root_heading(root_channels_, first);
    offset_ = 0;
    model_root_ = Vec3(first[static_cast<std::size_t>(root_channels_.tx)],
                       first[static_cast<std::size_t>(root_channels_.ty)],
                       first[static_cast<std::size_t>(root_channels_.tz)]) *
                  unit;
    root_ = options_.travel == TravelMode::kModel
                ? model_root_
                : Vec3(0, model_root_.y(), 0);  // the height is set by the first step
    travel_root_ = root_;
    velocity_.setZero();
    pelvis_ = lowered_ = 0;
    speed_ = 0;
    started_ = false;
    feet_ = {};
}

// Moves the steering offset towards the target at the turn rate of the current speed. Returns
// the angle turned this step.
double Locomotion::turn_rate_bound() const {
    const double walk = options_.walk_speed_m_s, run = options_.run_speed_m_s;
    const double t = std::clamp((speed_ - walk) / std::max(run - walk, 1e-6), 0.0, 1.0);
    return options_.turn_rate_walk + t * (options_.turn_rate_run - options_.turn_rate_walk);
}

double Locomotion::learned_turn_rate() const {
    const double error = angle_unwrap_near(target_heading_, heading_) - heading_;
    const double bound = turn_rate_bound();
    return std::clamp(kLearnedTurnGain * error, -bound, bound);
}

double Locomotion::steer(double dt) {
    if (!options_.edit_turn) return 0;
    const double rate = turn_rate_bound();
    const double wanted = angle_unwrap_near(target_heading_ - facing_reference_, offset_);
    const double turn = std::clamp(wanted - offset_, -rate * dt, rate * dt);
    offset_ += turn;
    return turn;
}

// The model's pose with the root over the origin, turned to the world facing; its FK.
void Locomotion::body_pose(std::span<const double> model_frame, std::span<double> out) {
    std::copy(model_frame.begin(), model_frame.end(), out.begin());
    out[static_cast<std::size_t>(root_channels_.tx)] = 0;
    out[static_cast<std::size_t>(root_channels_.tz)] = 0;
    heading_ = model_heading_ + offset_;
    angles_ = root_turn_to_heading(root_channels_, heading_, out, started_ ? &angles_ : nullptr);
    fk_pose(*skeleton_, out, positions_, rotations_);
}

// Contact starts when the foot, placed with last step's root height, comes within contact_on of
// the floor (foot_clearance) and is not swinging forward; it ends above contact_off or swinging.
// A new contact locks the ankle where the body is about to put it, heel down, and the foot's
// direction.
void Locomotion::update_contacts(double dt, const Vec3& predicted_root) {
    const Vec3& body_root = positions_[root_joint_];
    for (int k = 0; k < 2; ++k) {
        FootState& f = feet_[static_cast<std::size_t>(k)];
        const LegChain& leg = legs_[static_cast<std::size_t>(k)];
        const Vec3& toe = positions_[static_cast<std::size_t>(leg.toe)];
        const Vec3& ankle = positions_[static_cast<std::size_t>(leg.foot)];
        const Vec3 local = to_heading_frame(toe - body_root, heading_);
        f.local_velocity = started_ ? Vec3((local - f.local) / dt) : Vec3::Zero();
        f.local = local;
        const double above = predicted_root.y() - body_root.y() + foot_clearance(leg),
                     forward = f.local_velocity.z();
        const bool was = f.contact;
        // A foot the body left behind lands again only once it has come off the floor or swung
        // forward: caught again where it was let go, it would be let go again, the contact (and
        // with it the pelvis and the legs' IK) flickering from step to step.
        if (f.parted && (above > options_.contact_off_m || forward > options_.swing_speed_m_s))
            f.parted = false;
        if (!f.contact)
            f.contact =
                !f.parted && above <= options_.contact_on_m && forward <= options_.swing_speed_m_s;
        else
            f.contact = above <= options_.contact_off_m && forward <= options_.swing_speed_m_s;
        // In place the root does not travel, so a planted foot only keeps to the floor.
        f.planted_steps = f.contact && was ? f.planted_steps + 1 : 0;
        if (f.contact && (!was || options_.travel == TravelMode::kNone)) {
            // Where the ankle was drawn last (so it does not jump as it lands), taken along from
            // the drawn root to the travelling one (the drawn root follows it a little behind),
            // or, in place and at the start, where the pose puts it.
            const Vec3 world = started_ && options_.travel != TravelMode::kNone
                                   ? Vec3(f.drawn + (travel_root_ - root_))
                                   : Vec3(predicted_root + (ankle - body_root));
            f.lock = Vec3(world.x(), heel_, world.z());
            if (!was) f.touch = started_ ? std::max(0.0, f.drawn.y() - heel_) : 0.0;
            f.forward =
                horizontal_direction(leg_toe_tip(*skeleton_, leg, positions_, rotations_) - ankle);
        }
        // The root's ground motion this step were this toe planted: the opposite of its motion
        // in the body's frame.
        const Vec3 offset = toe - body_root;
        f.carry = started_ ? Vec3(f.offset.x() - offset.x(), 0, f.offset.z() - offset.z())
                           : Vec3(Vec3::Zero());
        f.offset = offset;
    }
}

// How far the posed foot of `leg` is above the floor, in the frame positions_ holds: the least of
// the ankle's height less the heel height, the toe joint's and the toe tip's heights.
double Locomotion::foot_clearance(const LegChain& leg) const {
    const double ankle = positions_[static_cast<std::size_t>(leg.foot)].y() - heel_,
                 toe = positions_[static_cast<std::size_t>(leg.toe)].y(),
                 tip = leg_toe_tip(*skeleton_, leg, positions_, rotations_).y();
    return std::min({ankle, toe, tip});
}

// Where the root goes on the ground this step.
void Locomotion::travel(double dt, const Vec3& predicted_root, double turned) {
    const Vec3 before = travel_root_;
    travel_root_.x() = predicted_root.x();
    travel_root_.z() = predicted_root.z();
    // The planted foot that moves back fastest in the body's frame carries the body. Where the
    // two planted feet of a mean-field stride disagree, the other is a heel that has landed
    // ahead, its toe still up and hardly moving back yet, or a toe about to push off behind:
    // neither holds the body back (averaged with them, the in-place models walked at 0.83-0.89
    // m/s once the whole foot was planted from the heel's touch-down).
    int planted = 0;
    Vec3 carry = Vec3::Zero();
    double fastest = 0;
    for (const FootState& f : feet_) {
        if (!f.contact) continue;
        const double forward = to_heading_frame(f.carry, heading_).z();
        if (planted == 0 || forward > fastest) carry = f.carry, fastest = forward;
        ++planted;
    }
    if (planted > 0 && options_.travel == TravelMode::kFeet) {
        // The root moves by the opposite of that foot's motion in the body's frame.
        travel_root_.x() = before.x() + carry.x();
        travel_root_.z() = before.z() + carry.z();
    } else if (planted > 0 && options_.travel == TravelMode::kModel && turned != 0) {
        // The model carries the body; a turn pivots it about the planted foot.
        const Vec3 pivot = [&] {
            for (const FootState& f : feet_)
                if (f.contact) return f.lock;
            return travel_root_;
        }();
        const Vec3 r = rotate_about_y(travel_root_ - pivot, turned);
        travel_root_.x() = pivot.x() + r.x();
        travel_root_.z() = pivot.z() + r.z();
    }
    if (options_.travel == TravelMode::kFeet && started_) {
        // The drawn root follows the feet's through a first-order filter (the legs' IK takes up
        // the few centimetres between): mean-field strides push back unevenly, and the body
        // should not surge and sway with every step.
        const Vec3 gap = to_heading_frame(travel_root_ - root_, heading_);
        const Vec3 step =
            rotate_about_y(Vec3(kFollowLateral * gap.x(), 0, kFollowForward * gap.z()), heading_);
        root_.x() += step.x();
        root_.z() += step.z();
    } else {
        root_.x() = travel_root_.x();
        root_.z() = travel_root_.z();
    }
    if (dt > 0 && started_) {
        const Vec3 v((travel_root_.x() - before.x()) / dt, 0, (travel_root_.z() - before.z()) / dt);
        // Through a flight (no foot down) the body keeps its velocity; otherwise it follows the
        // feet.
        if (planted > 0 || options_.travel != TravelMode::kFeet)
            velocity_ = 0.5 * velocity_ + 0.5 * v;
        speed_ = 0.9 * speed_ + 0.1 * v.norm();
    }
}

// Height of the root: the model's (root motion) or the pose's with the pelvis following the
// planted feet onto the floor; lowered where a planted leg cannot reach its ankle's lock.
void Locomotion::place_vertically(double body_root_y, double model_root_y) {
    if (options_.travel == TravelMode::kModel) {
        root_.y() = model_root_y;
    } else {
        double wanted = pelvis_;
        bool any = false;
        for (int k = 0; k < 2; ++k) {
            if (!feet_[static_cast<std::size_t>(k)].contact) continue;
            // The root height that puts this foot, as posed, on the floor by its lowest part.
            const double p = body_root_y - foot_clearance(legs_[static_cast<std::size_t>(k)]);
            wanted = any ? std::min(wanted, p) : p;
            any = true;
        }
        if (any) pelvis_ = started_ ? 0.5 * pelvis_ + 0.5 * wanted : wanted;
        if (!started_ && !any) pelvis_ = body_root_y;
        root_.y() = pelvis_;
    }
    if (!options_.foot_ik) return;
    // The lowering comes back up over a few steps once no leg needs it (a stretched rear foot let
    // go), rather than the pelvis jumping up in one step and every leg's IK with it.
    double lowered = started_ ? kLoweringKept * lowered_ : 0.0;
    const double root_y = root_.y();
    for (int k = 0; k < 2; ++k) {
        FootState& f = feet_[static_cast<std::size_t>(k)];
        if (!f.contact) continue;
        const LegChain& leg = legs_[static_cast<std::size_t>(k)];
        const Vec3 hip =
            root_ + (positions_[static_cast<std::size_t>(leg.femur)] - positions_[root_joint_]);
        const Vec3& ankle = f.lock;
        const double reach = leg.length_m * 0.99,
                     dx = std::hypot(ankle.x() - hip.x(), ankle.z() - hip.z());
        const double lowering = dx < reach ? hip.y() - (ankle.y() + other_side(reach, dx)) : 1e9;
        // A foot the body has left too far behind (or beside) lets go; otherwise the pelvis
        // comes down so the leg reaches it.
        if (lowering > kMaxLowering)
            f.contact = false, f.left_behind = f.parted = true;
        else
            lowered = std::max(lowered, lowering);
    }
    lowered_ = lowered;
    root_.y() = root_y - lowered;
}

// Holds each planted foot at its lock, flat on the floor, by leg IK. A lifted foot peels off:
// it keeps its lock's place on the ground until its pose is swing_clearance above the floor, then
// eases into its pose over release_steps. A free foot that moves over the ground (swinging
// forward, or coming back into its pose after the body left it behind) rises towards
// swing_clearance above the floor as its speed exceeds swing_speed (mean-field strides drag the
// feet low through the swing): a foot near the floor either stands or clears it. No part of a
// foot goes under the floor.
void Locomotion::plant_feet(std::span<double> out, double body_root_y, double dt) {
    const Vec3 shift = root_ - Vec3(0, body_root_y, 0);
    for (auto& p : positions_) p += shift;  // world positions
    const double clear = options_.swing_clearance_m;
    const Vec3 up = Vec3::UnitY();
    for (int k = 0; k < 2; ++k) {
        FootState& f = feet_[static_cast<std::size_t>(k)];
        const LegChain& leg = legs_[static_cast<std::size_t>(k)];
        const Vec3 toe = positions_[static_cast<std::size_t>(leg.toe)];
        const Vec3 ankle = positions_[static_cast<std::size_t>(leg.foot)];
        const Vec3 tip = leg_toe_tip(*skeleton_, leg, positions_, rotations_);
        const double length = (tip - ankle).norm(), above = foot_clearance(leg);
        // A released foot eases into its pose over release_steps steps, more where its pose has
        // gone further from its place on the ground: it comes up into its swing at about
        // kReleaseReach per step rather than snapping across.
        const double gap = std::hypot(ankle.x() - f.lock.x(), ankle.z() - f.lock.z());
        const double release = std::min(1.0 / std::max(options_.release_steps, 1),
                                        kReleaseReach / std::max(gap, 1e-9));
        if (f.contact)
            f.hold = 1, f.left_behind = false;
        else if (f.hold > 0 && (above > clear || f.left_behind))
            f.hold = std::max(0.0, f.hold - release);
        Vec3 ankle_target, tip_target;
        // The ankle and tip targets of a releasing foot: from flat at its lock towards its pose,
        // at least `lift` above the floor.
        const auto releasing = [&](double lift) {
            const double w = 1 - f.hold;
            ankle_target = f.lock + w * (ankle - f.lock);
            const Vec3 flat = flat_tip(f.lock, f.forward, length);
            tip_target =
                ankle_target +
                (flat - f.lock + w * ((tip - ankle) - (flat - f.lock))).normalized() * length;
            const double up_to = lift * w;  // the foot rises as it eases into its pose
            const double raise = std::max(
                {0.0, heel_ + up_to - ankle_target.y(), up_to - tip_target.y(), up_to - toe.y()});
            ankle_target += raise * up;
            tip_target += raise * up;
        };
        if (f.contact) {
            // The ankle comes down over release_steps steps from the height it was drawn at as
            // it touched down, rather than dropping onto its lock in one step.
            const double w = static_cast<double>(f.planted_steps + 1) /
                             (std::max(options_.release_steps, 1) + 1);
            const Vec3 descent = (1 - std::min(w, 1.0)) * f.touch * up;
            ankle_target = f.lock + descent;
            tip_target = flat_tip(f.lock, f.forward, length) + descent;
        } else if (f.hold > 0) {
            // A foot the body left behind comes off the floor at once (an early toe-off) rather
            // than slide after the body.
            releasing(f.left_behind ? clear : 0.0);
        } else if (const double lift = swing_lift(f, toe, dt); above < lift) {
            ankle_target = ankle + (lift - above) * up;
            tip_target = tip + (lift - above) * up;
        } else {
            f.drawn = ankle;
            continue;
        }
        solve_foot(leg, ankle_target, tip_target, out);
        // A held foot the leg cannot keep at its place on the ground (the body went on without
        // it) lets go and comes up into its swing rather than slide along the floor (a heel the
        // leg cannot bring down stays planted, on its toes).
        const Vec3 slip = positions_[static_cast<std::size_t>(leg.foot)] - ankle_target;
        if (f.hold > 0 && std::hypot(slip.x(), slip.z()) > kHoldSlip) {
            f.contact = false;
            f.left_behind = f.parted = true;
            f.hold = std::max(0.0, f.hold - release);
            releasing(clear);
            solve_foot(leg, ankle_target, tip_target, out);
        }
        for (std::size_t c = 0; c < frame_.size(); ++c) out[c] = frame_[c];
        f.drawn = positions_[static_cast<std::size_t>(leg.foot)];
    }
}

// Solves the foot of `leg` onto `ankle` and `tip` (world, metres) from the frame `out` (with the
// world root) into frame_, positions_ and rotations_. Where the leg cannot reach its ankle's
// target, the tip is aimed again from where the ankle got, at the same height (the foot rolls
// onto its toes); a toe joint under the floor is aimed at the floor instead, and a tip under it
// bends the toe up (leg_toe_lift); where a part of the foot is still under the floor, the foot
// is solved again that much higher. Returns the foot's height above the floor (foot_clearance).
double Locomotion::solve_foot(const LegChain& leg, const Vec3& ankle, const Vec3& tip,
                              std::span<const double> out) {
    const std::size_t foot = static_cast<std::size_t>(leg.foot);
    std::copy(out.begin(), out.end(), frame_.begin());
    fk_pose(*skeleton_, frame_, positions_, rotations_);
    leg_ik_solve_foot(*skeleton_, leg, ankle, tip, frame_, positions_, rotations_);
    // From the ankle where it got to, `point` aimed at `target`'s height, as far out along the
    // targets' direction as it is from the ankle.
    const auto aim = [&](const Vec3& point, double height) {
        const Vec3& reached = positions_[foot];
        const double length = (point - reached).norm(),
                     drop = std::clamp(reached.y() - height, -length, length);
        return Vec3(reached + horizontal_direction(tip - ankle) * other_side(length, drop) -
                    Vec3(0, drop, 0));
    };
    if ((positions_[foot] - ankle).norm() > 1e-3)
        leg_ik_solve_foot(*skeleton_, leg, positions_[foot],
                          aim(leg_toe_tip(*skeleton_, leg, positions_, rotations_), tip.y()),
                          frame_, positions_, rotations_);
    const Vec3& toe = positions_[static_cast<std::size_t>(leg.toe)];
    if (toe.y() < 0)  // the foot pitched onto its toe joint: that on the floor instead
        leg_ik_solve_foot(*skeleton_, leg, positions_[foot], aim(toe, 1e-4), frame_, positions_,
                          rotations_, FootPoint::kToeJoint);
    leg_toe_lift(*skeleton_, leg, 0.0, frame_, positions_, rotations_);
    if (const double below = -foot_clearance(leg); below > 0) {
        // From where it got to, that much higher (and a tenth of a millimetre).
        const Vec3 raise = (below + 1e-4) * Vec3::UnitY();
        const Vec3 a = positions_[foot] + raise,
                   t = leg_toe_tip(*skeleton_, leg, positions_, rotations_) + raise;
        leg_ik_solve_foot(*skeleton_, leg, a, t, frame_, positions_, rotations_);
    }
    return foot_clearance(leg);
}

// How far above the floor a free toe at `toe` (world) is kept: 0 when it is still over the
// ground, swing_clearance once it moves at twice swing_speed (over the ground, or forward in the
// body's frame), in proportion between.
double Locomotion::swing_lift(const FootState& f, const Vec3& toe, double dt) const {
    const double s0 = options_.swing_speed_m_s;
    const double ground =
        started_ && dt > 0 ? std::hypot(toe.x() - f.drawn.x(), toe.z() - f.drawn.z()) / dt : 0.0;
    const double speed = std::max(ground, f.local_velocity.z());
    return options_.swing_clearance_m * std::clamp((speed - s0) / s0, 0.0, 1.0);
}

void Locomotion::apply(std::span<const double> model_frame, double dt, std::span<double> out) {
    const double unit = skeleton_->metres_per_unit();
    const Vec3 model_root = Vec3(model_frame[static_cast<std::size_t>(root_channels_.tx)],
                                 model_frame[static_cast<std::size_t>(root_channels_.ty)],
                                 model_frame[static_cast<std::size_t>(root_channels_.tz)]) *
                            unit;
    model_heading_ = angle_unwrap_near(root_heading(root_channels_, model_frame), model_heading_);
    facing_reference_ =
        started_
            ? angle_unwrap_near(facing_reference_ + 0.05 * (model_heading_ - facing_reference_),
                                facing_reference_)
            : model_heading_;
    const double turned = steer(dt);
    body_pose(model_frame, out);
    const double body_root_y = positions_[root_joint_].y();
    // Where the root would be without the feet: the model's displacement (turned by the steering)
    // or the velocity carried.
    Vec3 predicted(travel_root_.x(), root_.y(), travel_root_.z());
    if (options_.travel == TravelMode::kModel && started_)
        predicted += rotate_about_y(model_root - model_root_, offset_);
    else if (options_.travel == TravelMode::kFeet)
        predicted += velocity_ * dt;
    model_root_ = model_root;
    if (has_legs_) update_contacts(dt, predicted);
    travel(dt, predicted, turned);
    place_vertically(body_root_y, model_root.y());
    out[static_cast<std::size_t>(root_channels_.tx)] = root_.x() / unit;
    out[static_cast<std::size_t>(root_channels_.ty)] = root_.y() / unit;
    out[static_cast<std::size_t>(root_channels_.tz)] = root_.z() / unit;
    if (options_.foot_ik && has_legs_) plant_feet(out, body_root_y, dt);
    started_ = true;
}

double heel_height_from_stance(const GaitModel& model, const std::array<LegChain, 2>& legs) {
    const Skeleton& s = model.skeleton;
    constexpr int kSettle = 20;        // steps from the seed before the gait is measured
    constexpr double kContact = 0.03;  // metres above the toe's lowest: standing
    const int window = std::max(1, static_cast<int>(std::lround(model.step_rate())));
    std::vector<Vec3> p(static_cast<std::size_t>(s.joint_count()));
    std::vector<Mat3> r(static_cast<std::size_t>(s.joint_count()));
    std::vector<double> stance;
    std::array<std::vector<double>, 2> ankle, toe;
    GaitGenerator generator(model);
    for (int g = 0; g < model.gaits.count(); ++g) {
        generator.reset();
        for (auto& v : ankle) v.clear();
        for (auto& v : toe) v.clear();
        for (int t = 0; t < kSettle + kStanceSteps; ++t) {
            generator.step(GaitCommand::single(g));
            if (t < kSettle) continue;
            fk_pose(s, generator.frame(), p, r);
            for (int k = 0; k < 2; ++k) {
                const LegChain& leg = legs[static_cast<std::size_t>(k)];
                ankle[static_cast<std::size_t>(k)].push_back(
                    p[static_cast<std::size_t>(leg.foot)].y());
                toe[static_cast<std::size_t>(k)].push_back(
                    p[static_cast<std::size_t>(leg.toe)].y());
            }
        }
        for (int k = 0; k < 2; ++k) {
            const auto& y = toe[static_cast<std::size_t>(k)];
            const int n = static_cast<int>(y.size());
            for (int t = 0; t < n; ++t) {
                const double lowest = *std::min_element(y.begin() + std::max(0, t - window),
                                                        y.begin() + std::min(n, t + window + 1));
                if (y[static_cast<std::size_t>(t)] <= lowest + kContact)
                    stance.push_back(
                        ankle[static_cast<std::size_t>(k)][static_cast<std::size_t>(t)]);
            }
        }
    }
    const double leg_length = 0.5 * (legs[0].length_m + legs[1].length_m);
    if (stance.empty()) return 0.07 * leg_length;
    const auto tenth = stance.begin() + static_cast<std::ptrdiff_t>(stance.size() / 10);
    std::nth_element(stance.begin(), tenth, stance.end());
    return std::clamp(*tenth, 0.03 * leg_length, 0.15 * leg_length);
}

Result<Motion> locomote(const GaitModel& model, const Motion& generated,
                        const std::vector<double>& headings, const LocomotionOptions& options) {
    auto made = Locomotion::create(model, options);
    if (!made) return made.error();
    Locomotion& l = made.value();
    Motion out;
    out.fps = generated.fps;
    out.values.resize(generated.channel_count(), generated.frame_count());
    if (generated.frame_count() == 0) return out;
    l.reset(generated.frame(0));
    const double facing = l.heading(), dt = 1.0 / generated.fps;
    for (int t = 0; t < generated.frame_count(); ++t) {
        if (t < static_cast<int>(headings.size()))
            l.set_target_heading(facing + headings[static_cast<std::size_t>(t)]);
        l.apply(generated.frame(t), dt,
                {out.values.col(t).data(), static_cast<std::size_t>(out.channel_count())});
    }
    return out;
}

}  // namespace tdbn
