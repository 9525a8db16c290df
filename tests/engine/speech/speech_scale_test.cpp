// A megabyte of text goes through text -> sounds -> timeline -> track with memory that does
// not grow with the number of frames (issue 4, "Scale"). Speed is measured in bench/.
#include <gtest/gtest.h>
#include <malloc.h>

#include <streambuf>

#include "articula/head/head_model.hpp"
#include "articula/head/muscle_field.hpp"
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

TEST(SpeechScale, AMegabyteOfTextStreamsInBoundedMemory) {
    PoseLibrary lib = test::speechTestLibrary();
    lib.head = makeDefaultHead();
    const std::string phrase = "Мама мыла раму, ёлку — рыло. ";
    std::string text;
    while (text.size() < (1u << 20)) text += phrase;

    const SoundSequence seq = textToSounds(text, lib);
    // Per phrase: 19 letters (к has no pose: skipped and reported) and 5 pauses.
    const std::size_t phrases = text.size() / phrase.size();
    ASSERT_EQ(text.size(), phrases * phrase.size());
    EXPECT_EQ(seq.sounds.size(), phrases * 24);
    EXPECT_EQ(seq.reports.size(), phrases);
    TimelineOptions options;
    options.blend = BlendMode::Dominance;
    const Timeline tl(lib, seq.sounds, options);
    const PoseField field(lib);

    CountingBuffer sink;
    std::ostream out(&sink);
    auto writer = makeTrackWriter(TrackFormat::Json, out);
    const double fps = 10;  // fewer frames keep the test short; the memory rule is the same
    TrackHeader header;
    header.library = lib.name;
    header.fps = fps;
    header.duration = tl.duration();
    header.blend = tl.blend();
    for (const Muscle& m : lib.muscles) header.muscles.push_back(m.name);
    writer->begin(header, tl.sounds());

    const std::size_t frames = frameCount(tl.duration(), fps);
    ASSERT_GT(frames, 100000u);
    std::vector<PoseWeight> state;
    std::size_t heapAfterWarmUp = 0, maxGrowth = 0;
    for (std::size_t k = 0; k < frames; ++k) {
        TrackFrame frame;
        frame.t = frameTime(k, fps);
        frame.sound = tl.soundAt(frame.t);
        frame.key = tl.sounds()[frame.sound].sound.key;
        tl.stateAt(frame.t, state);
        const std::vector<MuscleActivation> muscles = field.amplitudes(state);
        frame.muscles = muscles;
        writer->frame(frame);
        if (k == 1000) heapAfterWarmUp = heapInUse();
        if (k > 1000 && k % 1000 == 0)
            maxGrowth = std::max(maxGrowth, heapInUse() - std::min(heapInUse(), heapAfterWarmUp));
    }
    writer->end();
    // Every frame line is at least ~150 bytes; the heap stays where it was after 1000 frames.
    EXPECT_GT(sink.bytes, frames * 150);
    EXPECT_LT(maxGrowth, 64u * 1024)
        << "heap grew by " << maxGrowth << " bytes while streaming " << frames << " frames";
}

}  // namespace
}  // namespace articula
