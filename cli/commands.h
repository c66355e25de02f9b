#pragma once
// Each subcommand of `tdbn` registers itself on the app; its callback returns the exit code
// through `exit_code` (0 success, 1 bad input or failure).

#include <CLI/CLI.hpp>

namespace tdbn::cli {

void register_info(CLI::App& app, int& exit_code);
void register_convert(CLI::App& app, int& exit_code);
void register_train(CLI::App& app, int& exit_code);
void register_generate(CLI::App& app, int& exit_code);
void register_experiment(CLI::App& app, int& exit_code);
void register_analyze(CLI::App& app, int& exit_code);

// Prints "tdbn: error: <message>" to stderr and returns 1.
int report_error(const std::string& message);

// The command line this process was started with, words separated by spaces (for reports).
const std::string& command_line();

}  // namespace tdbn::cli
