// Lip-sync cue files in the editor (docs/CUES.md): Export > Cues writes the phrase's mouth
// shapes as `articula export` does; File > Import cues speaks a cue file instead of the text
// field (PlaybackState::cueFile), so the timeline, the face and every export follow it. The
// library is not changed (nothing to undo); Speak on the text field goes back to the text.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "articula/io/atomic_file.hpp"
#include "articula/speech/cue_reader.hpp"
#include "articula/speech/cue_rules.hpp"
#include "articula/speech/cue_writer.hpp"
#include "jobs/video_job.hpp"
#include "session/editor.hpp"

namespace articula::editor {

bool Editor::exportCues(const std::string& path) {
    try {
        const PoseLibrary& lib = doc_.library();
        const std::optional<ExportPhrase> phrase = exportPhrase(&dialog_.error);
        if (!phrase) return false;
        const Speech speech = speakExportPhrase(*phrase, lib);
        // The animation rules at 24 fps, as `articula export` (cue_rules.hpp).
        CueTrack track = applyCueRules(cuesFromTimeline(speech.timeline, lib, dialog_.cueSet));
        track.soundFile = phrase->recordingPath;  // the take's recording, heard with the cues
        std::ostringstream out;
        const std::size_t written = writeCues(track, dialog_.cueFormat, out);
        writeFileAtomically(path, out.str());
        setStatus("Wrote " + path + " (" + std::to_string(written) + " " +
                  std::string(mouthSetName(dialog_.cueSet)) + " cues)");
        return true;
    } catch (const CueError& e) {
        dialog_.error = cueErrorMessage(playback_.cueFile, e);
    } catch (const std::exception& e) {
        dialog_.error = e.what();
    }
    return false;
}

bool Editor::importCues(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        dialog_.error = "cannot read " + path;
        return false;
    }
    std::string bytes;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        bytes.append(buf, std::size_t(in.gcount()));
        if (bytes.size() > kMaxCueFileBytes) {
            dialog_.error = path + ": larger than a cue file may be";
            return false;
        }
    }
    SpeechOptions options = speechOptions();
    options.source = SoundSourceKind::Cues;
    options.restPadding = 0.0;
    try {
        articula::speak(bytes, doc_.library(), options);  // refused here, nothing changed
    } catch (const CueError& e) {
        dialog_.error = cueErrorMessage(path, e);
        return false;
    } catch (const std::exception& e) {
        dialog_.error = path + ": " + e.what();
        return false;
    }
    playback_.cueFile = path;
    playback_.spokenText = std::move(bytes);
    playback_.blend = BlendMode::Hold;  // a cue's shape shows for its whole time
    playback_.playhead = 0.0;
    rebuildTimeline();
    if (!playback_.timeline) return false;
    view_.source = FaceSource::Timeline;
    playback_.playing = true;
    setStatus("Speaking the cues of " + std::filesystem::path(path).filename().string() + ": " +
              std::to_string(playback_.timeline->sounds().size()) + " sounds, " +
              std::to_string(playback_.timeline->duration()).substr(0, 4) + " s");
    return true;
}

}  // namespace articula::editor
