#include "articula/character/character_file_export.hpp"

#include <cctype>

#include "articula/character/deformer.hpp"
#include "articula/character/gltf_document.hpp"
#include "articula/character/target_sides.hpp"

namespace articula::character {
namespace {

bool isGltfFamily(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".glb" || ext == ".gltf" || ext == ".vrm";
}

void step(const CharacterFileExportOptions& o, double fraction) {
    if (o.progress && !o.progress(fraction)) throw ExportCancelled();
}

}  // namespace

CharacterFileExportResult exportCharacterFile(const CharacterFile& c,
                                              const std::string& characterPath,
                                              const CharacterFileExportOptions& o,
                                              const std::filesystem::path& output) {
    step(o, 0.0);
    CharacterFileExportResult result;
    std::vector<VisemeSet> sets = o.sets;
    if (sets.empty()) sets.push_back(VisemeSet::Oculus);
    result.meshPath = resolvedMeshPath(c, characterPath);
    result.meshIsGltf = isGltfFamily(result.meshPath);
    std::error_code same;
    if (std::filesystem::equivalent(output, result.meshPath, same))
        // The fit's own input: overwriting it would lose the user's original and break the
        // character file's sha256.
        throw CharacterError(output.string() + " is the character's own mesh file (" +
                             result.meshPath + "): write the export to another file");
    const std::vector<TargetRecipe> recipes = visemeTargets(c.library, sets);
    CharacterMesh mesh = loadCharacterMesh(c, characterPath);  // checks the sha256, sets roles
    const GltfDocument doc =
        result.meshIsGltf ? readGltfDocument(result.meshPath) : gltfDocumentFromMesh(mesh);
    step(o, 0.2);
    const Deformer deformer(c, mesh);

    // A name already in the file: said before the slow part.
    MorphTargets names;
    for (const TargetRecipe& r : recipes) names.names.push_back(r.name);
    for (int i : deformer.movingPrimitives()) {
        PrimitiveTargets p;
        p.mesh = mesh.primitives[std::size_t(i)].mesh;
        p.primitive = mesh.primitives[std::size_t(i)].primitive;
        names.primitives.push_back(p);
    }
    if (!o.replace) {
        const std::string clash = firstClashingTarget(doc, names);
        if (!clash.empty())
            throw CharacterError(result.meshPath + " already has a morph target " + clash +
                                 ": use --replace to replace it");
    }
    if (o.timeline) {
        result.speech = speechAnimation(c.library, *o.timeline, recipes, o.fps, o.animationName);
        if (!result.speech->driver) throw NoSpeakingSet();
    }
    step(o, 0.3);
    std::vector<TargetSpec> specs;
    for (const TargetRecipe& r : recipes) {
        TargetSpec s;
        s.name = r.name;
        s.poses = r.poses;
        if (r.poses.empty()) s.muscles = r.pose.muscles;
        specs.push_back(std::move(s));
    }
    MorphTargets targets = deformer.targets(specs);
    applyTargetSides(targets, recipes, mesh, c.landmarks);
    step(o, 0.7);

    CharacterExportOptions options;
    options.replace = o.replace;
    options.compress = o.compress;
    std::optional<WeightAnimation> animation;
    if (result.speech) animation = result.speech->animation;
    result.summary = writeCharacterGltf(doc, targets, animation, options, output);
    if (o.progress) o.progress(1.0);  // written: too late to cancel
    return result;
}

}  // namespace articula::character
