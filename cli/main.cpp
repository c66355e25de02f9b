// tdbn: inspect and convert motion files, train TDBN models, generate motion, run experiments.
#include <iostream>

#include "commands.h"

namespace tdbn::cli {
namespace {
std::string g_command_line;

// A word as a shell reads it back: quoted when it holds anything but plain characters.
std::string shell_word(const std::string& w) {
    if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%") == std::string::npos)
        return w;
    std::string out = "'";
    for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}
}  // namespace
int report_error(const std::string& message) {
    std::cerr << "tdbn: error: " << message << "\n";
    return 1;
}
const std::string& command_line() { return g_command_line; }
}  // namespace tdbn::cli

int main(int argc, char** argv) {
    for (int i = 0; i < argc; ++i) tdbn::cli::g_command_line += (i ? " " : "") + tdbn::cli::shell_word(i ? argv[i] : "tdbn");
    CLI::App app{"tdbn: Temporal Deep Belief Network gait synthesis"};
    app.require_subcommand(1);
    int exit_code = 0;
    tdbn::cli::register_info(app, exit_code);
    tdbn::cli::register_convert(app, exit_code);
    tdbn::cli::register_train(app, exit_code);
    tdbn::cli::register_generate(app, exit_code);
    tdbn::cli::register_experiment(app, exit_code);
    tdbn::cli::register_analyze(app, exit_code);
    CLI11_PARSE(app, argc, argv);
    return exit_code;
}
