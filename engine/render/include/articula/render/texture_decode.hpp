#pragma once
// A material's image from a character's file, decoded to RGBA8 for MeshRenderer: PNG and
// JPEG through Debian's stb_image, WebP (EXT_texture_webp, as avatar tools write) through
// libwebp. The size is read from the header and checked before any pixel is decoded.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "articula/render/mesh_renderer.hpp"

namespace articula::render {

inline constexpr int kMaxTextureSide = 8192;  // 256 MB of RGBA at most

// `what` names the image in messages (e.g. "hero.glb: /images/2"). mimeType is the file's
// ("image/png", "image/jpeg", "image/webp"); an empty one is sniffed from the bytes.
// Throws std::runtime_error "<what>: <reason>" for an unknown format, a corrupt image or
// one over kMaxTextureSide a side.
MeshTexture decodeTexture(std::span<const std::uint8_t> bytes, std::string_view mimeType,
                          const std::string& what);

}  // namespace articula::render
