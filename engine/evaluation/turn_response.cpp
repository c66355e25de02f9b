#include "evaluation/turn_response.h"

#include <algorithm>
#include <cmath>

#include "core/rotation.h"
#include "features/pose_features.h"
#include "metrics/foot_contact.h"
#include "synthesis/gait_generator.h"
#include "synthesis/locomotion.h"

namespace tdbn {

namespace {

// The frames of `motion` in [begin, end).
Motion motion_slice(const Motion& motion, int begin, int end) {
    return {motion.values.middleCols(begin, end - begin), motion.fps};
}

// Adds the skating of every stretch of `clip` at least one second long whose turn rate is at
// least kTurningRate, weighted by its frames.
void turning_skating_add(const Skeleton& skeleton, const Motion& clip,
                         const Eigen::RowVectorXd& turn, double& weighted, double& frames) {
    const int n = clip.frame_count(), shortest = static_cast<int>(std::lround(clip.fps));
    for (int f = 0; f < n;) {
        if (std::fabs(turn[f]) < kTurningRate) {
            ++f;
            continue;
        }
        int end = f;
        while (end < n && std::fabs(turn[end]) >= kTurningRate) ++end;
        if (end - f >= shortest) {
            const FootSkating skate =
                foot_skating(skeleton, motion_slice(clip, f, end), /*in_place=*/false);
            weighted += skate.speed * (end - f);
            frames += end - f;
        }
        f = end;
    }
}

// Standard deviation of `values`.
double deviation(const std::vector<double>& values) {
    double mean = 0, squares = 0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    for (double v : values) squares += (v - mean) * (v - mean);
    return std::sqrt(squares / static_cast<double>(values.size()));
}

}  // namespace

TurnRange turn_range(const GaitModel& m, const std::vector<Motion>& clips) {
    return turn_range(m.skeleton, m.layout.root, m.network.top.frame_step, clips);
}

TurnRange turn_range(const Skeleton& skeleton, const RootChannels& root, int span,
                     const std::vector<Motion>& clips) {
    std::vector<double> all;
    double weighted = 0, turning = 0;
    for (const Motion& c : clips) {
        const Eigen::MatrixXd rm = root_motion_from_motion(root, c, span);
        const Eigen::RowVectorXd turn = turn_rate_smoothed(rm.row(2), c.fps, kTurnSmoothingSeconds);
        all.insert(all.end(), turn.data(), turn.data() + turn.size());
        turning_skating_add(skeleton, c, turn, weighted, turning);
    }
    TurnRange r;
    if (turning > 0) {
        r.turning_skating = weighted / turning;
        r.turning_share = turning / static_cast<double>(all.size());
    }
    if (all.empty()) return r;
    std::sort(all.begin(), all.end());
    const auto at = [&](double q) {
        return all[static_cast<std::size_t>(q * static_cast<double>(all.size() - 1))];
    };
    r.p05 = at(0.05), r.p50 = at(0.5), r.p95 = at(0.95);
    r.largest = std::max(std::fabs(all.front()), std::fabs(all.back()));
    return r;
}

Result<std::vector<TurnTrial>> turn_response(const GaitModel& m, GaitCommand command,
                                             const std::vector<double>& rates, int settle,
                                             int steps) {
    if (!m.layout.has_root_motion())
        return Error{"the turn response needs a model with root motion"};
    if (settle < 0 || steps < 2) return Error{"the turn response needs at least 2 measured steps"};
    const double dt = 1.0 / m.step_rate(), unit = m.skeleton.metres_per_unit();
    const RootChannels& root = m.layout.root;
    std::vector<TurnTrial> out;
    for (double rate_asked : rates) {
        command.turn_rate = rate_asked;
        const Motion motion = generate_motion(
            m, std::vector<GaitCommand>(static_cast<std::size_t>(settle + steps), command));
        double heading = 0, first = 0, path = 0;
        for (int s = settle; s < settle + steps; ++s) {
            const auto frame = motion.values.col(s);
            const double h =
                root_heading(root, {frame.data(), static_cast<std::size_t>(frame.size())});
            heading = s == settle ? h : angle_unwrap_near(h, heading);
            if (s == settle) first = heading;
            if (s > settle) {
                const auto before = motion.values.col(s - 1);
                path +=
                    std::hypot(frame[root.tx] - before[root.tx], frame[root.tz] - before[root.tz]);
            }
        }
        const double seconds = (steps - 1) * dt;
        const Motion settled = motion_slice(motion, settle, settle + steps);
        // The heading rate of the settled steps as the data's is read (root motion, channel 2).
        const Eigen::RowVectorXd smooth = turn_rate_smoothed(
            root_motion_from_motion(root, settled, 1).row(2), m.step_rate(), kTurnSmoothingSeconds);
        LocomotionOptions o;
        o.travel = TravelMode::kModel;
        o.edit_turn = false;
        auto placed = locomote(m, motion, {}, o);
        if (!placed) return placed.error();
        out.push_back(
            {rate_asked, (heading - first) / seconds, path * unit / seconds,
             deviation({smooth.data(), smooth.data() + smooth.size()}),
             foot_skating(m.skeleton, settled, /*in_place=*/false).speed,
             foot_skating(m.skeleton, motion_slice(placed.value(), settle, settle + steps),
                          /*in_place=*/false)
                 .speed});
    }
    return out;
}

}  // namespace tdbn
