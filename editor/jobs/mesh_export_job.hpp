#pragma once
// Export the face as glTF or OBJ on a worker thread, from a copy of the library and the
// phrase taken when the export starts (editing during the export is safe). glTF goes through
// the engine's writeGltf (docs/GLTF.md), whose progress the editor polls; OBJ is the face at
// a pose or at a time of the phrase, as `articula mesh` writes it. The file is replaced
// atomically once complete: a cancelled or failed export leaves the old file (or none).
#include <string>

#include "articula/head/pose_library.hpp"
#include "articula/speech/speech_options.hpp"
#include "jobs/background_job.hpp"
#include "jobs/video_job.hpp"  // ExportPhrase

namespace articula::editor {

enum class MeshFormat { Glb, Gltf, Obj };

// What the Export glTF / OBJ dialog asks (editor state; defaults as `articula export`).
struct MeshExportSettings {
    MeshFormat format = MeshFormat::Glb;
    bool allPoses = false;
    bool bake = false;
    double fps = 30.0;
    int su = 160, sv = 120;
    // OBJ: the face at a pose (objPose, a library key) or at objTime of the phrase.
    bool objAtTime = false;
    std::string objPose = "rest";
    double objTime = 0.0;
};

struct MeshExportInput {
    PoseLibrary library;  // a copy: the document may change while the job runs
    ExportPhrase phrase;  // what is spoken (a take: timed by its recording)
    std::string output;
    MeshExportSettings settings;
};

// Its result is the summary ("8 morph targets, 13 linear keys").
class MeshExportJob : public BackgroundJob<MeshExportInput, std::string> {
  public:
    explicit MeshExportJob(MeshExportInput input);           // starts the thread
    const std::string& summary() const { return result(); }  // after success
    const std::string& output() const { return input().output; }
};

// The file extension of a format, with the dot.
const char* meshFormatExtension(MeshFormat format);

}  // namespace articula::editor
