#pragma once
// Clips labelled by their file names: a pattern such as "dataset-2_{gait}_{style}_*.bvh" (the
// data description's "labels", option --labels) reads each clip's gait and style from its name.
// The pattern is a file-name glob (* ? [ ], folders literal) with {gait} once and {style} at most
// once. A placeholder matches the names of its vocabulary when that is listed, else any run of
// characters but '/' (the shortest that fits; list the gaits when their names hold the pattern's
// separators).

#include <optional>
#include <string>

#include "core/result.h"
#include "gait/gait_config.h"

namespace tdbn {

struct ClipLabel {
    std::string gait, style;  // style empty when the pattern has no {style}
};

// The labels `pattern` gives `file` (a path as named in the configuration), or nothing when it
// does not match. `gaits` and `styles`, when not empty, are the only names their placeholders
// match.
std::optional<ClipLabel> clip_label(const std::string& pattern, const std::string& file,
                                    const GaitVocabulary& gaits, const GaitVocabulary& styles);

// Reads what `data.labels` gives from the folder `dir` into `data`: with no gaits listed, the
// gaits the files name (sorted); with no styles listed and {style} in the pattern, the styles
// (sorted); for every gait listed without clips, its files. The files of `data.held_out_labels`
// become held-out clips of the gait each names, and leave the training clips filled here.
// Without labels it changes nothing. Errors name the pattern, the folder and the key.
Status data_labels_expand(const std::string& dir, DataConfig& data);

// The style of clip `file` by `data.labels`, as an index into data.styles; 0 when there are no
// styles. An error names the file and the key when its name gives no listed style.
Result<int> clip_style(const DataConfig& data, const std::string& file);

}  // namespace tdbn
