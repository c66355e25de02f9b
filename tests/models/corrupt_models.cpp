// Writes the corrupted models of model_corruptions.h for the command-line and viewer sweep
// (tests/cli/model_corruption.sh): corrupt_models MODEL OUT_DIR STRIDE FLIPS writes
// OUT_DIR/<name>.tdbn for each, and OUT_DIR/expected.tsv with "name<TAB>stage<TAB>field<TAB>reason"
// lines.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/atomic_file.h"
#include "core/text_scanner.h"
#include "support/model_corruptions.h"

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: corrupt_models MODEL OUT_DIR STRIDE FLIPS\n");
        return 1;
    }
    auto bytes = tdbn::file_read_all(argv[1]);
    if (!bytes) {
        std::fprintf(stderr, "corrupt_models: %s\n", bytes.error().message.c_str());
        return 1;
    }
    const std::string dir = argv[2];
    std::vector<tdbn::test::Corruption> all =
        tdbn::test::model_truncations(bytes.value(), std::stoul(argv[3]));
    for (auto& c : tdbn::test::model_bit_flips(bytes.value(), std::stoi(argv[4]), 20240614))
        all.push_back(std::move(c));
    for (auto& c : tdbn::test::model_edits(bytes.value())) all.push_back(std::move(c));
    std::string manifest;
    for (const auto& c : all) {
        if (auto st = tdbn::file_write_atomic(dir + "/" + c.name + ".tdbn", c.bytes); !st) {
            std::fprintf(stderr, "corrupt_models: %s\n", st.error().message.c_str());
            return 1;
        }
        manifest += c.name + "\t" + c.stage + "\t" + c.field + "\t" + c.reason + "\n";
    }
    if (auto st = tdbn::file_write_atomic(dir + "/expected.tsv", manifest); !st) {
        std::fprintf(stderr, "corrupt_models: %s\n", st.error().message.c_str());
        return 1;
    }
    return 0;
}
