// Benchmark: training stage by stage, each variant, on the reference split and on a small data set
// (two walks and one run of subject 35, where heap churn used to show), with per stage the wall
// time, CPU time (all threads), time per epoch, minor page faults (all of them, and those after the
// stage's first epoch) and the allocator's heap (mallinfo2: bytes obtained from the system at the
// stage's start, end and the most seen at an epoch's end). Each run is a child process with a fresh
// heap, as a `tdbn train` is. Then, on the original variant of the reference split: the roofline
// (the multiply-adds of the training's products, counted from the layer sizes and the schedule,
// per CPU second of the training, over the rate of the same products measured with Eigen in the
// same process: `roofline_ratio`), two threads over one (`thread_speedup`, medians of 3
// alternating runs), and the scale (`scale`: fractions of each gait's frames in whole clips, named,
// with the training frames, seconds per epoch and peak memory of each). The same three, where the
// Bandai Namco data is found, on its dataset-2 (the object "dataset2"). Every training monitors its
// figures as `tdbn train` does without --log (every tenth epoch and the last). Prints JSON.
//   ./build/bench/bench_training [CMU_DIR] [THREADS] [VARIANT] [BANDAI_DIR]   (VARIANT: original,
//   r, s, rs; default all four; BANDAI_DIR holds dataset-2/)
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "gait/gait_config.h"
#include "gait/gait_training.h"
#include "gait/training_progress.h"
#include "models/sesm.h"
#include "training_products.h"

using namespace tdbn;
using Clock = std::chrono::steady_clock;

// Every training here monitors as `tdbn train` does without --log.
constexpr MonitorEpochs kTrainMonitor{kProgressMonitorEvery};

namespace {

// The 1, 5 and 15 minute load averages (/proc/loadavg) while this ran.
std::string load_average() {
    double l[3] = {-1, -1, -1};
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf %lf %lf", &l[0], &l[1], &l[2]) != 3) l[0] = -1;
        std::fclose(f);
    }
    char text[64];
    std::snprintf(text, sizeof text, "%.2f %.2f %.2f", l[0], l[1], l[2]);
    return text;
}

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
    const int parts = static_cast<int>(set.value().parts.size());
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
    auto m = gait_train(set.value(), cfg, variant, 1, threads, progress, &curves, kTrainMonitor);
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

// Runs `job` in a child process, so each run starts with a fresh heap and its own peak RSS (as a
// `tdbn train` does); returns its result (plain data, sent through a pipe), none on failure.
template <class T>
std::optional<T> result_in_child(const std::function<std::optional<T>()>& job) {
    static_assert(std::is_trivially_copyable_v<T>);
    int fds[2];
    if (pipe(fds) != 0) return std::nullopt;
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid < 0) return std::nullopt;
    if (pid == 0) {
        close(fds[0]);
        const std::optional<T> made = job();
        std::fflush(stdout);
        const bool sent =
            made && write(fds[1], &*made, sizeof(T)) == static_cast<ssize_t>(sizeof(T));
        _exit(sent ? 0 : 1);
    }
    close(fds[1]);
    T result;
    const bool received = read(fds[0], &result, sizeof(T)) == static_cast<ssize_t>(sizeof(T));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!received || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
    return result;
}

// The figure of `job` (negative on failure), run in a child process.
double in_child(const std::function<double()>& job) {
    return result_in_child<double>([&]() -> std::optional<double> {
               const double figure = job();
               if (figure < 0) return std::nullopt;
               return figure;
           })
        .value_or(-1);
}

