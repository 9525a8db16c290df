#pragma once
// What the video benchmarks share: frames kept in memory, and the clocks (wall, this
// process's CPU, its finished children's: ffmpeg).
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <vector>

#include "articula/render/frame_sink.hpp"

namespace articula::bench {

class MemorySink : public render::FrameSink {
  public:
    void write(const render::Image& frame) override { frames.push_back(frame); }
    void finish() override {}
    std::vector<render::Image> frames;
};

// This process's CPU time, llvmpipe's rasterizer threads included.
inline double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// CPU time of the children that ended (ffmpeg).
inline double childCpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    auto s = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return s(u.ru_utime) + s(u.ru_stime);
}

inline double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace articula::bench
