// Signals with known answers for the metrics: the tiny skeleton, and a channel swinging as a sine.
#pragma once

#include <cmath>
#include <numbers>

#include "mocap/asf_reader.h"
#include "mocap/motion.h"
#include "test_support.h"

namespace tdbn::test {

inline Skeleton tiny() { return asf_read(test::fixture("tiny.asf")).value(); }

// A motion whose channel `c` is amplitude * sin(2 pi t / period) degrees.
inline Motion sine_motion(const Skeleton& s, int c, double amplitude, double period, int frames) {
    Motion m;
    m.fps = 40;
    m.values.setZero(s.channel_count(), frames);
    for (int t = 0; t < frames; ++t)
        m.values(c, t) = amplitude * std::sin(2 * std::numbers::pi * t / period);
    return m;
}

}  // namespace tdbn::test
