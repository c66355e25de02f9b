#pragma once
// Acclaim ASF skeleton reader.
// Sections: :units (mass, length, angle deg|rad), :root (order, axis, position, orientation),
// :bonedata (begin/end blocks: id, name, direction, length, axis, dof, limits), :hierarchy.
// Comments (#), CRLF, tabs and odd spacing are accepted; anything else malformed is an Error
// naming the file, the line and the problem.

#include <string>
#include <string_view>

#include "core/result.h"
#include "mocap/skeleton.h"

namespace tdbn {

// Parses ASF text. `source` names the text in error messages (usually its path).
Result<Skeleton> asf_parse(std::string_view text, const std::string& source);

// Reads and parses the ASF file at `path`.
Result<Skeleton> asf_read(const std::string& path);

// Metres per ASF length unit: the file's `length` value is "units per inch" inverted,
// so CMU's `length 0.45` gives 0.0254 / 0.45 = 0.056444 m.
inline double asf_metres_per_unit(double length_field) { return 0.0254 / length_field; }

}  // namespace tdbn