double train_in_child(const std::string& dir, const GaitConfig& cfg, Variant variant, int threads) {
    return in_child([&] { return train_once(dir, cfg, variant, threads); });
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

// Training frames of each clip of `set` (the feature columns the layers train on).
std::vector<int> clip_frames(const TrainingSet& set, const GaitModel& m) {
    std::vector<int> frames;
    for (const Motion& motion : set.clips.motions)
        frames.push_back(static_cast<int>(features_from_motion(m.layout, motion).cols()));
    return frames;
}

// CPU seconds of Eigen performing `mix`'s products one by one on this thread.
double gemm_seconds(const bench::ProductMix& mix) {
    double seconds = 0;
    for (const bench::Product& p : mix.products())
        seconds += p.count * bench::product_seconds(p, 0.02);
    return seconds;
}

// Trains the original variant of `cfg` on `threads` threads and measures, on this thread, the
// rate of the products it performs; prints one JSON object and returns the roofline ratio.
double roofline_once(const std::string& dir, const GaitConfig& cfg, int threads,
                     const char* data_set) {
    auto set = training_set_load(dir, cfg);
    if (!set) return -1;
    double cpu_layer2 = 0;
    const double cpu0 = cpu_seconds();
    const auto wall0 = Clock::now();
    auto m = gait_train(
        set.value(), cfg, Variant::kOriginal, 1, threads,
        [&](int layer, int unit, const EpochStats&) {
            if (layer == 2 && unit < 0) cpu_layer2 = cpu_seconds();
        },
        nullptr, kTrainMonitor);
    const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
    const double cpu = cpu_seconds() - cpu0, cpu1 = cpu_layer2 - cpu0, cpu2 = cpu - cpu1;
    if (!m) return -1;
    const Tdbn& net = m.value().network;
    const std::vector<int> frames = clip_frames(set.value(), m.value());
    const bench::TrainingProducts products = bench::training_products(
        net, cfg.model, frames, bench::row_ranges(net.top.visible_count(), threads), kTrainMonitor);
    const double gemm1 = gemm_seconds(products.layer1), gemm2 = gemm_seconds(products.layer2);
    const double macs1 = products.layer1.multiply_adds(), macs2 = products.layer2.multiply_adds();
    const double macs = macs1 + macs2;
    const double train_gflops = 2e-9 * macs / cpu, gemm_gflops = 2e-9 * macs / (gemm1 + gemm2);
    int total_frames = 0;
    for (int f : frames) total_frames += f;
    std::string parts;
    for (int n : net.part_sizes) parts += (parts.empty() ? "" : ", ") + std::to_string(n);
    std::printf(
        "  \"roofline\": {\"data_set\": \"%s\", \"variant\": \"original\", \"threads\": %d, "
        "\"frames\": %d, \"part_sizes\": [%s], \"hidden_per_part\": %d, \"temporal_inputs\": %d,\n"
        "    \"multiply_adds\": %.6g, \"product_shapes\": %zu, \"train_cpu_seconds\": %.3f, "
        "\"train_wall_seconds\": %.3f, \"gemm_cpu_seconds\": %.3f,\n"
        "    \"layer1\": {\"multiply_adds\": %.6g, \"train_cpu_seconds\": %.3f, "
        "\"gemm_cpu_seconds\": "
        "%.3f, \"ratio\": %.4f},\n"
        "    \"layer2\": {\"multiply_adds\": %.6g, \"train_cpu_seconds\": %.3f, "
        "\"gemm_cpu_seconds\": "
        "%.3f, \"ratio\": %.4f},\n"
        "    \"note\": \"rates per CPU second: the training's multiply-adds (counted from the "
        "layer "
        "sizes and the schedule, monitoring every tenth epoch and the last as tdbn train does) "
        "over "
        "its CPU time (all threads); the same products timed one by one with Eigen on one thread; "
        "ratio = gemm seconds over training seconds\"},\n"
        "  \"train_gflops\": %.3f,\n  \"gemm_gflops\": %.3f,\n  \"roofline_ratio\": %.4f,\n",
        data_set, threads, total_frames, parts.c_str(), net.rbms.front().hidden_count(),
        net.top.conditioning_count(), macs,
        products.layer1.products().size() + products.layer2.products().size(), cpu, wall,
        gemm1 + gemm2, macs1, cpu1, gemm1, gemm1 / cpu1, macs2, cpu2, gemm2, gemm2 / cpu2,
        train_gflops, gemm_gflops, train_gflops / gemm_gflops);
    return train_gflops / gemm_gflops;
}

// Wall seconds of one training of the original variant (nothing printed), or negative.
double train_seconds(const std::string& dir, const GaitConfig& cfg, int threads) {
    auto set = training_set_load(dir, cfg);
    if (!set) return -1;
    const auto t0 = Clock::now();
    auto m = gait_train(set.value(), cfg, Variant::kOriginal, 1, threads, nullptr, nullptr,
                        kTrainMonitor);
    return m ? std::chrono::duration<double>(Clock::now() - t0).count() : -1;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// One thread and two, alternating, `rounds` each, each run in its own process; prints the
// medians and returns their ratio.
double thread_speedup(const std::string& dir, const GaitConfig& cfg, int rounds,
                      const char* data_set) {
    std::vector<double> one, two;
    for (int r = 0; r < rounds; ++r) {
        one.push_back(in_child([&] { return train_seconds(dir, cfg, 1); }));
        two.push_back(in_child([&] { return train_seconds(dir, cfg, 2); }));
        if (one.back() < 0 || two.back() < 0) return -1;
    }
    const double ratio = median(one) / median(two);
    std::printf(
        "  \"threads_compared\": {\"data_set\": \"%s\", \"variant\": \"original\", "
        "\"rounds\": %d, \"one_thread_median_seconds\": %.3f, \"two_threads_median_seconds\": "
        "%.3f},\n  \"thread_speedup\": %.3f,\n",
        data_set, rounds, median(one), median(two), ratio);
    return ratio;
}

// How many of `epochs` epochs are monitored as `tdbn train` monitors them.
int monitored_count(int epochs) {
    int n = 0;
    for (int e = 0; e < epochs; ++e) n += kTrainMonitor.at(e, epochs) ? 1 : 0;
    return n;
}

// `x` with three decimals, or null when it is not a finite number (JSON has no NaN).
std::string json_number(double x) {
    if (!std::isfinite(x)) return "null";
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", x);
    return text;
}

// Figures of one entry of the scale array.
struct ScalePoint {
    double cpu_per_frame;  // layer 1's CPU seconds per epoch per training frame
    double frames, seconds_per_epoch, peak_mb;
};

// The training of `cfg` (original variant, `threads`) as one entry of the scale array; returns
// its figures, none on failure.
std::optional<ScalePoint> scale_once(const std::string& dir, const GaitConfig& cfg, int threads,
                                     double fraction, bool last) {
    auto set = training_set_load(dir, cfg);
    if (!set) return std::nullopt;
    TrainingCurves curves;
    const double cpu0 = cpu_seconds();
    double cpu1 = 0;
    auto m = gait_train(
        set.value(), cfg, Variant::kOriginal, 1, threads,
        [&](int layer, int unit, const EpochStats&) {
            if (layer == 2 && unit < 0) cpu1 = cpu_seconds();
        },
        &curves, kTrainMonitor);
    const double cpu2 = cpu_seconds();
    if (!m) return std::nullopt;
    int frames = 0;
    for (int f : clip_frames(set.value(), m.value())) frames += f;
    const int e1 = cfg.model.layer1.epochs, e2 = cfg.model.layer2.epochs;
    std::printf("    {\"fraction\": %.2f, \"clips\": [", fraction);
    for (std::size_t i = 0; i < set.value().clips.files.size(); ++i)
        std::printf("%s\"%s\"", i ? ", " : "", set.value().clips.files[i].c_str());
    std::printf(
        "], \"frames\": %d, \"seconds_per_epoch\": %.5f, \"cpu_seconds_per_epoch\": %.5f, "
        "\"layer2_seconds_per_epoch\": %.5f, \"layer2_cpu_seconds_per_epoch\": %.5f, "
        "\"peak_mb\": %.1f}%s\n",
        frames, curves.layer1_seconds / e1, (cpu1 - cpu0) / e1, curves.layer2_seconds / e2,
        (cpu2 - cpu1) / e2, peak_rss_mb(), last ? "" : ",");
    return ScalePoint{(cpu1 - cpu0) / e1 / frames, static_cast<double>(frames),
                      curves.layer1_seconds / e1, peak_rss_mb()};
}

// `cfg` with each gait's clips cut to its first clips that hold nearest `fraction` of its frames
// (at least one clip), named one by one (globs expanded, held-out clips already left out).
GaitConfig clip_subset(const GaitConfig& cfg, const TrainingSet& set, double fraction) {
    GaitConfig c = cfg;
    for (std::size_t g = 0; g < c.data.gaits.size(); ++g) {
        std::vector<std::size_t> of_gait;
        double total = 0;
        for (std::size_t i = 0; i < set.clips.files.size(); ++i)
            if (set.clips.gait[i] == static_cast<int>(g)) {
                of_gait.push_back(i);
                total += set.clips.motions[i].frame_count();
            }
        const double target = fraction * total;
        std::vector<std::string> files;
        double kept = 0;
        for (std::size_t i : of_gait) {
            const double with = kept + set.clips.motions[i].frame_count();
            if (!files.empty() && std::abs(with - target) >= std::abs(kept - target)) break;
            files.push_back(set.clips.files[i]);
            kept = with;
        }
        c.data.gaits[g].clips = files;
    }
    return c;
}

// Layer 1's time per epoch over growing `fractions` of each gait's frames of `cfg` (whole clips);
// prints the array (`data`: what the clips are), the ratio of the per-frame CPU costs of the
// largest and the smallest, the largest's time per epoch over the smallest's scaled by the frames,
// and the largest's peak memory over the line through the two smallest (each 1: linear).
bool scale(const std::string& dir, const GaitConfig& cfg, int threads,
           const std::vector<double>& fractions, const char* data) {
    std::vector<GaitConfig> subsets;
    {
        auto set = training_set_load(dir, cfg);
        if (!set) {
            std::fprintf(stderr, "bench_training: %s\n", set.error().message.c_str());
            return false;
        }
        for (double f : fractions) subsets.push_back(clip_subset(cfg, set.value(), f));
    }
    // The children start from this process's memory: without the clips (loaded again in each).
    malloc_trim(0);
    std::printf("  \"scale_data\": \"%s, original variant\",\n  \"scale\": [\n", data);
    std::vector<ScalePoint> points;
    for (std::size_t i = 0; i < fractions.size(); ++i) {
        const GaitConfig& c = subsets[i];
        const auto point = result_in_child<ScalePoint>(
            [&] { return scale_once(dir, c, threads, fractions[i], i + 1 == fractions.size()); });
        if (!point) return false;
        points.push_back(*point);
    }
    const ScalePoint &small = points.front(), &next = points[points.size() / 2],
                     &large = points.back();
    // The checks need three sizes (the line through the two smaller ones, then the largest).
    const bool three =
        points.size() >= 3 && small.frames < next.frames && next.frames < large.frames;
    const double slope = three ? (next.peak_mb - small.peak_mb) / (next.frames - small.frames) : 0;
    std::printf("  ],\n  \"scale_cpu_per_frame_largest_over_smallest\": %s,\n",
                json_number(large.cpu_per_frame / small.cpu_per_frame).c_str());
    std::printf(
        "  \"scale_seconds_per_epoch_over_linear\": %s,\n  \"scale_peak_mb_over_linear\": %s,\n",
        json_number(three ? large.seconds_per_epoch /
                                (small.seconds_per_epoch * large.frames / small.frames)
                          : NAN)
            .c_str(),
        json_number(three ? large.peak_mb / (small.peak_mb + slope * (large.frames - small.frames))
                          : NAN)
            .c_str());
    return true;
}

// The Bandai Namco dataset-2 (configs/bandai-dataset2.json: walk, run and the turns left and
// right, every style) as the object "dataset2": the roofline, two threads over one and 10, 30
// and 100 % of its frames, on a shortened schedule with every frame an epoch. Training epochs do
// the same work, but the monitored share of the epochs is larger than in the paper's schedule
// (printed as "monitored_epochs"): the per-epoch figures include more monitoring than a
// `tdbn train` of 200 and 40 epochs (21 and 5 monitored), the same at every fraction.
bool dataset2(const std::string& dir, int threads) {
    auto cfg = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/bandai-dataset2.json");
    if (!cfg) {
        std::fprintf(stderr, "bench_training: %s\n", cfg.error().message.c_str());
        return false;
    }
    GaitConfig c = cfg.value();
    c.model.layer1.epochs = 20;
    c.model.layer2.epochs = 4;
    // Every frame an epoch, as the paper's schedule: the cost of the code in the data's size (the
    // configuration's 2,884 windows an epoch would hold layer 2's training windows constant).
    c.model.layer2.samples_per_epoch = 0;
    std::printf(
        "  \"dataset2\": {\n  \"data_dir\": \"%s\",\n  \"epochs\": [%d, %d],\n"
        "  \"layer2_samples_per_epoch\": \"every frame\",\n  \"monitored_epochs\": [%d, %d],\n",
        dir.c_str(), c.model.layer1.epochs, c.model.layer2.epochs,
        monitored_count(c.model.layer1.epochs), monitored_count(c.model.layer2.epochs));
    if (in_child([&] { return roofline_once(dir, c, threads, "dataset-2"); }) < 0) return false;
    if (thread_speedup(dir, c, 3, "dataset-2") < 0) return false;
    if (!scale(dir, c, threads, {0.1, 0.3, 1.0},
               "fractions of each gait's frames (whole clips) of the Bandai Namco dataset-2 "
               "(configs/bandai-dataset2.json)"))
        return false;
    std::printf("  \"complete\": true\n  },\n");
    return true;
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
    std::printf("  ],\n  \"layer2_seconds_per_epoch_small_over_reference\": %.3f,\n",
                per_epoch_small / per_epoch_reference);
    if (in_child([&] { return roofline_once(dir, reference, threads, "reference"); }) < 0) return 1;
    if (thread_speedup(dir, reference, 3, "reference") < 0) return 1;
    if (!scale(
            dir, reference, threads, {0.2, 0.6, 1.0},
            "fractions of each gait's frames of the reference split (whole clips; CMU subject 35)"))
        return 1;
    const std::string bandai =
        (argc > 4 ? std::string(argv[4]) : std::string(TDBN_BANDAI_DIR_DEFAULT)) + "/dataset-2";
    if (std::filesystem::exists(bandai) && !dataset2(bandai, threads)) return 1;
    std::printf("  \"load_average\": \"%s\"\n}\n", load_average().c_str());
    return 0;
}
