#pragma once
// Root motion as model features (method.md section 2, extension): the reference model drops root
// translation and walks in place; with these channels the generated character travels.
// Per frame, four channels:
//   0 forward and 1 lateral ground-plane velocity of the root, in the heading frame
//     (skeleton length units per second),
//   2 heading rate (degrees per second),
//   3 height of the root (skeleton length units).
// Heading: the angle about the vertical (+y) axis of the root's forward (+z) axis projected on
// the ground; forward is (sin h, 0, cos h), lateral (cos h, 0, -sin h).
// RootIntegrator turns the channels back into a trajectory: it integrates the heading rate and
// the velocity, places the root there, and turns the pose so its heading is the integrated one.

#include <array>
#include <span>

#include "core/result.h"
#include "core/rotation.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

inline constexpr int kRootMotionChannels = 4;

// Where the root's channels sit in a skeleton frame, and how its rotation composes.
struct RootChannels {
    int tx = -1, ty = -1, tz = -1;
    std::array<int, 3> rotation{};    // channel index of each rotation, outermost first
    std::array<int, 3> euler_axes{};  // their axes, as euler_to_matrix takes them
    Mat3 axis = Mat3::Identity();     // the root's local axis frame
};

// Fails when the root lacks a translation channel or does not have exactly three rotations.
Result<RootChannels> root_channels_find(const Skeleton& skeleton);

// Heading of the root in one frame, degrees in (-180, 180].
double root_heading(const RootChannels& root, std::span<const double> frame);

// Turns the root of `frame` about the vertical (+y) so that its heading is `heading_degrees`,
// writing its rotation channels on the Euler branch nearest `reference` (outermost first; the
// frame's own angles when `reference` is null). Returns the angles written.
Vec3 root_turn_to_heading(const RootChannels& root, double heading_degrees, std::span<double> frame,
                          const Vec3* reference);

// The four channels for every frame (kRootMotionChannels x frames). Velocities and heading rate
// are central differences over `span` frames each side (shorter at the ends); the heading is
// unwrapped first. With `span` equal to the model's frame step, integrating the channels of every
// span-th frame telescopes to the captured path (raw mocap yaw is too noisy for span 1).
Eigen::MatrixXd root_motion_from_motion(const RootChannels& root, const Motion& motion, int span);

// The turn a motion makes at each frame: `heading_rate` (channel 2 above, one value per frame)
// averaged over `seconds` centred on the frame (shorter at the ends), at `fps` frames per second,
// so the sway of each step averages out.
Eigen::RowVectorXd turn_rate_smoothed(const Eigen::RowVectorXd& heading_rate, double fps,
                                      double seconds);

// Places the root of successive frames from their root-motion channels. Allocates nothing.
class RootIntegrator {
  public:
    explicit RootIntegrator(const RootChannels& root) : root_(root) {}
    // Starts at ground position (x, z) with the given heading.
    void reset(double x, double z, double heading_degrees);
    // Advances by `dt` seconds with `channels` (the four above) and writes the root of `frame`:
    // translation from the trajectory, rotation turned about the vertical to the new heading.
    void apply(std::span<const double> channels, double dt, std::span<double> frame);
    double x() const { return x_; }
    double z() const { return z_; }
    double heading() const { return heading_; }

  private:
    RootChannels root_;
    double x_ = 0, z_ = 0, heading_ = 0;
    Vec3 previous_ = Vec3::Zero();  // last root angles written (outermost first)
    bool has_previous_ = false;
};

}  // namespace tdbn
