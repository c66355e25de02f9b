#pragma once
// The gait and the style a model's own analysis (analysis/gait_analysis.h) names in a character's
// latest steps: for a model with styles, which the leg-motion recogniser cannot tell apart.
// Every kEvery steps the last kWindow steps, as drawn, are analysed on a worker thread: an answer
// is of the last step offered before the analysis began, and a boundary that comes while the
// worker is busy is passed over. The character's step only copies frames into a buffer sized
// here. For models whose steps are their training frames (top-layer frame_step 1).

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "gait/gait_model.h"

namespace tdbn::viewer {

class LiveAnalysis {
  public:
    static constexpr int kWindow = 60;  // steps analysed: two strides of the slowest Bandai walk
    static constexpr int kEvery = 10;   // steps between two analyses

    // Whether a character of `model` with a history of `capacity` steps is named this way: a
    // model with styles, whose steps are its training frames, and a history of kWindow steps.
    static bool suits(const GaitModel& model, int capacity) {
        return model.styles.count() > 0 && model.network.top.frame_step == 1 && capacity >= kWindow;
    }

    // `model` must outlive this.
    explicit LiveAnalysis(const GaitModel& model);
    LiveAnalysis(const LiveAnalysis&) = delete;
    LiveAnalysis& operator=(const LiveAnalysis&) = delete;
    // Waits for an analysis under way, then stops the worker.
    ~LiveAnalysis();

    // After the character's step `step` (0 for its first): `ring` holds its frames as drawn,
    // `capacity` steps of `channels` values, step t in slot t % capacity. Hands the last kWindow
    // steps to the worker when step + 1 is a multiple of kEvery and at least kWindow; true when
    // it did (false also while the worker is busy, or for a ring of another shape).
    bool offer(int step, const std::vector<double>& ring, int capacity, int channels);

    // Waits until the worker has answered the window it was last handed.
    void wait_idle();

    // One answer: the step it is of, and the gait and the style named there.
    struct Answer {
        int step = -1, gait = -1, style = -1;  // -1 before the first
    };
    // The latest answer, read whole.
    Answer answer() const;

    // The `window.cols()` steps up to `step` of `ring` (as offer reads it) into `window`
    // (channels x steps, oldest first).
    static void copy_window(int step, const std::vector<double>& ring, int capacity,
                            Eigen::MatrixXd& window);

  private:
    void run();

    const GaitModel& model_;
    std::mutex mutex_;
    std::condition_variable wake_, idle_;
    bool pending_ = false, stop_ = false;  // under mutex_
    Eigen::MatrixXd input_;                // channels x kWindow, under mutex_
    int input_step_ = -1;                  // the step input_ ends at, under mutex_
    std::atomic<std::uint64_t> answer_;    // Answer packed: step, gait + 1, style + 1
    std::thread worker_;
};

}  // namespace tdbn::viewer
