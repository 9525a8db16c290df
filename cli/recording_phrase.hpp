#pragma once
// A recording and its transcript as the CLI reads them (`align`, `say --audio`, `render
// --audio`): the clip, the voice to align with, the alignment.
#include <optional>
#include <string>

#include "articula/align/forced_alignment.hpp"
#include "articula/audio/audio_clip.hpp"
#include "articula/head/pose_library.hpp"

namespace articula::cli {

// The eSpeak voice for a transcript: `flag` when given, else the library's espeak voice,
// else its language, else "en".
std::string alignmentVoice(const std::string& flag, const PoseLibrary& library);

// Reads the recording (AudioFileError -> PhraseError 1 naming the file).
AudioClip readRecording(const std::string& path);

// Aligns with `aligner` ("" or "auto", "pocketsphinx", "dtw"), turning the engine's refusals
// into PhraseError 1 naming the recording; `used` gets the aligner's name (and why Auto fell
// back to DTW for English, "dtw (this build has no PocketSphinx)").
Alignment alignForCli(const AudioClip& clip, const std::string& path, const std::string& text,
                      const std::string& voice, const std::string& aligner = "",
                      std::string* used = nullptr);

}  // namespace articula::cli
