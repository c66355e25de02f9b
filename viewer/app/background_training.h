#pragma once
// Trains a gait model on a worker thread while the viewer keeps drawing. The UI polls a
// snapshot (progress and the per-epoch curves so far) and takes the model once it is done.
// Training cannot be interrupted; destroying the object waits for it (a few seconds).

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gait/data_options.h"
#include "gait/gait_training.h"

namespace tdbn::viewer {

struct TrainingRequest {
    std::string data;      // folder with the skeleton and the motions
    std::string skeleton;  // its skeleton file (in `data` unless absolute); "": the default
    // A configuration file (configs/*.json: its data description, e.g. BVH clips by labels and
    // styles, and its schedule); "": the reference. The epochs below replace its own.
    std::string config;
    Variant variant = Variant::kOriginal;
    std::uint64_t seed = 1;
    int threads = 2;
    int layer1_epochs = 200, layer2_epochs = 40;
};

struct TrainingSnapshot {
    bool running = false, finished = false;
    double fraction = 0;  // 0 .. 1
    std::string stage, error;
    // Per epoch, from the first epoch of the first RBM on: layer 1 averaged over the RBMs that
    // have reached that epoch, each RBM's own (per body part), and layer 2.
    std::vector<float> rbm_recon, rbm_free_energy, top_recon;
    std::vector<std::vector<float>> part_recon, part_free_energy;
    int layer1_epochs = 0, layer2_epochs = 0;  // of the run
};

class BackgroundTraining {
  public:
    BackgroundTraining() = default;
    BackgroundTraining(const BackgroundTraining&) = delete;
    BackgroundTraining& operator=(const BackgroundTraining&) = delete;
    ~BackgroundTraining();

    // Starts training; false with `error` when one is already running.
    bool start(const TrainingRequest& request, std::string& error);
    // Copies the current state into `out` (reusing its storage).
    void snapshot(TrainingSnapshot& out) const;
    // The trained model, once, after a successful run.
    std::optional<GaitModel> take_model();
    bool running() const;

  private:
    void run(TrainingRequest request);
    // Ends the run with `error`.
    void fail(const std::string& error);
    // An epoch of RBM `unit` of layer 1 (of `parts`): its curves and the mean over the RBMs that
    // have reached that epoch. The caller holds the mutex.
    void record_rbm_epoch(int unit, const EpochStats& stats, int parts, int layer1_epochs);

    mutable std::mutex mutex_;
    TrainingSnapshot state_;
    std::vector<std::vector<EpochStats>> parts_;
    std::optional<GaitModel> model_;
    std::thread worker_;
};

}  // namespace tdbn::viewer
