#pragma once
// The files and folders the user names (on the command line or in the panels): what is wrong
// with one, said in a sentence for the status line, and the names the viewer makes from them.

#include <string>

#include "core/result.h"

namespace tdbn::viewer {

// A model's label: its file name without the folder and the .tdbn extension.
std::string model_label(const std::string& path);
// Why `path` cannot be read as a model file, or "" when it can be tried.
std::string model_file_problem(const std::string& path);
// Why a model cannot be saved as `path`, or "".
std::string save_path_problem(const std::string& path);
// `path` when no file is there, else the first free <stem>-NNN<extension> beside it: a save
// never overwrites a model.
Result<std::string> unused_model_path(const std::string& path);
// Why `dir` cannot be a training data folder, or "". With a `skeleton` named (in the folder
// unless absolute) it must be there; with none, the configuration's default is, or the message
// names the folder's own skeleton to give.
// With a configuration file `config` (which names its own skeleton and clips) only the folder and
// the file are checked.
std::string data_folder_problem(const std::string& dir, const std::string& skeleton = "",
                                const std::string& config = "");
// The CMU subject 35 folder where one is found (the working folder's data/, beside `assets`, or
// the shared data), else "data/cmu/35".
std::string default_data_dir(const std::string& assets);

}  // namespace tdbn::viewer
