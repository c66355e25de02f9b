#pragma once
// Motion: channel values over time for one skeleton.
// Layout: one column per frame, one row per skeleton channel (Skeleton::channel(c)).
// Rotations in degrees, translations in the skeleton's file length units.

#include <Eigen/Core>
#include <span>

namespace tdbn {

// Limits on motion checked where rates and frame counts enter (readers, options, model files):
// frame rates in [kMinFps, kMaxFps] frames per second, at most kMaxFrames frames. A resampling,
// whose size no file bounds, makes at most kMaxResampledValues channel values (80 MB as doubles;
// converting and writing them as BVH takes about 600 MB).
inline constexpr double kMinFps = 0.01, kMaxFps = 10000.0;
inline constexpr int kMaxFrames = 10'000'000;
inline constexpr double kMaxResampledValues = 10'000'000;

struct Motion {
    Eigen::MatrixXd values;  // channel_count x frame_count
    double fps = 120.0;      // frames per second

    int frame_count() const { return static_cast<int>(values.cols()); }
    int channel_count() const { return static_cast<int>(values.rows()); }
    double duration_seconds() const { return fps > 0 ? frame_count() / fps : 0.0; }
    // The channel values of frame `f`.
    std::span<const double> frame(int f) const {
        return {values.col(f).data(), static_cast<std::size_t>(values.rows())};
    }
};

}  // namespace tdbn
