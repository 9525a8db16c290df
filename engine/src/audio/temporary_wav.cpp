#include "articula/audio/temporary_wav.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "articula/audio/wav_writer.hpp"
#include "articula/io/pending_temp_files.hpp"

namespace articula {

TemporaryWav::TemporaryWav(const std::string& output, const AudioClip& audio) {
    const std::filesystem::path target(output);
    path_ = (target.parent_path() /
             ("." + target.stem().string() + ".audio-" + std::to_string(getpid()) + ".wav"))
                .string();
    pending_ = std::make_unique<PendingTempFile>(path_);
    writeWav(path_, audio);
}

TemporaryWav::~TemporaryWav() {
    std::remove(path_.c_str());
}

}  // namespace articula
