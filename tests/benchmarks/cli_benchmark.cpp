// `skinscreen preview` of a 48 MP design (8000 × 6000, the sample-like fish, 8-bit PNG) against
// `oiiotool in.png -o out.png` on the same file in the same run (issue 29's target: within 1.5×
// its time and at most 1.2 GB resident). Each command runs as a child process; its wall time and
// peak resident memory (ru_maxrss) are the counters.
// Run: build/default/tests/skinscreen_benchmarks --benchmark_filter=Cli
#include <skinscreen/io/image.h>

#include <benchmark/benchmark.h>

#include <fishdesign.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace skinscreen;

namespace {

struct ChildRun {
    bool ok = false;
    double seconds = 0;
    double maxRssMb = 0;
};

ChildRun runChild(const std::vector<std::string>& argv) {
    ChildRun r;
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        dup2(null, 1);
        dup2(null, 2);
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execvp(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    struct rusage usage {};
    wait4(pid, &status, 0, &usage);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    r.maxRssMb = usage.ru_maxrss / 1024.0;
    return r;
}

const std::string& design48MP() {
    static const std::string path = [] {
        const auto dir = std::filesystem::temp_directory_path() / ("skinscreen-bench-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        const std::string p = (dir / "fish-48mp.png").string();
        const auto fish = skinscreen::testing::fishDesign(8000, 6000, 1);
        if (!saveImage(p, *fish, 8)) return std::string();
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("skinscreen-bench-" + std::to_string(::getpid())), ignored);
        });
        return p;
    }();
    return path;
}

void BM_CliPreview48MPAgainstOiiotool(benchmark::State& state) {
    const std::string& in = design48MP();
    if (in.empty()) {
        state.SkipWithError("the 48 MP design could not be written");
        return;
    }
    const std::string dir = std::filesystem::path(in).parent_path().string();
    ChildRun cli, oiio;
    for (auto _ : state) {
        oiio = runChild({"oiiotool", in, "-o", dir + "/copy.png"});
        cli = runChild({SKINSCREEN_CLI, "preview", in, "--substrate", "monk-05", "-o", dir + "/preview.png"});
        if (!oiio.ok || !cli.ok) {
            state.SkipWithError(!oiio.ok ? "oiiotool failed (package openimageio-tools)" : "skinscreen preview failed");
            return;
        }
        state.SetIterationTime(cli.seconds);
    }
    state.counters["cli_s"] = cli.seconds;
    state.counters["oiiotool_s"] = oiio.seconds;
    state.counters["time_ratio"] = cli.seconds / oiio.seconds;
    state.counters["cli_rss_mb"] = cli.maxRssMb;
    state.counters["oiiotool_rss_mb"] = oiio.maxRssMb;
}

} // namespace

BENCHMARK(BM_CliPreview48MPAgainstOiiotool)->Unit(benchmark::kMillisecond)->Iterations(2)->UseManualTime();
