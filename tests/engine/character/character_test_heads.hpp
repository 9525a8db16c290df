#pragma once
// The two real heads of tests/data/heads, fitted once per test binary (a fit takes about a
// second), with the shipped Russian library (its Oculus cue map gives the visemes).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "articula/character/character_fit.hpp"
#include "articula/character/deformer.hpp"
#include "articula/library/library_io.hpp"

namespace articula::test {

inline std::string ictHeadPath() {
    return std::string(ARTICULA_TEST_DATA) + "/heads/ict-facekit/generic_neutral_mesh.obj";
}
inline std::string validHeadPath() {
    return std::string(ARTICULA_TEST_DATA) + "/heads/valid-avatar/White_M_1_Casual.glb";
}

inline const PoseLibrary& shippedRussian() {
    static const PoseLibrary library = [] {
        LoadResult r = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
        if (!r.ok()) throw std::runtime_error(r.formatted());
        return *r.library;
    }();
    return library;
}

struct FittedHead {
    character::FittedCharacter fitted;
    std::unique_ptr<character::Deformer> deformer;
};

inline const FittedHead& fittedHead(const std::string& path) {
    static std::map<std::string, std::unique_ptr<FittedHead>> cache;
    auto& slot = cache[path];
    if (!slot) {
        slot = std::make_unique<FittedHead>();
        slot->fitted = character::fitCharacter(path, shippedRussian(), {});
        slot->deformer =
            std::make_unique<character::Deformer>(slot->fitted.file, slot->fitted.mesh);
    }
    return *slot;
}

}  // namespace articula::test
