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

MeshExportJob::MeshExportJob(MeshExportInput input) : input_(std::move(input)) {
    thread_ = std::thread([this] { run(); });
}

MeshExportJob::~MeshExportJob() {
    cancel_ = true;
    thread_.join();
}

std::string MeshExportJob::error() const {
    std::lock_guard lock(mutex_);
    return error_;
}

std::string MeshExportJob::summary() const {
    std::lock_guard lock(mutex_);
    return summary_;
}

std::string MeshExportJob::writeGltfFile() {
    const MeshExportSettings& s = input_.settings;
    const Speech speech = speakExportPhrase(input_.phrase, input_.library);
    GltfExportOptions o;
    o.container = s.format == MeshFormat::Gltf ? GltfContainer::Text : GltfContainer::Binary;
    o.allPoses = s.allPoses && !s.bake;
    o.bake = s.bake;
    o.fps = s.fps;
    o.animationName = gltfAnimationName(input_.phrase.text);
    o.su = s.su;
    o.sv = s.sv;
    o.progress = [this](double fraction) {
        progress_ = fraction;
        return !cancel_;
    };
    planGltf(input_.library, speech.timeline, o);  // limits before the file is opened
    AtomicOutputStream out(input_.output);
    const GltfExportSummary summary = writeGltf(out, input_.library, speech.timeline, o);
    if (!out.error().empty()) throw std::runtime_error(out.error());
    out.commit();
    return std::to_string(summary.targetNames.size()) +
           (s.bake ? " baked frames, " : " morph targets, ") + std::to_string(summary.keyFrames) +
           " " + summary.interpolation + " keys";
}

std::string MeshExportJob::writeObjFile() {
    const MeshExportSettings& s = input_.settings;
    const PoseLibrary& lib = input_.library;
    const PoseField field(lib);
    std::vector<glm::dvec3> net;
    std::string what;
    if (s.objAtTime) {
        const Speech speech = speakExportPhrase(input_.phrase, lib);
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
    progress_ = 0.5;
    const SeamedMesh mesh(lib.head.spec, s.su, s.sv);
    AtomicOutputStream out(input_.output);
    writeObj(out, mesh, mesh.tessellator().evaluate(net), "articula head mesh (" + what + ")");
    if (!out.error().empty()) throw std::runtime_error(out.error());
    if (cancel_) throw GltfExportCancelled();
    out.commit();
    return what;
}

void MeshExportJob::run() {
    try {
        std::string summary =
            input_.settings.format == MeshFormat::Obj ? writeObjFile() : writeGltfFile();
        std::lock_guard lock(mutex_);
        summary_ = std::move(summary);
        progress_ = 1.0;
    } catch (const GltfExportCancelled&) {
        cancelled_ = true;
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
    }
    finished_ = true;
}

}  // namespace articula::editor
