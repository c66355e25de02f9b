// Benchmark: parsing all of CMU subject 35 (ASF + AMC) and forward kinematics over all its frames,
// on one core. Prints JSON: MB/s parsed and joint-frames/s of FK.
//   ./build/bench/bench_mocap [CMU_DIR]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/text_scanner.h"
#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"
#include "mocap/forward_kinematics.h"

using namespace tdbn;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
    const std::string dir =
        (argc > 1 ? std::string(argv[1]) : std::string(TDBN_CMU_DIR_DEFAULT)) + "/35";
    if (!std::filesystem::exists(dir + "/35.asf")) {
        std::fprintf(stderr, "bench_mocap: no CMU data at %s\n", dir.c_str());
        return 1;
    }
    const std::string asf_text = file_read_all(dir + "/35.asf").value();
    std::vector<std::pair<std::string, std::string>> amcs;
    std::size_t bytes = asf_text.size();
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".amc") {
            amcs.emplace_back(e.path().string(), file_read_all(e.path().string()).value());
            bytes += amcs.back().second.size();
        }
    // Parsing from memory (the read itself is the OS's business), repeated for a stable figure.
    const int reps = 5;
    std::vector<Motion> motions;
    Skeleton skel;
    const auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r) {
        skel = asf_parse(asf_text, "35.asf").value();
        motions.clear();
        for (const auto& [path, text] : amcs)
            motions.push_back(amc_parse(text, skel, path).value());
    }
    const double parse_s = std::chrono::duration<double>(Clock::now() - t0).count() / reps;
    // FK over every frame.
    long frames = 0;
    for (const auto& m : motions) frames += m.frame_count();
    std::vector<Vec3> pos(skel.joint_count());
    std::vector<Mat3> rot(skel.joint_count());
    double checksum = 0.0;
    const int fk_reps = 20;
    const auto t1 = Clock::now();
    for (int r = 0; r < fk_reps; ++r)
        for (const auto& m : motions)
            for (int f = 0; f < m.frame_count(); ++f) {
                fk_pose(skel, std::span<const double>(m.values.col(f).data(), m.channel_count()),
                        pos, rot);
                checksum += pos.back().x();
            }
    const double fk_s = std::chrono::duration<double>(Clock::now() - t1).count() / fk_reps;
    const double joint_frames = static_cast<double>(frames) * skel.joint_count();
    std::printf(
        "{\n  \"benchmark\": \"mocap\",\n  \"files\": %zu,\n  \"bytes\": %zu,\n  \"frames\": %ld,\n"
        "  \"joints\": %d,\n  \"parse_seconds\": %.6f,\n  \"parse_MB_per_s\": %.1f,\n"
        "  \"fk_seconds\": %.6f,\n  \"fk_joint_frames_per_s\": %.0f,\n  \"checksum\": %.6f,\n"
        "  \"threads\": 1\n}\n",
        amcs.size() + 1, bytes, frames, skel.joint_count(), parse_s, bytes / parse_s / 1e6, fk_s,
        joint_frames / fk_s, checksum);
    return 0;
}
