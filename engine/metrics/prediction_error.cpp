#include "metrics/prediction_error.h"

namespace tdbn {

Result<double> heldout_prediction_error(const GaitModel& model, const std::vector<Motion>& motions,
                                        const std::vector<int>& gaits,
                                        const std::vector<int>& styles) {
    std::vector<LabelledSequence> seqs;
    Vec controls(model.control_count());
    for (std::size_t i = 0; i < motions.size(); ++i) {
        const Eigen::MatrixXd raw = features_from_motion(model.layout, motions[i]);
        const Mat z = model.normaliser.encode(raw).cast<Real>();
        const GaitCommand command =
            GaitCommand::single(gaits[i], i < styles.size() ? styles[i] : 0);
        model.command_controls(command, controls);
        seqs.push_back({tdbn_encode(model.network, z, model.network.feature_temperature), controls,
                        model.clip_controls(command, raw)});
    }
    const TopLayer& top = model.network.top;
    const auto windows = window_all(seqs, top.history, top.frame_step);
    if (windows.empty())
        return Error{"no held-out clip is longer than the model's history (" +
                     std::to_string(top.history * top.frame_step + 1) + " frames)"};
    WindowBatch batch;
    window_fill(seqs, top.history, top.frame_step, windows, batch);
    return top_layer_evaluate(top, batch, model.config.generation.temperature, SesmTerms{})
        .recon_error;
}

}  // namespace tdbn
