#pragma once
// A character as the viewer draws and plots it: the simulation's character (app/character.h),
// its meshes on the GPU (the full body, the coarse one, the joint markers), its colour, and the
// channels its plots show, with the root's angles in its heading frame kept per recorded step.
// Filling its panels' figures allocates nothing.

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "app/character.h"
#include "features/root_motion.h"
#include "render/renderer.h"
#include "ui/panels.h"

namespace tdbn::viewer {

// Channel k of the first kPlotChannels of the skeleton's Table-1 channels ("" past their end),
// kept for the life of the program (the view holds the names as C strings).
const char* plot_channel_name(const Skeleton& skeleton, int k);

class CharacterSlot {
  public:
    // Uploads the character's meshes to `renderer` and finds its plotted channels. `character`
    // must outlive the slot.
    CharacterSlot(const Character& character, const std::array<float, 3>& colour,
                  Renderer& renderer);
    // Gives the meshes back to `renderer`; the slot is not drawn after.
    void release(Renderer& renderer);

    const Character& character() const { return *character_; }
    const std::array<float, 3>& colour() const { return colour_; }
    // The body in its pose at `detail`, in its colour, moved by `offset` (metres).
    CharacterDraw draw(BodyDetail detail, const glm::vec3& offset) const;
    const GpuMesh& joint_markers() const { return joint_mesh_; }

    // Series `series` of the panels: label, colour (`faded` when another is highlighted),
    // recognised gait, speed, and the plotted channels over the kPlotSteps steps up to `scrub`
    // steps before the latest; series 0 also gives the heading and the command timeline (in
    // `gaits`' terms).
    void fill_series(UiView& view, int series, bool faded, int scrub, const GaitVocabulary& gaits);

  private:
    void fill_root_angles(int latest, int valid_steps);
    void fill_channels(UiView& view, std::size_t series, int latest) const;
    void fill_commands(UiView& view, const GaitVocabulary& gaits, int latest) const;
    // Channel `channel` at plotted step `plotted` (step `step`): the root's rotations in its
    // heading frame, the others as recorded.
    double plotted_value(int plotted, int step, int channel) const;

    const Character* character_;
    GpuMesh mesh_, coarse_mesh_, joint_mesh_;
    std::array<float, 3> colour_;
    std::array<int, kPlotChannels> channels_{};
    std::optional<RootChannels> root_;  // if the skeleton has one
    // The root's angles of each recorded step, by its slot in the history (-1: none yet).
    std::vector<int> cached_step_;
    std::vector<Vec3> cached_angles_;
    std::array<Vec3, kPlotSteps> root_angles_{};  // of the plotted steps
};

}  // namespace tdbn::viewer
