#pragma once
// Locomotion: the character on the ground. A post-process of the generator's frames (the model's
// history is never touched) that places the body in the world, steers it, and plants its feet:
//
// Travel. kModel: a root-motion model travels by its own channels (the generator integrates
//   them; here the step's displacement is turned by the steering). kFeet: an in-place model
//   travels by its feet: while a foot is planted it stays where it touched down, so the root moves
//   by the opposite of that foot's (its toe joint's) motion in the body's frame, of the planted
//   foot that moves back fastest where two are down (a heel landing ahead, its toe still up,
//   hardly moves back yet); with both feet in the air (a running flight) the body carries the
//   velocity it had. kNone: in place.
// Contact. Per foot, from the foot's height above the floor (its lowest part: the ankle less the
//   heel height, the toe joint, the toe tip; the pose placed at the last step's root height) and
//   its toe's speed in the body's frame (planted feet move back, swinging feet forward), with
//   hysteresis: a contact starts low and not swinging, ends high or swinging, or when the body
//   has left the planted foot further behind than the leg reaches.
// Feet. The whole foot is solved (synthesis/leg_ik.h, leg_ik_solve_foot). A planted foot lies on
//   the floor where it touched down, pointing the way it touched down: its ankle at the heel
//   height (the ankle's height above the sole with the heel down, heel_height_from_stance) and
//   its toe tip on the floor (height 0), the toe joint keeping its pose's angle, so the foot's
//   pitch follows the floor. At lift-off it peels off (held in place until clear of the floor,
//   then eased into its pose over release_steps steps); a free foot keeps every part above the
//   floor (the ankle above the heel height, the toe joint and tip above 0), rising to
//   swing_clearance above it as it swings fast. Without root motion the pelvis height follows
//   the planted feet (the body rises and falls as the stance leg bends) and is lowered where a
//   leg cannot reach.
// Steering. A target heading (degrees, world, about +y) that the travel direction approaches
//   at a bounded turn rate (turn_rate_walk at walking speed, turn_rate_run at running speed,
//   between them in proportion); the body turns about its planted foot, so the feet stay put.
//   This turning is edited, not learned. A model with a learned turn (GaitCommand::turn_rate)
//   turns itself: with edit_turn off its heading is left as it generates it, and
//   learned_turn_rate is the turn to ask of it (its caller puts it in the next command).
// Deterministic; a step allocates nothing.

#include <array>
#include <span>
#include <vector>

#include "features/root_motion.h"
#include "gait/gait_model.h"
#include "synthesis/leg_ik.h"

namespace tdbn {

enum class TravelMode { kNone, kModel, kFeet };

// Turn asked of a learned turn per degree of heading error, per second: a quarter turn asks 180
// degrees per second (then the bound), 10 degrees off ask 20.
inline constexpr double kLearnedTurnGain = 2.0;

// "none", "model", "feet"; false if unknown.
bool travel_mode_parse(const std::string& text, TravelMode& out);
const char* travel_mode_name(TravelMode mode);
// kModel for a root-motion model, kFeet otherwise.
TravelMode travel_mode_default(const GaitModel& model);

struct LocomotionOptions {
    TravelMode travel = TravelMode::kFeet;
    bool foot_ik = true;
    double heel_height_m = 0;          // the ankle above the floor, heel down; 0: from the stance
    double contact_on_m = 0.03;        // a contact starts within this of the floor ...
    double contact_off_m = 0.05;       // ... and ends above this
    double swing_speed_m_s = 0.6;      // or when the toe swings forward faster than this
    double swing_clearance_m = 0.035;  // a swinging foot stays this far above the floor
    int release_steps = 4;             // steps over which a released foot returns to its pose
    double turn_rate_walk = 90, turn_rate_run = 60;  // degrees per second
    bool edit_turn = true;  // false: the model's own heading alone (a learned turn), no steering
    double walk_speed_m_s = 1.3, run_speed_m_s = 3.0;  // speeds at which those turn rates apply
};

// What a foot is doing.
struct FootState {
    bool contact = false;
    double hold = 0;               // 1 while planted, easing to 0 after lift-off
    Vec3 lock = Vec3::Zero();      // world position (metres) where its ankle is held (heel down)
    Vec3 forward = Vec3::UnitZ();  // horizontal unit direction from the held ankle to the tip
    Vec3 offset = Vec3::Zero();    // its toe joint from the root, world axes, metres
    Vec3 carry = Vec3::Zero();     // the root's ground motion this step were that toe planted
    Vec3 local =
        Vec3::Zero();  // toe relative to the root in the heading frame (x lateral, z forward)
    Vec3 local_velocity = Vec3::Zero();  // its velocity, m/s
    bool left_behind = false;            // the last contact ended because the leg could not reach
    bool parted = false;    // left behind and not yet off the floor or swinging: it may not land
    double touch = 0;       // how far above its lock its ankle was drawn as it touched down, metres
    int planted_steps = 0;  // steps since the contact began
    Vec3 drawn = Vec3::Zero();  // world position of the ankle as last drawn, metres
};

class Locomotion {
  public:
    // For `model`'s skeleton; fails when the skeleton lacks a translating root, or (with
    // foot_ik or feet travel) the rig's leg roles. Measures the heel height from the model's
    // stance (heel_height_from_stance) unless options.heel_height_m is given.
    static Result<Locomotion> create(const GaitModel& model, const LocomotionOptions& options);

