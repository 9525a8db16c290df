// articula-bench's main: runs every registered benchmark with the reporter Google
// Benchmark would pick (--benchmark_format), then prints how much faster articula's
// tessellator is than each comparison path on the same workload in this run.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

// Forwards to the real display reporter and keeps each benchmark's CPU ns/sample (the
// median when repeated, else the single run; CPU time, as items_per_second, because the
// machine is shared and wall time includes other processes' time slices).
class RatioReporter : public benchmark::BenchmarkReporter {
  public:
    explicit RatioReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner)
        : inner_(std::move(inner)) {}

    bool ReportContext(const Context& context) override { return inner_->ReportContext(context); }

    void ReportRuns(const std::vector<Run>& runs) override {
        inner_->ReportRuns(runs);
        for (const Run& run : runs) {
            const auto counter = run.counters.find("time_per_sample");
            if (run.error_occurred || counter == run.counters.end()) continue;
            const std::string name = run.run_name.function_name;
            if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median")
                median_[name] = 1e9 * counter->second.value;
            else if (run.run_type == Run::RT_Iteration)
                single_[name] = 1e9 * counter->second.value;
        }
    }

    void Finalize() override {
        inner_->Finalize();
        std::FILE* to = toStdout_ ? stdout : stderr;  // keep JSON / CSV output parseable
        std::fflush(stdout);
        for (const char* workload : {"head40x30", "head80x60"}) {
            const double articula = nsPerSample(std::string("BM_Tessellate/") + workload);
            if (articula <= 0) continue;
            double fastest = 0;
            std::string fastestName;
            for (const char* other : {"BM_OCCT_Adaptor/", "BM_OCCT_BSpline/"}) {
                const std::string name = other + std::string(workload);
                const double ns = nsPerSample(name);
                if (ns <= 0) continue;
                std::fprintf(to, "ratio %s: %s %.2f ns/sample vs articula %.3f ns/sample = %.1fx\n",
                             workload, name.c_str(), ns, articula, ns / articula);
                if (fastest == 0 || ns < fastest) fastest = ns, fastestName = name;
            }
            if (fastest > 0)
                std::fprintf(to,
                             "ratio %s: articula is %.1fx faster than OpenCASCADE's fastest "
                             "path (%s)\n",
                             workload, fastest / articula, fastestName.c_str());
        }
        std::fflush(to);
    }

    void setToStdout(bool toStdout) { toStdout_ = toStdout; }

  private:
    double nsPerSample(const std::string& name) const {
        if (auto m = median_.find(name); m != median_.end()) return m->second;
        if (auto s = single_.find(name); s != single_.end()) return s->second;
        return 0;
    }
    std::unique_ptr<benchmark::BenchmarkReporter> inner_;
    std::map<std::string, double> median_, single_;
    bool toStdout_ = true;
};

std::string flagValue(int argc, char** argv, const char* flag) {
    const std::size_t n = std::strlen(flag);
    std::string value;
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], flag, n) == 0 && argv[i][n] == '=') value = argv[i] + n + 1;
    return value;
}

}  // namespace

int main(int argc, char** argv) {
    // Read before Initialize, which consumes the benchmark flags.
    const std::string format = flagValue(argc, argv, "--benchmark_format");
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    std::unique_ptr<benchmark::BenchmarkReporter> inner;
    if (format == "json") {
        inner = std::make_unique<benchmark::JSONReporter>();
    } else if (format.empty() || format == "console") {
        inner = std::make_unique<benchmark::ConsoleReporter>(
            isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_Color
                                  : benchmark::ConsoleReporter::OO_None);
    } else {
        std::fprintf(stderr,
                     "articula-bench: --benchmark_format=%s is not supported "
                     "(console or json)\n",
                     format.c_str());
        return 1;
    }
    RatioReporter reporter(std::move(inner));
    reporter.setToStdout(format != "json");
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
