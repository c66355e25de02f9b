#include "app/live_analysis.h"

#include "analysis/clip_observation.h"
#include "analysis/gait_analysis.h"

namespace tdbn::viewer {

LiveAnalysis::LiveAnalysis(const GaitModel& model)
    : model_(model),
      input_(Eigen::MatrixXd::Zero(model.skeleton.channel_count(), kWindow)),
      worker_([this] { run(); }) {}

LiveAnalysis::~LiveAnalysis() {
    {
        const std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_one();
    worker_.join();
}

void LiveAnalysis::offer(int step, const std::vector<double>& ring, int capacity, int channels) {
    if (step + 1 < kWindow || (step + 1) % kEvery != 0 || capacity < kWindow) return;
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || pending_) return;  // the worker has the last one still
    for (int i = 0; i < kWindow; ++i) {
        const std::size_t slot = static_cast<std::size_t>((step - kWindow + 1 + i) % capacity);
        for (int c = 0; c < channels; ++c)
            input_(c, i) =
                ring[slot * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
    }
    input_step_ = step;
    pending_ = true;
    lock.unlock();
    wake_.notify_one();
}

void LiveAnalysis::run() {
    Motion window;
    window.fps = model_.step_rate();
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stop_ || pending_; });
        if (stop_) return;
        window.values = input_;
        const int step = input_step_;
        lock.unlock();
        const ObservedClip observed = clip_observe_model_motion(model_, window);
        const GaitAnalysis a = gait_analyse(model_, observed);
        gait_.store(a.gait.empty() ? -1 : a.gait.back(), std::memory_order_relaxed);
        style_.store(a.style.empty() ? -1 : a.style.back(), std::memory_order_relaxed);
        step_.store(step, std::memory_order_release);
        lock.lock();
        pending_ = false;
    }
}

}  // namespace tdbn::viewer
