#pragma once
// A check of a WAV file's chunk layout before libsndfile parses it (audio_file.cpp).
// libsndfile 1.2.0 (Debian 12) loops forever on a LIST chunk whose sub-chunk's size runs
// past it (its 32-bit count of bytes read wraps around: found by fuzz/fuzz_audio.cpp), so
// such files are refused here, before sf_open sees them.
#include <istream>
#include <string>

namespace articula::detail {

// For a RIFF/RIFX/RF64 WAVE file: "" when every chunk before "data" and every sub-chunk of
// a LIST chunk lies inside the file, else the problem ("chunk \"LIST\" at byte 36: its
// sub-chunk \"ISFT\" at byte 48 runs past the end of the file (4294967287 bytes)"). Other
// files: "" (left to libsndfile). The data chunk's own length is the reader's to check.
std::string riffLayoutProblem(std::istream& in);

}  // namespace articula::detail
