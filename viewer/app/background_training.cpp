#include "app/background_training.h"

#include <algorithm>

namespace tdbn::viewer {

BackgroundTraining::~BackgroundTraining() {
    if (worker_.joinable()) worker_.join();
}

bool BackgroundTraining::start(const TrainingRequest& request, std::string& error) {
    std::lock_guard lock(mutex_);
    if (state_.running) {
        error = "a training is already running";
        return false;
    }
    if (worker_.joinable()) worker_.join();
    state_ = TrainingSnapshot{};
    state_.running = true;
    state_.stage = "loading " + request.data;
    state_.layer1_epochs = request.layer1_epochs;
    state_.layer2_epochs = request.layer2_epochs;
    parts_.clear();
    model_.reset();
    worker_ = std::thread([this, request] { run(request); });
    return true;
}

void BackgroundTraining::run(TrainingRequest request) {
    DataOptions options;
    options.skeleton = request.skeleton;
    auto made = config_with_options(request.config, options, request.data);
    if (!made) return fail(made.error().message);
    GaitConfig config = std::move(made).value();
    config.model.layer1.epochs = request.layer1_epochs;
    config.model.layer2.epochs = request.layer2_epochs;
    auto set = training_set_load(request.data, config);
    if (!set) return fail(set.error().message);
    const int parts = static_cast<int>(set.value().parts.size());
    {
        std::lock_guard lock(mutex_);
        parts_.assign(static_cast<std::size_t>(parts), {});
        state_.part_recon.assign(static_cast<std::size_t>(parts), {});
        state_.part_free_energy.assign(static_cast<std::size_t>(parts), {});
        state_.stage = "layer 1: " + std::to_string(parts) + " RBMs";
    }
    const auto progress = [&](int layer, int unit, const EpochStats& s) {
        std::lock_guard lock(mutex_);
        if (layer == 1 && unit >= 0 && unit < parts) {
            record_rbm_epoch(unit, s, parts, request.layer1_epochs);
        } else if (layer == 2 && unit < 0) {
            state_.stage = "layer 2: the temporal layer";
        } else if (layer == 2) {
            state_.top_recon.push_back(static_cast<float>(s.recon_error));
            state_.fraction =
                0.6 + 0.4 * static_cast<double>(state_.top_recon.size()) / request.layer2_epochs;
        }
    };
    auto model = gait_train(set.value(), config, request.variant, request.seed, request.threads,
                            progress, nullptr);
    if (!model) return fail(model.error().message);
    std::lock_guard lock(mutex_);
    state_.running = false;
    state_.finished = true;
    state_.fraction = 1;
    state_.stage = std::string("trained ") + variant_name(request.variant) + ", seed " +
                   std::to_string(request.seed);
    model_ = std::move(model).value();
}

void BackgroundTraining::fail(const std::string& error) {
    std::lock_guard lock(mutex_);
    state_.running = false;
    state_.finished = true;
    state_.error = error;
}

void BackgroundTraining::record_rbm_epoch(int unit, const EpochStats& s, int parts,
                                          int layer1_epochs) {
    auto& curve = parts_[static_cast<std::size_t>(unit)];
    curve.push_back(s);
    state_.part_recon[static_cast<std::size_t>(unit)].push_back(static_cast<float>(s.recon_error));
    state_.part_free_energy[static_cast<std::size_t>(unit)].push_back(
        static_cast<float>(s.free_energy));
    // The mean at this epoch over the RBMs that have reached it (each RBM's epochs come in order,
    // so the curve grows by one at most).
    const std::size_t e = curve.size() - 1;
    double recon = 0, fe = 0, done = 0;
    int reached = 0;
    for (const auto& c : parts_) {
        done += static_cast<double>(c.size());
        if (c.size() <= e) continue;
        recon += c[e].recon_error;
        fe += c[e].free_energy;
        ++reached;
    }
    if (state_.rbm_recon.size() <= e) {
        state_.rbm_recon.resize(e + 1);
        state_.rbm_free_energy.resize(e + 1);
    }
    state_.rbm_recon[e] = static_cast<float>(recon / reached);
    state_.rbm_free_energy[e] = static_cast<float>(fe / reached);
    state_.fraction = 0.6 * done / (static_cast<double>(parts) * layer1_epochs);
}

void BackgroundTraining::snapshot(TrainingSnapshot& out) const {
    std::lock_guard lock(mutex_);
    out.running = state_.running;
    out.finished = state_.finished;
    out.fraction = state_.fraction;
    if (out.stage != state_.stage) out.stage = state_.stage;
    if (out.error != state_.error) out.error = state_.error;
    out.rbm_recon.assign(state_.rbm_recon.begin(), state_.rbm_recon.end());
    out.rbm_free_energy.assign(state_.rbm_free_energy.begin(), state_.rbm_free_energy.end());
    out.top_recon.assign(state_.top_recon.begin(), state_.top_recon.end());
    out.part_recon.resize(state_.part_recon.size());
    out.part_free_energy.resize(state_.part_free_energy.size());
    for (std::size_t p = 0; p < state_.part_recon.size(); ++p) {
        out.part_recon[p].assign(state_.part_recon[p].begin(), state_.part_recon[p].end());
        out.part_free_energy[p].assign(state_.part_free_energy[p].begin(),
                                       state_.part_free_energy[p].end());
    }
    out.layer1_epochs = state_.layer1_epochs;
    out.layer2_epochs = state_.layer2_epochs;
}

std::optional<GaitModel> BackgroundTraining::take_model() {
    std::lock_guard lock(mutex_);
    std::optional<GaitModel> m = std::move(model_);
    model_.reset();
    return m;
}

bool BackgroundTraining::running() const {
    std::lock_guard lock(mutex_);
    return state_.running;
}

}  // namespace tdbn::viewer
