#pragma once
// `articula export [TEXT] --character CHAR.json --visemes SET... -o OUT`: the user's own file
// written back with morph targets (docs/CHARACTER.md, "Files in and out"): the targets of
// each --visemes set on every moving primitive; with TEXT (or -f, --cues, --audio) the speech
// animation of their weights as well. The export command dispatches here for --character.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "phrase.hpp"

namespace articula::cli {

struct CharacterExportCliOptions {
    std::string character;             // the character file (character fit's output)
    std::vector<std::string> visemes;  // set names; none: oculus
    bool replace = false;
    std::string compress = "none";  // none | meshopt
    double fps = 30.0;              // the weights' samples for --blend dominance
};

// Adds --character, --visemes, --replace, --compress.
void addCharacterExportOptions(CLI::App& sub, CharacterExportCliOptions& options);

// The export. Exit codes: 0 ok, 1 bad input (character file, mesh, library, text, a target
// already in the file without --replace), 2 bad usage, 3 cannot write the output.
int exportCharacter(const CharacterExportCliOptions& options, PhraseOptions phrase,
                    const std::string& output);

}  // namespace articula::cli
