// The rig's roles of a skeleton by name (the rig's tests).
#pragma once

#include <map>
#include <string>

#include "mocap/rig.h"
#include "mocap/skeleton.h"

namespace tdbn::test {

// The joint name of every role, keyed by role name ("" where missing).
inline std::map<std::string, std::string> roles_of(const Skeleton& s) {
    std::map<std::string, std::string> out;
    for (Role r : roles_all())
        out[std::string(role_name(r))] = s.rig().has(r) ? s.joint_name(s.rig().joint(r)) : "";
    return out;
}

}  // namespace tdbn::test
