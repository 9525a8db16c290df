#pragma once
// Which letters of a library's alphabet have a pose: the editor's coverage count ("31 of 33
// letters") and the list that shows the letters still lacking one.
#include <string>
#include <vector>

#include "articula/head/pose_library.hpp"

namespace articula {

struct LetterCoverage {
    enum class Source {
        Pose,    // a pose has this letter as its key
        Alias,   // an alias maps the letter to an existing pose
        Missing  // neither: text with this letter is skipped or spoken as the fallback
    };
    std::string letter;   // one code point of the alphabet, case-folded (case_fold.hpp)
    std::string poseKey;  // the pose it is spoken with ("" when Missing)
    Source source = Source::Missing;
};

struct PoseCoverage {
    std::vector<LetterCoverage> letters;  // alphabet order, each letter once
    int covered = 0;                      // letters with Source Pose or Alias
    int total() const { return int(letters.size()); }
};

// The alphabet is read as UTF-8 code points (ill-formed bytes and whitespace are skipped),
// case-folded and de-duplicated. Pose keys and alias letters are compared case-folded, as
// textToSounds matches them. An alias to a pose the library lacks counts as Missing.
PoseCoverage poseCoverage(const PoseLibrary& library);

}  // namespace articula
