#include "jobs/mesh_export_job.hpp"

#include <sstream>

#include "articula/exchange/gltf_export.hpp"
#include "articula/exchange/obj_export.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/io/atomic_output_stream.hpp"
#include "articula/speech/pipeline.hpp"

namespace articula::editor {

const char* meshFormatExtension(MeshFormat format) {
    switch (format) {
        case MeshFormat::Glb:
            return ".glb";
        case MeshFormat::Gltf:
            return ".gltf";
        case MeshFormat::Obj:
            return ".obj";
    }
    return "";
}

namespace {

std::string writeGltfFile(const MeshExportInput& input, JobControl& control) {
    const MeshExportSettings& s = input.settings;
    const Speech speech = speakExportPhrase(input.phrase, input.library);
    GltfExportOptions o;
    o.container = s.format == MeshFormat::Gltf ? GltfContainer::Text : GltfContainer::Binary;
    o.allPoses = s.allPoses && !s.bake;
    o.bake = s.bake;
    o.fps = s.fps;
    o.animationName = gltfAnimationName(input.phrase.text);
    o.su = s.su;
    o.sv = s.sv;
    o.progress = [&control](double fraction) {
        control.setProgress(fraction);
        return !control.cancelRequested();
    };
    planGltf(input.library, speech.timeline, o);  // limits before the file is opened
    AtomicOutputStream out(input.output);
    const GltfExportSummary summary = writeGltf(out, input.library, speech.timeline, o);
    if (!out.error().empty()) throw std::runtime_error(out.error());
    out.commit();
    return std::to_string(summary.targetNames.size()) +
           (s.bake ? " baked frames, " : " morph targets, ") + std::to_string(summary.keyFrames) +
           " " + summary.interpolation + " keys";
}

std::string writeObjFile(const MeshExportInput& input, JobControl& control) {
    const MeshExportSettings& s = input.settings;
    const PoseLibrary& lib = input.library;
    const PoseField field(lib);
    std::vector<glm::dvec3> net;
    std::string what;
    if (s.objAtTime) {
        const Speech speech = speakExportPhrase(input.phrase, lib);
        if (!(s.objTime >= 0.0 && s.objTime <= speech.timeline.duration()))
            throw std::invalid_argument("the time " + std::to_string(s.objTime) +
                                        " s is outside the phrase (0 .. " +
                                        std::to_string(speech.timeline.duration()) + " s)");
        net = field.net(speech.timeline.stateAt(s.objTime));
        what = "the phrase at " + std::to_string(s.objTime) + " s";
    } else {
        const int pose = lib.poseIndex(s.objPose);
        if (pose < 0) throw std::invalid_argument("the library has no pose '" + s.objPose + "'");
        const PoseWeight one{pose, 1.0};
        net = field.net({&one, 1});
        what = "pose " + s.objPose;
    }
    control.setProgress(0.5);
    const SeamedMesh mesh(lib.head.spec, s.su, s.sv);
    AtomicOutputStream out(input.output);
    writeObj(out, mesh, mesh.tessellator().evaluate(net), "articula head mesh (" + what + ")");
    if (!out.error().empty()) throw std::runtime_error(out.error());
    control.throwIfCancelled();
    out.commit();
    return what;
}

std::string exportMesh(const MeshExportInput& input, JobControl& control) {
    std::string summary = input.settings.format == MeshFormat::Obj ? writeObjFile(input, control)
                                                                   : writeGltfFile(input, control);
    control.setProgress(1.0);
    return summary;
}

}  // namespace

MeshExportJob::MeshExportJob(MeshExportInput input)
    : BackgroundJob(std::move(input), &exportMesh) {}

}  // namespace articula::editor
