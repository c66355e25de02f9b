#include "app/live_analysis.h"

#include "analysis/clip_observation.h"
#include "analysis/gait_analysis.h"

namespace tdbn::viewer {

namespace {

// An answer in one word, so that it is read whole: the step in the high 32 bits (as stored, -1
// before the first), the gait + 1 and the style + 1 in 16 bits each.
std::uint64_t pack(const LiveAnalysis::Answer& a) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a.step)) << 32) |
           (static_cast<std::uint64_t>(a.gait + 1) << 16) | static_cast<std::uint64_t>(a.style + 1);
}

LiveAnalysis::Answer unpack(std::uint64_t w) {
    return {static_cast<int>(static_cast<std::int32_t>(w >> 32)),
            static_cast<int>((w >> 16) & 0xffff) - 1, static_cast<int>(w & 0xffff) - 1};
}

}  // namespace

LiveAnalysis::LiveAnalysis(const GaitModel& model)
    : model_(model),
      input_(Eigen::MatrixXd::Zero(model.skeleton.channel_count(), kWindow)),
      answer_(pack({})),
      worker_([this] { run(); }) {}

LiveAnalysis::~LiveAnalysis() {
    {
        const std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_one();
    worker_.join();
}

LiveAnalysis::Answer LiveAnalysis::answer() const {
    return unpack(answer_.load(std::memory_order_acquire));
}

void LiveAnalysis::copy_window(int step, const std::vector<double>& ring, int capacity,
                               Eigen::MatrixXd& window) {
    const Eigen::Index channels = window.rows(), steps = window.cols();
    for (Eigen::Index i = 0; i < steps; ++i) {
        const std::size_t slot = static_cast<std::size_t>((step - steps + 1 + i) % capacity);
        for (Eigen::Index c = 0; c < channels; ++c)
            window(c, i) =
                ring[slot * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
    }
}

bool LiveAnalysis::offer(int step, const std::vector<double>& ring, int capacity, int channels) {
    if (step + 1 < kWindow || (step + 1) % kEvery != 0 || capacity < kWindow ||
        channels != input_.rows() ||
        ring.size() != static_cast<std::size_t>(capacity) * static_cast<std::size_t>(channels))
        return false;
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || pending_) return false;  // the worker has the last one still
    copy_window(step, ring, capacity, input_);
    input_step_ = step;
    pending_ = true;
    lock.unlock();
    wake_.notify_one();
    return true;
}

void LiveAnalysis::wait_idle() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [this] { return !pending_ || stop_; });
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
        answer_.store(pack({step, a.gait.empty() ? -1 : a.gait.back(),
                            a.style.empty() ? -1 : a.style.back()}),
                      std::memory_order_release);
        lock.lock();
        pending_ = false;
        idle_.notify_all();
    }
}

}  // namespace tdbn::viewer
