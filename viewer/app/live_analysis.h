#pragma once
// The gait and the style a model's own analysis (analysis/gait_analysis.h) names in a character's
// latest steps: for a model with styles, which the leg-motion recogniser cannot tell apart.
// Every kEvery steps the last kWindow steps, as drawn, are analysed on a worker thread, so the
// answer trails the motion by kEvery steps and the time the analysis takes. The
// character's step only copies frames into a buffer sized here, and passes its turn while the
// worker is still busy with the last one.

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "gait/gait_model.h"

namespace tdbn::viewer {

class LiveAnalysis {
  public:
    static constexpr int kWindow = 60;  // steps analysed: two strides of the slowest Bandai walk
    static constexpr int kEvery = 10;   // steps between two analyses

    // `model` must outlive this.
    explicit LiveAnalysis(const GaitModel& model);
    LiveAnalysis(const LiveAnalysis&) = delete;
    LiveAnalysis& operator=(const LiveAnalysis&) = delete;
    // Waits for an analysis under way, then stops the worker.
    ~LiveAnalysis();

    // After the character's step `step` (0 for its first): `ring` holds its frames as drawn,
    // `capacity` steps of `channels` values, step t in slot t % capacity. Hands the last kWindow
    // steps to the worker every kEvery steps (capacity must be at least kWindow).
    void offer(int step, const std::vector<double>& ring, int capacity, int channels);

    // The latest answer: the gait and the style at the last step analysed, -1 before the first.
    int gait() const { return gait_.load(std::memory_order_relaxed); }
    int style() const { return style_.load(std::memory_order_relaxed); }
    // The step the latest answer is of, -1 before the first.
    int step() const { return step_.load(std::memory_order_acquire); }

  private:
    void run();

    const GaitModel& model_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool pending_ = false, stop_ = false;  // under mutex_
    Eigen::MatrixXd input_;                // channels x kWindow, under mutex_
    int input_step_ = -1;                  // the step input_ ends at, under mutex_
    std::atomic<int> gait_{-1}, style_{-1}, step_{-1};
    std::thread worker_;
};

}  // namespace tdbn::viewer
