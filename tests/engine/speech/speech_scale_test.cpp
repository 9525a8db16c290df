// A megabyte of text goes through the pipeline (speak, then the real writeTrack) with memory
// that does not grow with the number of frames (issue 4, "Scale"). Speed is measured in bench/.
#include <gtest/gtest.h>
#include <malloc.h>

#include <streambuf>

#include "articula/head/head_model.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/speech/pipeline.hpp"
#include "articula/speech/track_export.hpp"
#include "articula/speech/track_writer.hpp"
#include "speech_test_library.hpp"

namespace articula {
namespace {

// Counts the bytes written to it and keeps none of them.
class CountingBuffer : public std::streambuf {
  public:
    std::size_t bytes = 0;

  protected:
    int_type overflow(int_type c) override {
        if (c != traits_type::eof()) ++bytes;
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char*, std::streamsize n) override {
        bytes += static_cast<std::size_t>(n);
        return n;
    }
};

std::size_t heapInUse() {
    return mallinfo2().uordblks;
}

// Passes every call on to the real writer and, between frames, records how far the heap
// grew past where it was after the first 1000 frames (the writer's and the sampler's buffers
// have their size by then).
class HeapWatch final : public TrackWriter {
  public:
    explicit HeapWatch(std::unique_ptr<TrackWriter> inner) : inner_(std::move(inner)) {}
    void begin(const TrackHeader& header, std::span<const TimedSound> sounds) override {
        inner_->begin(header, sounds);
    }
    void frame(const TrackFrame& frame) override {
        inner_->frame(frame);
        if (frames == 1000) heapAfterWarmUp_ = heapInUse();
        if (frames > 1000 && frames % 1000 == 0)
            maxGrowth = std::max(maxGrowth, heapInUse() - std::min(heapInUse(), heapAfterWarmUp_));
        ++frames;
    }
    void end() override { inner_->end(); }

    std::size_t frames = 0, maxGrowth = 0;

  private:
    std::unique_ptr<TrackWriter> inner_;
    std::size_t heapAfterWarmUp_ = 0;
};

TEST(SpeechScale, AMegabyteOfTextStreamsInBoundedMemory) {
    PoseLibrary lib = test::speechTestLibrary();
    lib.head = makeDefaultHead();
    const std::string phrase = "Мама мыла раму, ёлку — рыло. ";
    std::string text;
    while (text.size() < (1u << 20)) text += phrase;

    SpeechOptions options;
    options.blend = BlendMode::Dominance;
    const Speech speech = speak(text, lib, options);
    const Timeline& tl = speech.timeline;
    // Per phrase: 19 letters (к has no pose: skipped and reported) and 5 pauses; and the two
    // rest paddings.
    const std::size_t phrases = text.size() / phrase.size();
    ASSERT_EQ(text.size(), phrases * phrase.size());
    EXPECT_EQ(tl.sounds().size(), phrases * 24 + 2);
    EXPECT_EQ(speech.reports.size(), phrases);
    const PoseField field(lib);

    CountingBuffer sink;
    std::ostream out(&sink);
    HeapWatch watch(makeTrackWriter(TrackFormat::Json, out));
    const double fps = 10;  // fewer frames keep the test short; the memory rule is the same
    // The real writeTrack, landmarks included (from the probes, as `say` computes them).
    const std::size_t frames = writeTrack(tl, field, makeTrackHeader(lib, tl, fps, "test"), watch);
    ASSERT_GT(frames, 100000u);
    EXPECT_EQ(watch.frames, frames);
    const std::size_t maxGrowth = watch.maxGrowth;
    // Every frame line is at least ~150 bytes; the heap stays where it was after 1000 frames.
    EXPECT_GT(sink.bytes, frames * 150);
    EXPECT_LT(maxGrowth, 64u * 1024)
        << "heap grew by " << maxGrowth << " bytes while streaming " << frames << " frames";
}

}  // namespace
}  // namespace articula
