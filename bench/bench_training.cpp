// Benchmark: training stage by stage, each variant, on the reference split and on a small data set
// (two walks and one run of subject 35, where heap churn used to show), with per stage the wall
// time, CPU time (all threads), time per epoch, minor page faults (all of them, and those after the
// stage's first epoch) and the allocator's heap (mallinfo2: bytes obtained from the system at the
// stage's start, end and the most seen at an epoch's end). Each run is a child process with a fresh
// heap, as a `tdbn train` is. Prints JSON.
//   ./build/bench/bench_training [CMU_DIR] [THREADS] [VARIANT]   (VARIANT: original, r, s, rs;
//   default all four)
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "gait/gait_training.h"
#include "models/sesm.h"

using namespace tdbn;
using Clock = std::chrono::steady_clock;

namespace {

double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;
}

long minor_faults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

// User and system CPU seconds of the process so far (all threads).
double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
    };
    return seconds(u.ru_utime) + seconds(u.ru_stime);
}

// Bytes the allocator holds from the system (sbrk arenas and mmapped blocks).
double heap_mb() {
    const struct mallinfo2 m = mallinfo2();
    return static_cast<double>(m.arena + m.hblkhd) / (1024.0 * 1024.0);
}

// One moment of a run: time, CPU time, page faults, heap.
struct Probe {
    Clock::time_point when{};
    double cpu = 0;
    long faults = 0;
    double heap = 0;
    static Probe now() { return {Clock::now(), cpu_seconds(), minor_faults(), heap_mb()}; }
};

struct Stage {
    int epochs = 0;
    Probe begin, first_epoch_done, end;
    double heap_peak = 0;
    void note_heap() { heap_peak = std::max(heap_peak, heap_mb()); }
};

void print_stage(const char* name, const Stage& s, bool last) {
    const double seconds = std::chrono::duration<double>(s.end.when - s.begin.when).count();
    std::printf(
        "          \"%s\": {\"seconds\": %.3f, \"cpu_seconds\": %.3f, \"epochs\": %d, "
        "\"seconds_per_epoch\": %.5f, \"page_faults\": %ld, "
        "\"page_faults_after_first_epoch\": %ld, \"heap_start_mb\": %.2f, \"heap_end_mb\": %.2f, "
        "\"heap_peak_mb\": %.2f}%s\n",
        name, seconds, s.end.cpu - s.begin.cpu, s.epochs, seconds / std::max(s.epochs, 1),
        s.end.faults - s.begin.faults, s.end.faults - s.first_epoch_done.faults, s.begin.heap,
        s.end.heap, s.heap_peak, last ? "" : ",");
}

// Loads `cfg`'s data from `dir` and trains `variant` on it, printing one JSON object; returns
// layer 2's seconds per epoch, or a negative number on failure.
double train_once(const std::string& dir, const GaitConfig& cfg, Variant variant, int threads) {
    auto set = training_set_load(dir, cfg);
    if (!set) {
        std::fprintf(stderr, "bench_training: %s\n", set.error().message.c_str());
        return -1;
    }
    const int parts = static_cast<int>(cfg.parts.size());
    Stage l1, l2;
    l1.epochs = cfg.model.layer1.epochs;
    l2.epochs = cfg.model.layer2.epochs;
    int parts_past_first_epoch = 0;
    // Called serialised by tdbn_train; the probes allocate nothing.
    auto progress = [&](int layer, int unit, const EpochStats& st) {
        if (layer == 2 && unit < 0) {
            l1.end = l2.begin = Probe::now();
            l2.heap_peak = l2.begin.heap;
            return;
        }
        Stage& s = layer == 1 ? l1 : l2;
        s.note_heap();
        if (layer == 1 && st.epoch == 0 && ++parts_past_first_epoch == parts)
            l1.first_epoch_done = Probe::now();
        if (layer == 2 && st.epoch == 0) l2.first_epoch_done = Probe::now();
        if (layer == 2 && st.epoch == l2.epochs - 1) l2.end = Probe::now();
    };
    TrainingCurves curves;
    const double rss_loaded = peak_rss_mb();
    l1.begin = Probe::now();
    l1.heap_peak = l1.begin.heap;
    auto m = gait_train(set.value(), cfg, variant, 1, threads, progress, &curves);
    if (!m) {
        std::fprintf(stderr, "bench_training: %s\n", m.error().message.c_str());
        return -1;
    }
    std::printf(
        "        {\"variant\": \"%s\", \"layer1_seconds\": %.3f, \"layer2_seconds\": %.3f, "
        "\"total_seconds\": %.3f, "
        "\"total_cpu_seconds\": %.3f, \"peak_rss_mb_after_loading\": %.1f, \"peak_rss_mb\": "
        "%.1f,\n         \"stages\": {\n",
        variant_name(variant), curves.layer1_seconds, curves.layer2_seconds,
        curves.layer1_seconds + curves.layer2_seconds, l2.end.cpu - l1.begin.cpu, rss_loaded,
        peak_rss_mb());
    print_stage("layer1", l1, false);
    print_stage("layer2", l2, true);
    std::printf("        }}");
    return curves.layer2_seconds / std::max(l2.epochs, 1);
}

