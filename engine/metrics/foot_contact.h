#pragma once
// Feet and ground: foot skating (toe speed while in contact) and the net ground speed of the
// root, from forward kinematics. Motions at any rate (their fps is used).

#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// Foot skating: the mean horizontal speed (m/s) of the toes while in contact with the ground
// (in this frame and the one before, no higher than `contact_height` metres above the lowest
// height that toe reaches within one second either way), both feet.
// `in_place` first holds the root's ground-plane position (TX, TZ) at its first value: the
// reference model drops root translation, so its feet are compared with the data walking in
// place, where a planted foot moves back at the walking speed.
// Over the same contact frames, the toe's height above the floor (height 0, as in CMU captures):
// the toe joint's height less `toe_clearance` (3 cm: where a CMU toe joint stands above the floor;
// the locomotion's whole-foot IK puts the toe tip on the floor, the toe joint 0-3 cm above it).
// Median, highest and lowest, metres.
struct FootSkating {
    double speed = 0;             // m/s, over contact frames
    double contact_fraction = 0;  // share of frames with the toe in contact
    double toe_median = 0, toe_highest = 0, toe_lowest = 0;
};
inline constexpr double kToeClearance = 0.03;
FootSkating foot_skating(const Skeleton& skeleton, const Motion& motion, bool in_place,
                         double contact_height = 0.03, double toe_clearance = kToeClearance);

// Net ground speed of the root (m/s) between frames `begin` and `end` (inclusive): the horizontal
// distance between the root's positions there over the time between. 0 without TX/TZ channels.
double ground_speed(const Skeleton& skeleton, const Motion& motion, int begin, int end);

// Direction of the root's net ground displacement between frames `begin` and `end`, degrees
// about +y (0 along +z), as root_heading measures a facing; NaN when it did not move.
double ground_direction(const Skeleton& skeleton, const Motion& motion, int begin, int end);

}  // namespace tdbn