    // Starts over at the world origin, facing the direction of `first_frame` (a generator frame).
    void reset(std::span<const double> first_frame);
    // The heading the travel direction turns towards (degrees about +y).
    void set_target_heading(double degrees) { target_heading_ = degrees; }
    // One step: the generator's frame in, the placed, steered, planted frame out (skeleton
    // channel values; root translation in the skeleton's units). `dt` in seconds.
    void apply(std::span<const double> model_frame, double dt, std::span<double> out);

    double heading() const { return heading_; }  // the body's facing, degrees
    double target_heading() const { return target_heading_; }
    // The turn rate to ask of a model with a learned turn so that it approaches the target
    // heading: kLearnedTurnGain per second of the heading error, within the steering's bound at
    // the current speed (turn_rate_walk .. turn_rate_run), degrees per second.
    double learned_turn_rate() const;
    const Vec3& root() const { return root_; }  // world, metres
    const std::array<FootState, 2>& feet() const { return feet_; }
    double speed() const { return speed_; }  // ground speed, m/s, smoothed
    const LocomotionOptions& options() const { return options_; }
    double heel_height() const { return heel_; }  // metres, as used

  private:
    Locomotion() = default;
    double steer(double dt);
    double turn_rate_bound() const;
    void body_pose(std::span<const double> model_frame, std::span<double> out);
    void update_contacts(double dt, const Vec3& predicted_root);
    void travel(double dt, const Vec3& predicted_root, double turned);
    void place_vertically(double body_root_y, double model_root_y);
    void plant_feet(std::span<double> out, double body_root_y, double dt);
    double swing_lift(const FootState& foot, const Vec3& toe, double dt) const;
    double foot_clearance(const LegChain& leg) const;
    double solve_foot(const LegChain& leg, const Vec3& ankle, const Vec3& tip,
                      std::span<const double> out);

    const Skeleton* skeleton_ = nullptr;
    LocomotionOptions options_;
    RootChannels root_channels_;
    std::size_t root_joint_ = 0;  // the joint that carries the body (rig_root_joint)
    std::array<LegChain, 2> legs_{};
    bool has_legs_ = false;
    double heading_ = 0, target_heading_ = 0;  // world facing and its target
    double model_heading_ = 0;                 // the model's own facing of the last frame
    double offset_ = 0;                        // heading turned by steering: world = model + offset
    Vec3 root_ = Vec3::Zero();                 // world root as drawn, metres
    Vec3 travel_root_ = Vec3::Zero();          // where the feet (or the model) put it on the ground
    Vec3 model_root_ = Vec3::Zero();           // the model's own root (root-motion models), metres
    Vec3 velocity_ = Vec3::Zero();             // ground velocity carried through flight, m/s
    double pelvis_ = 0;   // root height from the planted feet (in place), metres
    double lowered_ = 0;  // how far the root was lowered last step for a leg to reach, metres
    double heel_ = 0;     // the ankle's height above the floor with the heel down, metres
    double speed_ = 0;
    double facing_reference_ = 0;  // the model's facing, smoothed (its sway removed)
    bool started_ = false;
    Vec3 angles_ = Vec3::Zero();  // root angles written last (Euler branch)
    std::array<FootState, 2> feet_{};
    std::vector<Vec3> positions_;  // body-frame FK of the current frame
    std::vector<Mat3> rotations_;
    std::vector<double> frame_;
};

// The ankle's height above the floor with the heel down (metres), from the model's own stance:
// the model generates kStanceSteps steps of each of its gaits from its seed, with its own root
// height (a root-motion model's height channel, else the training data's mean height, on the
// data's floor); over the frames in which a foot stands (its toe joint within 3 cm of the
// lowest it reaches within a second either way, as metrics/foot_contact.h counts contact), the
// tenth percentile of the ankle's height, both feet (the very lowest comes from the model's
// gait transitions). Kept within 3% to 15% of the leg's length. The bundled models: 5.4 cm
// (root motion) to 6.9 cm; the data's own lowest ankle in stance: 6.0 cm.
inline constexpr int kStanceSteps = 200;
double heel_height_from_stance(const GaitModel& model, const std::array<LegChain, 2>& legs);

// Runs locomotion over generated frames (one per step, at `motion.fps`), with a target heading
// per step (degrees, relative to the first step's facing); the result has root translation.
Result<Motion> locomote(const GaitModel& model, const Motion& generated,
                        const std::vector<double>& target_heading_per_step,
                        const LocomotionOptions& options);

}  // namespace tdbn
