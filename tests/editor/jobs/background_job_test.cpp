#include "jobs/background_job.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace articula::editor {
namespace {

using namespace std::chrono_literals;

void waitFinished(const auto& job) {
    for (int i = 0; i < 5000 && !job.finished(); ++i) std::this_thread::sleep_for(1ms);
    ASSERT_TRUE(job.finished());
}

struct Numbers {
    int count = 0;
};

std::string countUp(const Numbers& input, JobControl& control) {
    control.setStep("counting");
    for (int k = 1; k <= input.count; ++k)
        control.setProgress(std::size_t(k), std::size_t(input.count));
    return "counted " + std::to_string(input.count);
}

TEST(BackgroundJob, HandsTheResultAndTheProgressBack) {
    BackgroundJob<Numbers, std::string> job(Numbers{4}, &countUp);
    waitFinished(job);
    EXPECT_FALSE(job.cancelled());
    EXPECT_EQ(job.error(), "");
    EXPECT_EQ(job.result(), "counted 4");
    EXPECT_EQ(job.progress(), 1.0);
    EXPECT_EQ(job.progressDetail().done(), 4u);
    EXPECT_EQ(job.progressDetail().total(), 4u);
    EXPECT_EQ(job.step(), "counting");
    EXPECT_EQ(job.input().count, 4);
}

std::string fail(const Numbers&, JobControl&) {
    throw std::runtime_error("disk full at byte 12");
}

TEST(BackgroundJob, AnExceptionIsTheError) {
    BackgroundJob<Numbers, std::string> job(Numbers{}, &fail);
    waitFinished(job);
    EXPECT_FALSE(job.cancelled());
    EXPECT_EQ(job.error(), "disk full at byte 12");
    EXPECT_EQ(job.result(), "");
}

std::string untilCancelled(const Numbers&, JobControl& control) {
    while (true) {
        control.throwIfCancelled();
        std::this_thread::sleep_for(1ms);
    }
}

TEST(BackgroundJob, CancelStopsTheWorkWithoutAnError) {
    BackgroundJob<Numbers, std::string> job(Numbers{}, &untilCancelled);
    std::this_thread::sleep_for(5ms);
    EXPECT_FALSE(job.finished());
    job.cancel();
    waitFinished(job);
    EXPECT_TRUE(job.cancelled());
    EXPECT_EQ(job.error(), "");  // the work's stop is not reported as a failure
}

// An input that notices being destroyed while the work still runs on it.
struct Probe {
    std::atomic<bool> running{false}, destroyedWhileRunning{false};
};
struct ProbedInput {
    Probe* probe = nullptr;
    explicit ProbedInput(Probe* p) : probe(p) {}
    ProbedInput(ProbedInput&& other) noexcept : probe(std::exchange(other.probe, nullptr)) {}
    ~ProbedInput() {
        if (probe && probe->running) probe->destroyedWhileRunning = true;
    }
};

int runUntilCancelled(const ProbedInput& input, JobControl& control) {
    input.probe->running = true;
    while (!control.cancelRequested()) std::this_thread::sleep_for(1ms);
    std::this_thread::sleep_for(20ms);  // still reading the input after Cancel
    input.probe->running = false;
    return 0;
}

TEST(BackgroundJob, DestroyingARunningJobJoinsBeforeItsInputGoes) {
    Probe probe;
    {
        BackgroundJob<ProbedInput, int> job(ProbedInput(&probe), &runUntilCancelled);
        for (int i = 0; i < 5000 && !probe.running; ++i) std::this_thread::sleep_for(1ms);
        ASSERT_TRUE(probe.running);
    }  // no cancel(): the destructor asks for it and waits
    EXPECT_FALSE(probe.running);
    EXPECT_FALSE(probe.destroyedWhileRunning);
}

}  // namespace
}  // namespace articula::editor
