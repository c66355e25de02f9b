#include "evaluation/turn_response.h"

#include <algorithm>
#include <cmath>

#include "core/rotation.h"
#include "features/pose_features.h"
#include "synthesis/gait_generator.h"

namespace tdbn {

TurnRange turn_range(const GaitModel& m, const std::vector<Motion>& clips) {
    std::vector<double> all;
    for (const Motion& c : clips) {
        const Eigen::MatrixXd rm =
            root_motion_from_motion(m.layout.root, c, m.network.top.frame_step);
        const Eigen::RowVectorXd turn = turn_rate_smoothed(rm.row(2), c.fps, kTurnSmoothingSeconds);
        all.insert(all.end(), turn.data(), turn.data() + turn.size());
    }
    TurnRange r;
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
    for (double rate : rates) {
        command.turn_rate = rate;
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
        out.push_back({rate, (heading - first) / seconds, path * unit / seconds});
    }
    return out;
}

}  // namespace tdbn
