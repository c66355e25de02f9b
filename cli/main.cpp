// tdbn: inspect and convert motion files, train TDBN models, generate motion, run experiments.
#include <iostream>

#include "commands.h"

namespace tdbn::cli {
int report_error(const std::string& message) {
    std::cerr << "tdbn: error: " << message << "\n";
    return 1;
}
}  // namespace tdbn::cli

int main(int argc, char** argv) {
    CLI::App app{"tdbn: Temporal Deep Belief Network gait synthesis"};
    app.require_subcommand(1);
    int exit_code = 0;
    tdbn::cli::register_info(app, exit_code);
    tdbn::cli::register_convert(app, exit_code);
    tdbn::cli::register_train(app, exit_code);
    tdbn::cli::register_generate(app, exit_code);
    tdbn::cli::register_experiment(app, exit_code);
    CLI11_PARSE(app, argc, argv);
    return exit_code;
}
