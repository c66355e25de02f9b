#include "render/gl_api.h"

namespace tdbn::gl {

Api api;

std::string gl_load(ProcLookup lookup) {
    std::string missing;
#define X(name, type, required)                            \
    api.name = reinterpret_cast<type>(lookup("gl" #name)); \
    if (required && !api.name) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
#include "gl_functions.inc"
#undef X
    return missing;
}

}  // namespace tdbn::gl
