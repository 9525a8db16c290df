// Parts by name first (what artists and avatar tools call them), then by size and position.
#include "articula/character/parts.hpp"

#include <algorithm>
#include <cctype>
#include <glm/geometric.hpp>

#include "mesh_topology.hpp"

namespace articula::character {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

bool has(const std::string& s, std::initializer_list<const char*> words) {
    for (const char* w : words)
        if (s.find(w) != std::string::npos) return true;
    return false;
}

const PartOverride* findOverride(const CharacterPrimitive& p,
                                 const std::vector<PartOverride>& overrides) {
    for (const auto& o : overrides)
        if (o.name == p.name || o.name == p.material) return &o;
    return nullptr;
}

// Teeth, gums and tongue whose name does not say which jaw.
bool isUnsidedTeeth(const std::string& text) {
    return has(text, {"teeth", "tooth", "gum", "tongue"}) &&
           !has(text, {"up", "down", "lower", "upper", "top", "bottom"});
}

}  // namespace

PartOverride parsePartOverride(const std::string& text) {
    const auto eq = text.rfind('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw CharacterError(
            "--part " + text +
            ": expected NAME=ROLE (ROLE: skin, eyes, upper_teeth, lower_teeth, other)");
    const auto role = parsePartRole(text.substr(eq + 1));
    if (!role)
        throw CharacterError("--part " + text + ": unknown role \"" + text.substr(eq + 1) +
                             "\" (skin, eyes, upper_teeth, lower_teeth, other)");
    return {text.substr(0, eq), *role};
}

void classifyByName(CharacterMesh& mesh, const std::vector<PartOverride>& overrides) {
    for (const auto& o : overrides) {
        const bool matched =
            std::any_of(mesh.primitives.begin(), mesh.primitives.end(),
                        [&](const auto& p) { return p.name == o.name || p.material == o.name; });
        if (!matched)
            throw CharacterError(mesh.path + ": --part " + o.name + "=" +
                                 std::string(partRoleName(o.role)) +
                                 ": no primitive or material of that name");
    }
    bool skin = false;
    for (auto& p : mesh.primitives) {
        const std::string text = lower(p.name + " " + p.material);
        if (has(text, {"lash", "brow", "occlusion", "blend", "lacrimal", "gland", "tear", "hair",
                       "cloth", "shirt", "pant", "shoe", "hat", "glass"}))
            p.role = PartRole::Other;
        else if (has(text, {"tongue"}) ||
                 (has(text, {"teeth", "tooth", "gum"}) && has(text, {"down", "lower", "bottom"})))
            p.role = PartRole::LowerTeeth;
        else if (has(text, {"teeth", "tooth", "gum"}) && has(text, {"up", "upper", "top"}))
            p.role = PartRole::UpperTeeth;
        else if (has(text, {"teeth", "tooth", "gum"}))
            p.role = PartRole::UpperTeeth;  // decided by position in classifyTeeth
        else if (has(text, {"eye", "sclera", "iris", "cornea", "pupil"}))
            p.role = PartRole::Eyes;
        else if (has(text, {"face", "head", "skin", "body"})) {
            p.role = PartRole::Skin;
            skin = true;
        } else
            p.role = PartRole::Other;
        if (const auto* o = findOverride(p, overrides)) p.role = o->role;
        if (p.role == PartRole::Skin) skin = true;
    }
    if (!skin) {
        // No name says skin: the largest primitive no name placed is.
        CharacterPrimitive* best = nullptr;
        for (auto& p : mesh.primitives)
            if (p.role == PartRole::Other && !findOverride(p, overrides) &&
                (!best || p.positions.size() > best->positions.size()))
                best = &p;
        if (best) best->role = PartRole::Skin;
    }
}

void classifyTeeth(CharacterMesh& mesh, const FaceLandmarks& l,
                   const std::vector<PartOverride>& overrides) {
    const double mouthHeight = 0.5 * (l.mouthCornerLeft.y + l.mouthCornerRight.y);
    const double mouthWidth = glm::length(l.mouthCornerLeft - l.mouthCornerRight);
    for (auto& p : mesh.primitives) {
        if (findOverride(p, overrides) || !isUnsidedTeeth(lower(p.name + " " + p.material)))
            continue;
        // Any piece below the mouth line makes the primitive the lower jaw's; the deformer
        // then moves only its pieces below that line (ICT's one primitive of 32 teeth).
        bool below = false;
        for (const auto& piece : connectedPieces(p)) {
            double lo = 1e300;
            for (auto v : piece.vertices) lo = std::min(lo, double(p.positions[v].y));
            below = below || piece.centroid.y < mouthHeight || lo < mouthHeight - 0.3 * mouthWidth;
        }
        p.role = below ? PartRole::LowerTeeth : PartRole::UpperTeeth;
    }
}

}  // namespace articula::character