// Runs train_once in a child process, so each run starts with a fresh heap and its own peak RSS
// (as a `tdbn train` does); returns its figure, or a negative number on failure.
double train_in_child(const std::string& dir, const GaitConfig& cfg, Variant variant, int threads) {
    int fds[2];
    if (pipe(fds) != 0) return -1;
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        close(fds[0]);
        const double figure = train_once(dir, cfg, variant, threads);
        std::fflush(stdout);
        const bool sent =
            write(fds[1], &figure, sizeof figure) == static_cast<ssize_t>(sizeof figure);
        _exit(sent && figure >= 0 ? 0 : 1);
    }
    close(fds[1]);
    double figure = -1;
    if (read(fds[0], &figure, sizeof figure) != static_cast<ssize_t>(sizeof figure)) figure = -1;
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? figure : -1;
}

// Each of `variants` on one data set, as one JSON object; returns layer 2's seconds per epoch of
// the first, or a negative number on failure.
double run_data_set(const char* name, const std::string& dir, const GaitConfig& cfg,
                    const std::vector<Variant>& variants, int threads, bool last) {
    std::printf("    {\"data_set\": \"%s\", \"clips\": [", name);
    bool first = true;
    for (const GaitClips& g : cfg.data.gaits)
        for (const std::string& f : g.clips) {
            std::printf("%s\"%s\"", first ? "" : ", ", f.c_str());
            first = false;
        }
    std::printf("],\n      \"variants\": [\n");
    double first_layer2_per_epoch = -1;
    for (std::size_t i = 0; i < variants.size(); ++i) {
        const double per_epoch = train_in_child(dir, cfg, variants[i], threads);
        if (per_epoch < 0) return -1;
        if (i == 0) first_layer2_per_epoch = per_epoch;
        std::printf("%s\n", i + 1 < variants.size() ? "," : "");
    }
    std::printf("      ]}%s\n", last ? "" : ",");
    return first_layer2_per_epoch;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string dir =
        (argc > 1 ? std::string(argv[1]) : std::string(TDBN_CMU_DIR_DEFAULT)) + "/35";
    const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
    if (threads < 1 || threads > 64) {
        std::fprintf(stderr, "bench_training: THREADS must be 1..64, not '%s'\n", argv[2]);
        return 1;
    }
    std::vector<Variant> variants = {Variant::kOriginal, Variant::kR, Variant::kS, Variant::kRS};
    if (argc > 3) {
        Variant v;
        if (!variant_parse(argv[3], v)) {
            std::fprintf(stderr, "bench_training: VARIANT must be original, r, s or rs, not '%s'\n",
                         argv[3]);
            return 1;
        }
        variants = {v};
    }
    if (!std::filesystem::exists(dir + "/35.asf")) {
        std::fprintf(stderr, "bench_training: no CMU data at %s\n", dir.c_str());
        return 1;
    }
    const GaitConfig reference;  // the reference configuration (equal to configs/paper.json)
    GaitConfig small = reference;
    small.data.gaits = {{"walk", {"35_01.amc", "35_02.amc"}, {}}, {"run", {"35_17.amc"}, {}}};
    std::printf("{\n  \"benchmark\": \"training\",\n  \"threads\": %d,\n  \"data_sets\": [\n",
                threads);
    const double per_epoch_reference =
        run_data_set("reference", dir, reference, variants, threads, false);
    const double per_epoch_small =
        per_epoch_reference < 0 ? -1 : run_data_set("small", dir, small, variants, threads, true);
    if (per_epoch_reference <= 0 || per_epoch_small < 0) return 1;
    std::printf("  ],\n  \"layer2_seconds_per_epoch_small_over_reference\": %.3f\n}\n",
                per_epoch_small / per_epoch_reference);
    return 0;
}
