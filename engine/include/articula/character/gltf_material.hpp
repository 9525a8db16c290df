#pragma once
// What a renderer needs of a character's glTF material (render --character): the base colour
// factor and texture, with the texture's image bytes undecoded (PNG, JPEG or WebP: the reader
// never decodes images) and its KHR_texture_transform.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "articula/character/gltf_document.hpp"

namespace articula::character {

struct GltfBaseColor {
    glm::vec4 factor{1.0f};  // baseColorFactor, linear RGBA
    int image = -1;          // the texture's image (EXT_texture_webp's source preferred), -1: none
    std::string mimeType;    // "image/png", "image/jpeg", "image/webp" (from the file or the URI)
    int texCoord = 0;        // TEXCOORD_n set (KHR_texture_transform's texCoord overrides)
    // KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv, as the extension says.
    glm::vec2 offset{0.0f}, scale{1.0f};
    float rotation = 0.0f;  // radians, counter-clockwise in UV space
};

// Material `material` (-1: the glTF default material). Throws CharacterFileError for an
// index out of range.
GltfBaseColor baseColorOf(const GltfDocument& doc, int material);

// The image's bytes, undecoded: from its buffer view, its data URI or its file (relative to the
// document; at most kMaxGltfBufferBytes). Throws CharacterFileError naming "/images/N".
std::vector<unsigned char> imageBytes(const GltfDocument& doc, int image);

}  // namespace articula::character
