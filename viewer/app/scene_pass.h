#pragma once
// The passes of the scene after its bodies, and how their joints are marked: the ground with the
// shadows, drawn last (the depth test then skips its fragments behind the bodies) and only where
// no expanded panel hides it once the UI is laid out (they are opaque); then the expanded panels'
// rectangles in their background colour, when the panels leave that to the renderer
// (UiState::panels_prefilled). Its buffers are kept from frame to frame.

#include <array>
#include <vector>

#include "render/renderer.h"
#include "ui/panels.h"

namespace tdbn::viewer {

class ScenePass {
  public:
    ScenePass();
    // The shadows the ground is drawn with (a shown character's, the clicked goal's).
    std::vector<Shadow>& shadows() { return shadows_; }
    // The ground at height `ground` with shadows(), outside the panels of `state`.
    void draw_ground(Renderer& renderer, const UiState& state, float ground, int width, int height);
    void fill_panels(Renderer& renderer, const UiState& state, int width, int height);
    // Joint markers in `mode` whatever the panels say (image tests, the contact sheet); kOff
    // leaves them to the panels.
    void force_joint_markers(JointMarkers mode) { forced_markers_ = mode; }
    // How joints are marked: as forced, else dots when the panels show joints.
    JointMarkers joint_markers(const UiState& state) const;

  private:
    std::vector<Shadow> shadows_;
    std::vector<std::array<float, 4>> covered_;  // the opaque panels
    std::vector<PixelRect> visible_;             // the image outside them
    std::vector<PixelRect> panel_rects_;         // the expanded panels, filled with their colour
    JointMarkers forced_markers_ = JointMarkers::kOff;
};

}  // namespace tdbn::viewer
