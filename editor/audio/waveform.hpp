#pragma once
// The waveform under the timeline: per pixel column, the lowest and highest sample the column
// covers. A clip is summarised once (min/max per block of kBlock samples), so the columns of
// any view of it cost a pass over blocks, not samples: a 60 s line at 48 kHz is 11,250 blocks.
// Window-free (the editor draws the columns; tests/editor/waveform_test.cpp checks them
// against a brute-force pass over the samples).
#include <cstddef>
#include <memory>
#include <vector>

#include "articula/audio/audio_clip.hpp"

namespace articula::editor {

struct WaveColumn {
    float low = 0.0f, high = 0.0f;  // the extremes of the samples under the column
};

class WaveformSummary {
  public:
    static constexpr std::size_t kBlock = 256;

    explicit WaveformSummary(std::shared_ptr<const AudioClip> clip);
    const AudioClip& clip() const { return *clip_; }

    // `count` columns over [t0, t1) seconds of the clip; a column outside the clip is flat
    // (0, 0); a column narrower than a sample holds the sample under its left edge.
    std::vector<WaveColumn> columns(double t0, double t1, int count) const;

  private:
    std::shared_ptr<const AudioClip> clip_;
    std::vector<WaveColumn> blocks_;  // min/max per kBlock samples
};

}  // namespace articula::editor
