#include "app/character_slot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "core/rotation.h"
#include "metrics/smoothness.h"

namespace tdbn::viewer {
namespace {

constexpr float kStillMetresPerSecond = 0.2f;  // below this a travelling character stands still

// A label short enough for a crowded view: itself up to four characters, else its first four.
std::string short_label(const std::string& label) {
    return label.size() <= 4 ? label : label.substr(0, 4);
}

// The root's rotation channels at `step` (outermost first), with the heading taken out of the
// others and put into the vertical one: the lean in the root's own heading frame, which an Euler
// decomposition of the world rotation would swing through 180 degrees in a turn past 90.
Vec3 root_angles_in_heading_frame(const RootChannels& r, const Character& c, int step) {
    const Vec3 angles(c.history(step, r.rotation[0]), c.history(step, r.rotation[1]),
                      c.history(step, r.rotation[2]));
    const Mat3 world = r.axis * euler_to_matrix(r.euler_axes, angles) * r.axis.transpose();
    const Vec3 forward = world.col(2);
    const double heading = std::atan2(forward.x(), forward.z()) * 180.0 / std::numbers::pi;
    const Mat3 lean = r.axis.transpose() * axis_rotation(1, -heading) * world * r.axis;
    Vec3 out = euler_from_matrix(r.euler_axes, lean);
    for (int k = 0; k < 3; ++k)
        if (r.euler_axes[static_cast<std::size_t>(k)] == 1) out[k] += heading;
    return out;
}

}  // namespace

const char* plot_channel_name(const Skeleton& s, int k) {
    static std::set<std::string> names;
    const std::vector<std::string> labels = table1_channels(s);
    return names
        .insert(k < static_cast<int>(labels.size()) ? labels[static_cast<std::size_t>(k)] : "")
        .first->c_str();
}

CharacterSlot::CharacterSlot(const Character& c, const std::array<float, 3>& colour,
                             Renderer& renderer)
    : character_(&c),
      mesh_(renderer.upload(c.mesh())),
      coarse_mesh_(renderer.upload(c.coarse_mesh())),
      joint_mesh_(renderer.upload_joints(c.rest())),
      colour_(colour),
      cached_step_(static_cast<std::size_t>(c.history_capacity()), -1),
      cached_angles_(static_cast<std::size_t>(c.history_capacity())) {
    const Skeleton& s = c.model().skeleton;
    for (int k = 0; k < kPlotChannels; ++k)
        channels_[static_cast<std::size_t>(k)] = s.find_channel(plot_channel_name(s, k));
    if (auto root = root_channels_find(s)) root_ = root.value();
}

void CharacterSlot::release(Renderer& renderer) {
    renderer.release(mesh_);
    renderer.release(coarse_mesh_);
    renderer.release(joint_mesh_);
}

CharacterDraw CharacterSlot::draw(BodyDetail detail, const glm::vec3& offset) const {
    CharacterDraw d = body_draw(detail == BodyDetail::kCoarse ? coarse_mesh_ : mesh_,
                                character_->skin(), colour_);
    d.offset = offset;
    return d;
}

void CharacterSlot::fill_series(UiView& view, int s, bool faded, int scrub,
                                const GaitVocabulary& gaits) {
    const Character& c = *character_;
    const std::size_t k = static_cast<std::size_t>(s);
    if (view.labels[k] != c.label()) {
        view.labels[k] = c.label();
        view.short_labels[k] = short_label(c.label());
    }
    view.colours[k] = colour_;
    view.faded[k] = faded;
    view.recogniser_source[k] = c.recogniser_source().c_str();
    view.ground_speed[k] =
        static_cast<float>(c.ground_speed(static_cast<int>(c.model().step_rate())));
    // A travelling character that hardly moves is in none of the gaits (the recogniser names the
    // nearest one whatever the motion).
    const bool still =
        c.travels() && view.ground_speed[k] >= 0 && view.ground_speed[k] < kStillMetresPerSecond;
    // One answer of the live analysis, read whole (a gait and a style it named together).
    const LiveAnalysis::Answer named = c.analysed();
    const int gait = named.step >= 0 ? named.gait : c.recognised();
    const int style = named.step >= 0 ? named.style : -1;
    view.recognised[k] = gait >= 0 && !still
                             ? c.model().gaits.names[static_cast<std::size_t>(gait)].c_str()
                             : nullptr;
    view.recognised_style[k] = view.recognised[k] && style >= 0
                                   ? c.model().styles.names[static_cast<std::size_t>(style)].c_str()
                                   : nullptr;
    if (s == 0) {
        view.heading = static_cast<float>(std::remainder(c.heading(), 360.0));
        view.travels = c.travels();
        view.learned_turn = c.model().config.turn_input && c.travels();
        if (c.step_count() > 0)
            view.turn_asked = static_cast<float>(c.command_history(c.step_count() - 1).turn_rate);
        view.turning = static_cast<float>(c.turning());
    }
    const int latest = c.step_count() - 1 - scrub;
    view.valid_steps = std::min(kPlotSteps, latest + 1);
    fill_root_angles(latest, view.valid_steps);
    fill_channels(view, k, latest);
    if (s == 0) fill_commands(view, gaits, latest);
}

// Each step's angles once: a step's history does not change while it is recorded.
void CharacterSlot::fill_root_angles(int latest, int valid_steps) {
    if (!root_) return;
    const int capacity = character_->history_capacity();
    for (int j = kPlotSteps - valid_steps; j < kPlotSteps; ++j) {
        const int step = latest - (kPlotSteps - 1 - j);
        const std::size_t slot = static_cast<std::size_t>(step % capacity);
        if (cached_step_[slot] != step)
            cached_step_[slot] = step,
            cached_angles_[slot] = root_angles_in_heading_frame(*root_, *character_, step);
        root_angles_[static_cast<std::size_t>(j)] = cached_angles_[slot];
    }
}

// Angles unwrapped along the plot: the oldest plotted step within -180..180, each later one the
// nearest equivalent angle to the one before, so a turn past 180 degrees (or an Euler angle near
// +-180) draws a continuous line.
void CharacterSlot::fill_channels(UiView& view, std::size_t k, int latest) const {
    for (int p = 0; p < kPlotChannels; ++p) {
        const int ch = channels_[static_cast<std::size_t>(p)];
        auto& values = view.values[k][static_cast<std::size_t>(p)];
        double previous = 0;
        for (int j = 0; j < kPlotSteps; ++j) {
            const int step = latest - (kPlotSteps - 1 - j);
            if (step < 0 || ch < 0) {
                values[static_cast<std::size_t>(j)] = 0.0f;
                continue;
            }
            const double raw = plotted_value(j, step, ch);
            previous = step == latest - (view.valid_steps - 1)
                           ? std::remainder(raw, 360.0)
                           : previous + std::remainder(raw - previous, 360.0);
            values[static_cast<std::size_t>(j)] = static_cast<float>(previous);
        }
    }
}

double CharacterSlot::plotted_value(int j, int step, int ch) const {
    if (root_)
        for (int k = 0; k < 3; ++k)
            if (root_->rotation[static_cast<std::size_t>(k)] == ch)
                return root_angles_[static_cast<std::size_t>(j)][k];
    return character_->history(step, ch);
}

namespace {

// The weight of each of `styles` styles in `c`: style 0 has what the others leave.
void fill_style_weights(std::array<float, kMaxStyles>& out, const GaitCommand& c, int styles) {
    out.fill(0.0f);
    for (int k = 0; k < styles; ++k)
        out[static_cast<std::size_t>(k)] = static_cast<float>(command_style_weight(c, k, styles));
}

}  // namespace

// The command of each plotted step (in the first gaits' terms), and a marker where each change
// of command began, whatever made it (script, keys, buttons): the first step that differs from
// the one before, after a step that did not.
void CharacterSlot::fill_commands(UiView& view, const GaitVocabulary& gaits, int latest) const {
    const Character& c = *character_;
    // The turn a learned turn asks changes every step: a change of command is one of gait or
    // style.
    const auto command = [&](int step) {
        GaitCommand out = gait_command_translate(c.command_history(step), c.model().gaits, gaits);
        out.turn_rate = 0;
        return out;
    };
    view.marker_count = 0;
    for (int j = 0; j < kPlotSteps; ++j) {
        const int step = latest - (kPlotSteps - 1 - j);
        const GaitCommand cmd = step >= 0 ? command(step) : GaitCommand{};
        for (int g = 0; g < kMaxGaits; ++g)
            view.commands[static_cast<std::size_t>(j)][static_cast<std::size_t>(g)] =
                static_cast<float>(cmd.weight[static_cast<std::size_t>(g)]);
        fill_style_weights(view.style_commands[static_cast<std::size_t>(j)], cmd,
                           c.model().styles.count());
        const bool changed = step >= 1 && !(command(step) == command(step - 1));
        const bool steady_before = step < 2 || command(step - 1) == command(step - 2);
        if (j > 0 && changed && steady_before &&
            view.marker_count < static_cast<int>(view.markers.size()))
            view.markers[static_cast<std::size_t>(view.marker_count++)] = j;
    }
}

}  // namespace tdbn::viewer
