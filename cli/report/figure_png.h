#pragma once
// Draws an experiment figure (evaluation/figures.h) as a PNG file.

#include <string>

#include "core/result.h"
#include "evaluation/figures.h"

namespace tdbn::report {

// Writes `figure` to `path` atomically.
Status figure_write_png(const FigureData& figure, const std::string& path);

}  // namespace tdbn::report

namespace tdbn::cli {
using report::figure_write_png;
}  // namespace tdbn::cli
