// The writer thread in front of a frame sink: frames arrive in order, at most `capacity` wait,
// the writer's error reaches the renderer, and an unfinished queue never finishes its sink.
#include "articula/render/queued_frame_sink.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace articula::render {
namespace {

// Records the frames (by their first byte); can be held up and made to fail.
class Recorder : public FrameSink {
  public:
    void write(const Image& frame) override {
        while (hold) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        if (frame.rgb[0] == failOn) throw std::runtime_error("disk full");
        seen.push_back(frame.rgb[0]);
    }
    void finish() override { finished = true; }
    std::vector<int> seen;
    std::atomic<bool> hold{false};
    int failOn = -1;
    bool finished = false;
};

Image frame(int k) {
    return Image(4, 2, std::uint8_t(k));
}

TEST(QueuedFrameSink, WritesEveryFrameInOrderThenFinishes) {
    Recorder inner;
    {
        QueuedFrameSink queue(inner, 2);
        for (int k = 0; k < 20; ++k) queue.write(frame(k));
        queue.finish();
    }
    ASSERT_EQ(inner.seen.size(), 20u);
    for (int k = 0; k < 20; ++k) EXPECT_EQ(inner.seen[k], k);
    EXPECT_TRUE(inner.finished);
}

TEST(QueuedFrameSink, AFullQueueMakesTheRendererWait) {
    Recorder inner;
    inner.hold = true;
    QueuedFrameSink queue(inner, 2);
    std::atomic<int> handed{0};
    std::thread renderer([&] {
        for (int k = 0; k < 5; ++k) {
            queue.write(frame(k));
            ++handed;
        }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    // One frame with the (held) writer, two in the queue: the fourth write waits.
    EXPECT_EQ(handed.load(), 3);
    inner.hold = false;
    renderer.join();
    queue.finish();
    EXPECT_EQ(inner.seen.size(), 5u);
    EXPECT_GT(queue.waitSeconds(), 0.05);
}

TEST(QueuedFrameSink, TheWritersErrorReachesTheRenderer) {
    Recorder inner;
    inner.failOn = 3;
    QueuedFrameSink queue(inner, 1);
    EXPECT_THROW(
        {
            for (int k = 0; k < 50; ++k) queue.write(frame(k));
            queue.finish();
        },
        std::runtime_error);
    EXPECT_FALSE(inner.finished);
    EXPECT_EQ(inner.seen.size(), 3u);
}

TEST(QueuedFrameSink, DroppedUnfinishedLeavesTheSinkUnfinished) {
    Recorder inner;
    {
        QueuedFrameSink queue(inner, 4);
        queue.write(frame(0));
    }
    EXPECT_FALSE(inner.finished);
}

}  // namespace
}  // namespace articula::render
