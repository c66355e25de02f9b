#pragma once
// Hesitation: a leg that stops swinging, as a generated gait may do for a while after a command
// change while the model wavers between gaits; captured walking and running never does. The
// swing is read on the thigh (femur RX), which moves through the whole stride: the foot (foot
// RX) is nearly still through the stance of a walk (subject 35's walks: 22 to 40 steps of foot RX
// within 10 degrees over 20 steps), while no clip of subject 35 ever holds a thigh within 10
// degrees over 20 steps. Motions at the model's step rate.

#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// The longest stretch, in steps, in which a leg stops swinging: its femur RX angle spans less than
// `still_degrees` (max - min) over `window` consecutive steps; overlapping still windows join
// into one stretch. Either leg (lfemur.RX, rfemur.RX); 0 when neither ever stops; -1 when the
// skeleton lacks those channels.
int longest_leg_hesitation(const Skeleton& skeleton, const Motion& motion, int window = 20,
                           double still_degrees = 10.0);

}  // namespace tdbn
