#pragma once
// Side by side, the characters stand abreast in the group's own frame: each is drawn at the
// group's centre plus its lane along the group's right (lanes 1.5 m apart), whatever its own
// travel and turns, so models that walk at different speeds or were added late stay in line.
// A lane's shift follows its target's steady motion as it goes (a model that runs faster than
// the others, the group turning) and eases in the rest with a time constant of 0.4 s (the body
// keeps its sway); it jumps there when the group is first shown or a character joins it.

#include <glm/glm.hpp>
#include <vector>

#include "app/simulation.h"

namespace tdbn::viewer {

class Lanes {
  public:
    // Moves each character's shift towards its lane, when `side_by_side`, by `dt` seconds.
    void place(const Simulation& simulation, bool side_by_side, double dt);
    // Where character i is drawn relative to where it is: its shift side by side, else none.
    glm::vec3 offset(int i, bool side_by_side) const;

  private:
    std::vector<glm::vec3> shifts_;   // per character
    std::vector<glm::vec3> rates_;    // its target's motion, averaged over about a second, m/s
    std::vector<glm::vec3> targets_;  // its target last frame
    bool placed_ = false;             // the shifts were set for the group last time
};

}  // namespace tdbn::viewer
