#include "export_character.hpp"

#include <chrono>
#include <cstdio>
#include <set>

#include "articula/character/character.hpp"
#include "articula/character/character_export.hpp"
#include "articula/character/deformer.hpp"
#include "articula/character/gltf_document.hpp"
#include "articula/character/speech_animation.hpp"
#include "articula/character/target_sides.hpp"
#include "articula/character/viseme_sets.hpp"
#include "articula/exchange/gltf_export.hpp"

namespace articula::cli {
namespace {

using namespace articula::character;

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

bool isGltfFamily(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".glb" || ext == ".gltf" || ext == ".vrm";
}

}  // namespace

void addCharacterExportOptions(CLI::App& sub, CharacterExportCliOptions& o) {
    sub.add_option("--character", o.character,
                   "character file (articula character fit): export the user's own mesh file with "
                   "morph targets added instead of articula's head (docs/CHARACTER.md)");
    sub.add_option("--visemes", o.visemes,
                   "with --character: a set of morph targets to add, repeatable: oculus "
                   "(viseme_sil ... viseme_U), vrchat (vrc.v_sil ... vrc.v_ou), poses (one per "
                   "pose key), arkit-mouth (jawOpen, mouthClose, ...); default oculus")
        ->check(CLI::IsMember({"oculus", "vrchat", "poses", "arkit-mouth"}));
    sub.add_option(
           "--compress", o.compress,
           "with --character: none (plain buffers, which every reader, Blender 3.4 and the "
           "glTF-Validator take) or meshopt (EXT_meshopt_compression, lossless, ~10x smaller; "
           "three.js, Babylon.js, Godot read it); a compressed input is decoded either way")
        ->check(CLI::IsMember({"none", "meshopt"}))
        ->capture_default_str();
    sub.add_flag("--replace", o.replace,
                 "with --character: replace morph targets (and an animation) of the same name "
                 "already in the file instead of refusing");
}

int exportCharacter(const CharacterExportCliOptions& o, PhraseOptions phrase,
                    const std::string& output) {
    const auto t0 = std::chrono::steady_clock::now();
    if (output.empty() || output == "-") {
        std::fprintf(stderr, "articula export: --character needs -o FILE (.glb, .gltf or .vrm)\n");
        return 2;
    }
    std::vector<VisemeSet> sets;
    for (const std::string& name : o.visemes) sets.push_back(*parseVisemeSet(name));
    if (sets.empty()) sets.push_back(VisemeSet::Oculus);
    try {
        const CharacterFile c = readCharacterFile(o.character);
        const std::string meshPath = resolvedMeshPath(c, o.character);
        std::error_code same;
        if (std::filesystem::equivalent(output, meshPath, same)) {
            // The fit's own input: overwriting it would lose the user's original and break
            // the character file's sha256.
            std::fprintf(stderr,
                         "articula export: %s is the character's own mesh file (%s): write the "
                         "export to another file\n",
                         output.c_str(), meshPath.c_str());
            return 2;
        }
        const std::vector<TargetRecipe> recipes = visemeTargets(c.library, sets);
        CharacterMesh mesh = loadCharacterMesh(c, o.character);  // checks the sha256, sets roles
        const GltfDocument doc =
            isGltfFamily(meshPath) ? readGltfDocument(meshPath) : gltfDocumentFromMesh(mesh);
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
            if (!clash.empty()) {
                std::fprintf(stderr,
                             "articula export: %s already has a morph target %s: use --replace to "
                             "replace it\n",
                             meshPath.c_str(), clash.c_str());
                return 1;
            }
        }

        std::optional<SpeechAnimation> speech;
        if (hasPhrase(phrase)) {
            phrase.library = o.character;  // the character's fitted library speaks
            const Phrase p = preparePhrase(phrase, "export");
            speech = speechAnimation(c.library, *p.timeline, recipes, o.fps,
                                     gltfAnimationName(phraseName(phrase, p)));
            if (!speech->driver) {
                std::fprintf(
                    stderr,
                    "articula export: no --visemes set can carry speech (arkit-mouth cannot): add "
                    "--visemes oculus, vrchat or poses, or leave out the text\n");
                return 2;
            }
        }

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

        CharacterExportOptions options;
        options.replace = o.replace;
        if (o.compress == "meshopt") options.compress = GltfCompression::Meshopt;
        std::optional<WeightAnimation> animation;
        if (speech) animation = speech->animation;
        const CharacterExportSummary s =
            writeCharacterGltf(doc, targets, animation, options, output);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        std::string setNames;
        for (VisemeSet set : sets)
            setNames += (setNames.empty() ? "" : ", ") + std::string(visemeSetName(set));
        std::fprintf(stderr,
                     "articula export: wrote %s (%zu bytes, %.2f s): %zu morph targets (%s)%s on\n",
                     output.c_str(), s.bytes, seconds, s.targets, setNames.c_str(),
                     s.replaced ? (" (" + std::to_string(s.replaced) + " replaced)").c_str() : "");
        for (const std::string& p : s.primitives) std::fprintf(stderr, "  %s\n", p.c_str());
        if (speech)
            std::fprintf(
                stderr,
                "articula export: animation \"%s\": %zu %s keys, %.3f s, driving the %s targets\n",
                speech->animation.name.c_str(), s.keys, speech->animation.interpolation.c_str(),
                double(speech->animation.times.back()),
                std::string(visemeSetName(*speech->driver)).c_str());
        if (!s.recompressed.empty())
            std::fprintf(
                stderr,
                "articula export: the buffers are re-encoded with %s (--compress meshopt)\n",
                s.recompressed.c_str());
        for (const std::string& e : s.writtenPlain)
            std::fprintf(stderr,
                         "articula export: %s was decoded and is written plain (not re-compressed; "
                         "the file is "
                         "larger)\n",
                         e.c_str());
        for (const std::string& e : s.vrmExpressions)
            std::fprintf(stderr, "articula export: VRM expression %s\n", e.c_str());
        if (!isGltfFamily(meshPath))
            std::fprintf(
                stderr,
                "articula export: %s is not glTF: a new glTF with its geometry was written\n",
                meshPath.c_str());
        return 0;
    } catch (const PhraseError& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return e.code;
    } catch (const CharacterError& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return 1;
    } catch (const std::invalid_argument& e) {  // a library without what a set needs
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return 1;
    } catch (const std::length_error& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return 1;
    } catch (const std::runtime_error& e) {  // the output cannot be written
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return 3;
    }
}

}  // namespace articula::cli
