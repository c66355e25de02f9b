// The contact sheet's strip titles name the commands of its script at the two switch steps.
#include <doctest/doctest.h>

#include "app/contact_sheet.h"

using namespace tdbn::viewer;

TEST_CASE("the contact sheet's titles name the commands its script switches between") {
    ContactSheetLayout layout;
    auto titles = contact_sheet_titles(layout);
    CHECK(titles[0] == "walk -> run (run commanded from step 100)");
    CHECK(titles[1] == "run -> walk (walk commanded from step 200)");
    layout.script = "walk+normal@0,walk+exhausted@100,run+active@200";
    titles = contact_sheet_titles(layout);
    CHECK(titles[0] == "walk+normal -> walk+exhausted (walk+exhausted commanded from step 100)");
    CHECK(titles[1] == "walk+exhausted -> run+active (run+active commanded from step 200)");
    // A strip where the script does not change says so; spaces after the commas are the
    // script's, not the commands'; numbers are commands as the script gives them.
    layout.script = "jog@0, walk@50, run@150, walk:0.5+run:0.5@200";
    titles = contact_sheet_titles(layout);
    CHECK(titles[0] == "walk (no change at step 100)");
    CHECK(titles[1] == "run -> walk:0.5+run:0.5 (walk:0.5+run:0.5 commanded from step 200)");
    layout.script = "0@0,1@100,0@200";
    titles = contact_sheet_titles(layout);
    CHECK(titles[0] == "0 -> 1 (1 commanded from step 100)");
    CHECK(titles[1] == "1 -> 0 (0 commanded from step 200)");
}
