// tdbn: inspect and convert motion files, train TDBN models, generate motion, run experiments.
#include <iostream>
#include <new>

#include "commands.h"

namespace tdbn::cli {
namespace {
std::string g_command_line;

// A word as a shell reads it back: quoted when it holds anything but plain characters.
std::string shell_word(const std::string& w) {
    if (!w.empty() &&
        w.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%") ==
            std::string::npos)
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
    for (int i = 0; i < argc; ++i)
        tdbn::cli::g_command_line += (i ? " " : "") + tdbn::cli::shell_word(i ? argv[i] : "tdbn");
    CLI::App app{"tdbn: Temporal Deep Belief Network gait synthesis"};
    app.require_subcommand(1);
    int exit_code = 0;
    tdbn::cli::register_info(app, exit_code);
    tdbn::cli::register_convert(app, exit_code);
    tdbn::cli::register_train(app, exit_code);
    tdbn::cli::register_generate(app, exit_code);
    tdbn::cli::register_experiment(app, exit_code);
    tdbn::cli::register_analyze(app, exit_code);
    // The subcommands run inside parse(): whatever escapes them, out of memory included, is a
    // message and exit status 1, never an abort.
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        tdbn::cli::report_error(std::string(e.what()) + " (see tdbn --help)");
        return 1;
    } catch (const std::bad_alloc&) {
        return tdbn::cli::report_error(
            "out of memory (the input or an option asks for more than this machine has)");
    } catch (const std::exception& e) {
        return tdbn::cli::report_error(e.what());
    }
    return exit_code;
}
