#pragma once
// The paper's Figure 5 as one image: for every loaded variant (a row), skeleton snapshots at
// chosen steps of a command script (columns; walk-run-walk unless --commands gives another), each
// seen from the side.

#include <array>
#include <string>
#include <vector>

#include "app/viewer_app.h"

namespace tdbn::viewer {

struct ContactSheetLayout {
    std::vector<int> steps{92, 100, 108, 116, 124, 132, 192, 200, 208, 216, 224, 232};
    int tile_width = 120, tile_height = 200;
    int label_width = 80, header_height = 44;
    int gap = 16;  // between the strips of the two switches
    int switch_step = 100, switch_back_step = 200;
    // The command script the sheet shows ("walk@0,run@100,walk@200"): the strips' titles name the
    // commands it changes between at the two switch steps.
    std::string script = "walk@0,run@100,walk@200";
    int width() const;
    int height(int rows) const;
};

// The titles of the sheet's two strips, from its script (one that command_script_parse takes)
// and switch steps: "walk -> run (run commanded from step 100)" and "run -> walk (walk commanded
// from step 200)"; a strip where the script does not change is "walk (no change at step 100)".
std::array<std::string, 2> contact_sheet_titles(const ContactSheetLayout& layout);

// Steps `app` (all variants side by side, driven by its command script) through the layout's
// steps and draws the sheet into the current framebuffer (layout.width() x layout.height(rows)),
// labels by Dear ImGui; `rgb` gets the image. The app must have been initialised side by side.
void contact_sheet_render(ViewerApp& app, const ContactSheetLayout& layout,
                          std::vector<unsigned char>& rgb);

}  // namespace tdbn::viewer
