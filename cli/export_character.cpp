#include "export_character.hpp"

#include <chrono>
#include <cstdio>
#include <set>

#include "articula/character/character.hpp"
#include "articula/character/character_export.hpp"
#include "articula/character/character_file_export.hpp"
#include "articula/character/deformer.hpp"
#include "articula/character/gltf_document.hpp"
#include "articula/character/speech_animation.hpp"
#include "articula/character/target_sides.hpp"
#include "articula/character/viseme_sets.hpp"
#include "articula/exchange/gltf_export.hpp"

namespace articula::cli {

using namespace articula::character;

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
        CharacterFileExportOptions options;
        options.sets = sets;
        options.replace = o.replace;
        if (o.compress == "meshopt") options.compress = GltfCompression::Meshopt;
        options.fps = o.fps;
        std::optional<Phrase> p;
        if (hasPhrase(phrase)) {
            phrase.library = o.character;  // the character's fitted library speaks
            p.emplace(preparePhrase(phrase, "export"));
            options.timeline = &*p->timeline;
            options.animationName = gltfAnimationName(phraseName(phrase, *p));
        }
        const CharacterFileExportResult r = exportCharacterFile(c, o.character, options, output);
        const CharacterExportSummary& s = r.summary;
        const std::optional<SpeechAnimation>& speech = r.speech;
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
        if (!r.meshIsGltf)
            std::fprintf(
                stderr,
                "articula export: %s is not glTF: a new glTF with its geometry was written\n",
                meshPath.c_str());
        return 0;
    } catch (const PhraseError& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return e.code;
    } catch (const NoSpeakingSet& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return 2;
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
