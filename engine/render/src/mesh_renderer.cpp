#include "articula/render/mesh_renderer.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <string>

#include "articula/render/gl.hpp"
#include "gl_program.hpp"

namespace articula::render {
namespace {

// The vertex shader, after "#version 330 core" and "#define ONE_SIDED 0|1": a part whose back
// faces are culled (closed, or single-sided) is never seen from behind, so its back lighting
// is not computed (llvmpipe runs the whole shader for every vertex).
const char* kMeshVs = R"(
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
uniform mat4 uView, uProj;
uniform mat3 uUvTransform;
out vec3 vFront, vBack, vSpecFront, vSpecBack;
out vec2 vUv;
// The head's lighting (head_renderer.cpp): a warm key from the upper left, a cool fill, a rim
// from behind, soft specular; linear with a gamma of 2 (squared in, sqrt out). Lit per vertex
// (a character's mesh is dense: ~1 vertex per few pixels of the face) for both sides, so the
// fragment shader only looks up the texture: llvmpipe pays for every fragment instruction.
void light(vec3 n, vec3 v, out vec3 diffuse, out vec3 spec) {
    vec3 keyDir = normalize(vec3(-0.5, 0.6, 0.65));
    vec3 fillDir = normalize(vec3(0.7, 0.1, 0.5));
    vec3 rimDir = normalize(vec3(0.0, 0.4, -1.0));
    float key = max(dot(n, keyDir), 0.0);
    float fill = max(dot(n, fillDir), 0.0);
    float facing = 1.0 - max(dot(n, v), 0.0);
    float rim = facing * facing * facing * max(dot(n, rimDir) + 0.6, 0.0);
    vec3 h = normalize(keyDir + v);
    float s8 = max(dot(n, h), 0.0);
    s8 *= s8;
    s8 *= s8;
    s8 *= s8;
    diffuse = 0.16 + 1.05 * key * vec3(1.0, 0.96, 0.9) + 0.35 * fill * vec3(0.8, 0.87, 1.0);
    spec = s8 * s8 * s8 * s8 * s8 * 0.12 * vec3(1.0) + rim * 0.2 * vec3(0.9, 0.95, 1.0);
}
void main() {
    vec4 p = uView * vec4(aPos, 1.0);
    vec3 n = normalize(mat3(uView) * aNormal);
    vec3 v = normalize(-p.xyz);
    light(n, v, vFront, vSpecFront);
#if ONE_SIDED
    vBack = vFront;
    vSpecBack = vSpecFront;
#else
    light(-n, v, vBack, vSpecBack);
#endif
    vUv = (uUvTransform * vec3(aUv, 1.0)).xy;
    gl_Position = uProj * p;
})";

// The fragment shader, after "#version 330 core" and "#define MASKED 0|1": only masked parts
// may discard, so llvmpipe tests the depth of every other part before it shades (a shader that
// may discard is shaded first, then tested: the teeth behind the lips would all be shaded).
const char* kMeshFs = R"(
in vec3 vFront, vBack, vSpecFront, vSpecBack;
in vec2 vUv;
uniform vec4 uBaseColour;
uniform int uTextured;
uniform float uCutoff;
uniform sampler2D uTexture;
out vec4 fragColour;
void main() {
    vec4 base = uBaseColour;
    if (uTextured != 0) base *= texture(uTexture, vUv);
#if MASKED
    if (base.a < uCutoff) discard;
#endif
    vec3 albedo = base.rgb * base.rgb;
    vec3 c = gl_FrontFacing ? albedo * vFront + vSpecFront : albedo * vBack + vSpecBack;
    fragColour = vec4(sqrt(c), MASKED != 0 ? 1.0 : base.a);
})";

void upload(unsigned vbo, std::span<const float> data, unsigned usage) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<long>(data.size_bytes()), data.data(), usage);
}

std::span<const float> floats(std::span<const glm::vec3> v) {
    return {reinterpret_cast<const float*>(v.data()), v.size() * 3};
}

}  // namespace

std::vector<glm::vec3> vertexNormals(std::span<const glm::vec3> positions,
                                     std::span<const std::uint32_t> triangles) {
    std::vector<glm::vec3> n(positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const auto a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
        // The cross product's length is twice the area: an area-weighted sum.
        const glm::vec3 face = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
        n[a] += face;
        n[b] += face;
        n[c] += face;
    }
    for (auto& v : n) {
        const float length = glm::length(v);
        v = length > 0.0f ? v / length : glm::vec3(0.0f);
    }
    return n;
}

MeshRenderer::MeshRenderer() {
    if (!glGetString(GL_VERSION))
        throw std::runtime_error("no current OpenGL context for the mesh renderer");
    for (int masked = 0; masked < 2; ++masked)
        for (int oneSided = 0; oneSided < 2; ++oneSided) {
            const std::string vs = std::string("#version 330 core\n#define ONE_SIDED ") +
                                   (oneSided ? "1" : "0") + "\n" + kMeshVs;
            const std::string fs = std::string("#version 330 core\n#define MASKED ") +
                                   (masked ? "1" : "0") + "\n" + kMeshFs;
            programs_[masked * 2 + oneSided] = linkProgram(vs.c_str(), fs.c_str());
        }
}

MeshRenderer::~MeshRenderer() {
    dropStill();
    for (auto& p : parts_) {
        const unsigned buffers[] = {p.positionVbo, p.normalVbo, p.uvVbo, p.ibo};
        glDeleteBuffers(4, buffers);
        glDeleteVertexArrays(1, &p.vao);
    }
    if (!textures_.empty()) glDeleteTextures(static_cast<int>(textures_.size()), textures_.data());
    for (const unsigned p : programs_) glDeleteProgram(p);
}

int MeshRenderer::addTexture(const MeshTexture& t) {
    if (t.width < 1 || t.height < 1 || t.width > 16384 || t.height > 16384 ||
        t.rgba.size() != std::size_t(t.width) * t.height * 4)
        throw std::invalid_argument("mesh texture: " + std::to_string(t.rgba.size()) +
                                    " bytes for " + std::to_string(t.width) + "x" +
                                    std::to_string(t.height) + " RGBA texels");
    unsigned id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Row 0 is the image's top, which glTF's v = 0 names: uploaded as GL's first row, so
    // (u, v) samples the image as the file means it, with no flip.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 t.rgba.data());
    // The mipmaps on the CPU: each texel the rounded mean of the 2x2 above it (what Mesa's
    // glGenerateMipmap gives for even sizes), a few ms for 2048x2048 where llvmpipe's blits
    // take ~30 ms and compile their shader first.
    std::vector<std::uint8_t> above, level;
    const std::vector<std::uint8_t>* from = &t.rgba;
    int w = t.width, h = t.height;
    for (int k = 1; w > 1 || h > 1; ++k) {
        const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
        level.resize(std::size_t(nw) * nh * 4);
        for (int y = 0; y < nh; ++y) {
            const std::uint8_t* r0 = from->data() + std::size_t(std::min(2 * y, h - 1)) * w * 4;
            const std::uint8_t* r1 = from->data() + std::size_t(std::min(2 * y + 1, h - 1)) * w * 4;
            std::uint8_t* out = level.data() + std::size_t(y) * nw * 4;
            for (int x = 0; x < nw; ++x) {
                const int x0 = std::min(2 * x, w - 1) * 4, x1 = std::min(2 * x + 1, w - 1) * 4;
                for (int c = 0; c < 4; ++c)
                    out[x * 4 + c] = std::uint8_t(
                        (unsigned(r0[x0 + c]) + r0[x1 + c] + r1[x0 + c] + r1[x1 + c] + 2) / 4);
            }
        }
        glTexImage2D(GL_TEXTURE_2D, k, GL_RGBA8, nw, nh, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     level.data());
        above.swap(level);
        from = &above;
        w = nw;
        h = nh;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    textures_.push_back(id);
    return static_cast<int>(textures_.size()) - 1;
}

int MeshRenderer::addPart(const MeshPartData& data) {
    const std::size_t n = data.positions.size();
    if (!data.normals.empty() && data.normals.size() != n)
        throw std::invalid_argument("mesh part: " + std::to_string(data.normals.size()) +
                                    " normals for " + std::to_string(n) + " positions");
    if (!data.uvs.empty() && data.uvs.size() != n)
        throw std::invalid_argument("mesh part: " + std::to_string(data.uvs.size()) + " UVs for " +
                                    std::to_string(n) + " positions");
    if (data.triangles.size() % 3 != 0)
        throw std::invalid_argument("mesh part: " + std::to_string(data.triangles.size()) +
                                    " indices are not whole triangles");
    for (const auto i : data.triangles)
        if (i >= n)
            throw std::invalid_argument("mesh part: index " + std::to_string(i) + " of " +
                                        std::to_string(n) + " vertices");
    if (!data.motionGroups.empty() && data.motionGroups.size() != n)
        throw std::invalid_argument("mesh part: " + std::to_string(data.motionGroups.size()) +
                                    " motion groups for " + std::to_string(n) + " positions");
    if (data.material.texture >= static_cast<int>(textures_.size()))
        throw std::invalid_argument("mesh part: texture " + std::to_string(data.material.texture) +
                                    " was not added");
    Part p;
    p.material = data.material;
    p.closed = data.closed;
    p.rest.assign(data.positions.begin(), data.positions.end());
    p.triangles.assign(data.triangles.begin(), data.triangles.end());
    p.simplified = p.triangles;
    p.drawn = p.triangles;
    p.motionGroups.assign(data.motionGroups.begin(), data.motionGroups.end());
    p.indexCount = static_cast<int>(data.triangles.size());
    p.restFaceNormals = vertexNormals(data.positions, data.triangles);
    p.restNormals = data.normals.empty()
                        ? p.restFaceNormals
                        : std::vector<glm::vec3>(data.normals.begin(), data.normals.end());
    p.hasUv = !data.uvs.empty();
    glGenVertexArrays(1, &p.vao);
    glBindVertexArray(p.vao);
    glGenBuffers(1, &p.positionVbo);
    upload(p.positionVbo, floats(data.positions), GL_DYNAMIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glGenBuffers(1, &p.normalVbo);
    upload(p.normalVbo, floats(p.restNormals), GL_DYNAMIC_DRAW);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    if (p.hasUv) {
        glGenBuffers(1, &p.uvVbo);
        upload(p.uvVbo, {reinterpret_cast<const float*>(data.uvs.data()), n * 2}, GL_STATIC_DRAW);
        glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        glEnableVertexAttribArray(2);
    }
    glGenBuffers(1, &p.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<long>(data.triangles.size_bytes()),
                 data.triangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    parts_.push_back(std::move(p));
    return static_cast<int>(parts_.size()) - 1;
}

void MeshRenderer::setPositions(int index, std::span<const glm::vec3> positions) {
    if (index < 0 || index >= partCount())
        throw std::invalid_argument("mesh part " + std::to_string(index) + " does not exist");
    Part& p = parts_[index];
    if (positions.size() != p.restNormals.size())
        throw std::invalid_argument("mesh part " + std::to_string(index) + ": " +
                                    std::to_string(positions.size()) + " positions for " +
                                    std::to_string(p.restNormals.size()) + " vertices");
    if (still_.fbo != 0)
        for (const std::uint32_t v : p.stillVertices)
            if (positions[v] != p.rest[v]) {
                dropStill();  // group 0 moved after all: the picture is no longer true
                break;
            }
    const auto posed = vertexNormals(positions, p.triangles);
    p.normals.resize(posed.size());
    for (std::size_t k = 0; k < posed.size(); ++k) {
        const glm::vec3 turned = p.restNormals[k] + (posed[k] - p.restFaceNormals[k]);
        const float length = glm::length(turned);
        p.normals[k] = length > 1e-12f ? turned / length : p.restNormals[k];
    }
    glBindBuffer(GL_ARRAY_BUFFER, p.positionVbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<long>(positions.size_bytes()),
                    positions.data());
    glBindBuffer(GL_ARRAY_BUFFER, p.normalVbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<long>(p.normals.size() * sizeof(glm::vec3)),
                    p.normals.data());
}

void MeshRenderer::cullOutsideView(const Camera& camera, float aspect, float margin) {
    dropStill();
    const glm::mat4 view = camera.view();
    const float ty = std::tan(camera.fovY / 2.0f), tx = ty * aspect;
    const float ny = std::sqrt(1.0f + ty * ty), nx = std::sqrt(1.0f + tx * tx);
    const float nearZ = camera.nearPlane(), farZ = camera.farPlane();
    // A point's distance outside each side of the view (view space: the eye looks down -z);
    // positive is outside.
    const auto outside = [&](const glm::vec3& world, float d[6]) {
        const glm::vec4 v = view * glm::vec4(world, 1.0f);
        d[0] = (v.x + v.z * tx) / nx;   // right
        d[1] = (-v.x + v.z * tx) / nx;  // left
        d[2] = (v.y + v.z * ty) / ny;   // top
        d[3] = (-v.y + v.z * ty) / ny;  // bottom
        d[4] = v.z + nearZ;             // in front of the near plane
        d[5] = -v.z - farZ;             // beyond the far plane
    };
    const glm::vec3 eye = camera.eye();
    std::vector<std::array<float, 6>> distance;
    std::vector<std::uint32_t> kept;
    for (Part& p : parts_) {
        distance.resize(p.rest.size());
        for (std::size_t k = 0; k < p.rest.size(); ++k) outside(p.rest[k], distance[k].data());
        const bool backCulled = p.closed || !p.material.doubleSided;
        kept.clear();
        const auto& tri = p.simplified;
        for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
            const auto& a = distance[tri[t]];
            const auto& b = distance[tri[t + 1]];
            const auto& c = distance[tri[t + 2]];
            bool out = false;
            for (int side = 0; side < 6 && !out; ++side)
                out = a[side] > margin && b[side] > margin && c[side] > margin;
            if (!out && backCulled && !p.motionGroups.empty() && p.motionGroups[tri[t]] == 0 &&
                p.motionGroups[tri[t + 1]] == 0 && p.motionGroups[tri[t + 2]] == 0) {
                // Counter-clockwise seen from the eye is the front (glFrontFace(GL_CCW)).
                const glm::vec3 &pa = p.rest[tri[t]], &pb = p.rest[tri[t + 1]],
                                &pc = p.rest[tri[t + 2]];
                out = glm::dot(glm::cross(pb - pa, pc - pa), eye - pa) < 0.0f;
            }
            if (!out) kept.insert(kept.end(), {tri[t], tri[t + 1], tri[t + 2]});
        }
        uploadIndices(p, kept);
    }
    glBindVertexArray(0);
}

std::size_t MeshRenderer::simplifyRigid(float maxError) {
    dropStill();
    std::size_t drawn = 0;
    std::vector<std::uint32_t> group, simplified;
    for (Part& p : parts_) {
        p.simplified.clear();
        const auto& tri = p.triangles;
        std::vector<bool> grouped(tri.size() / 3, false);
        if (!p.motionGroups.empty() && maxError >= 0.0f) {
            const auto& g = p.motionGroups;
            const float scale =
                meshopt_simplifyScale(&p.rest[0].x, p.rest.size(), sizeof(glm::vec3));
            for (int id = 0; id < kOwnMotion; ++id) {
                group.clear();
                for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
                    if (g[tri[t]] == id && g[tri[t + 1]] == id && g[tri[t + 2]] == id) {
                        group.insert(group.end(), {tri[t], tri[t + 1], tri[t + 2]});
                        grouped[t / 3] = true;
                    }
                if (group.empty()) continue;
                simplified.resize(group.size());
                const std::size_t n = meshopt_simplify(
                    simplified.data(), group.data(), group.size(), &p.rest[0].x, p.rest.size(),
                    sizeof(glm::vec3), 0, scale > 0.0f ? maxError / scale : 0.0f,
                    meshopt_SimplifyLockBorder, nullptr);
                p.simplified.insert(p.simplified.end(), simplified.begin(),
                                    simplified.begin() + static_cast<long>(n));
            }
        }
        for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
            if (!grouped[t / 3])
                p.simplified.insert(p.simplified.end(), {tri[t], tri[t + 1], tri[t + 2]});
        uploadIndices(p, p.simplified);
        drawn += p.simplified.size() / 3;
    }
    glBindVertexArray(0);
    return drawn;
}

std::size_t MeshRenderer::drawnTriangles() const {
    std::size_t n = 0;
    for (const auto& p : parts_) n += std::size_t(p.indexCount) / 3;
    return n;
}

void MeshRenderer::uploadIndices(Part& p, const std::vector<std::uint32_t>& triangles) {
    glBindVertexArray(p.vao);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.ibo);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0,
                    static_cast<long>(triangles.size() * sizeof(std::uint32_t)), triangles.data());
    p.indexCount = static_cast<int>(triangles.size());
    if (&p.drawn != &triangles) p.drawn = triangles;
}

std::size_t MeshRenderer::keepStill(const Camera& camera, int width, int height,
                                    const MeshDrawOptions& o) {
    dropStill();
    if (width < 1 || height < 1 || width > 8192 || height > 8192 || !o.clear) return 0;
    std::size_t kept = 0;
    std::vector<std::uint8_t> still;
    std::vector<std::uint32_t> first, rest;
    for (Part& p : parts_) {
        if (p.material.alpha == MeshAlpha::Blend || p.motionGroups.empty()) continue;
        // Still: in group 0, and on no triangle with a vertex of another group (its normal
        // would turn with that vertex).
        still.assign(p.rest.size(), 1);
        for (std::size_t k = 0; k < still.size(); ++k)
            if (p.motionGroups[k] != 0) still[k] = 0;
        const auto& tri = p.triangles;
        for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
            if (p.motionGroups[tri[t]] != 0 || p.motionGroups[tri[t + 1]] != 0 ||
                p.motionGroups[tri[t + 2]] != 0)
                still[tri[t]] = still[tri[t + 1]] = still[tri[t + 2]] = 0;
        first.clear();
        rest.clear();
        const auto& d = p.drawn;
        for (std::size_t t = 0; t + 2 < d.size(); t += 3) {
            auto& into = still[d[t]] && still[d[t + 1]] && still[d[t + 2]] ? first : rest;
            into.insert(into.end(), {d[t], d[t + 1], d[t + 2]});
        }
        p.stillCount = static_cast<int>(first.size());
        kept += first.size() / 3;
        p.stillVertices.clear();
        for (std::size_t k = 0; k < still.size(); ++k)
            if (still[k]) p.stillVertices.push_back(static_cast<std::uint32_t>(k));
        first.insert(first.end(), rest.begin(), rest.end());
        uploadIndices(p, first);
    }
    glBindVertexArray(0);
    if (kept == 0) {
        dropStill();
        return 0;
    }
    // The picture: drawn as draw() would, the still triangles alone.
    int previousDraw = 0, previousRead = 0, viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
    glGetIntegerv(GL_VIEWPORT, viewport);
    StillPicture& s = still_;
    glGenFramebuffers(1, &s.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
    const auto attach = [&](unsigned attachment, unsigned format) {
        unsigned buffer = 0;
        glGenRenderbuffers(1, &buffer);
        glBindRenderbuffer(GL_RENDERBUFFER, buffer);
        glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, buffer);
        return buffer;
    };
    s.colour = attach(GL_COLOR_ATTACHMENT0, GL_RGBA8);
    s.depth = attach(GL_DEPTH_STENCIL_ATTACHMENT, GL_DEPTH24_STENCIL8);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (complete) {
        const float aspect = float(width) / float(height);
        s.width = width;
        s.height = height;
        s.view = camera.view();
        s.projection = camera.projection(aspect);
        s.background = o.background;
        glViewport(0, 0, width, height);
        beginFrame(camera, aspect, o.clear, o.background);
        drawSolid(false, true);
        endFrame();
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<unsigned>(previousDraw));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned>(previousRead));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    if (!complete) {
        dropStill();
        return 0;
    }
    return kept;
}

std::size_t MeshRenderer::stillTriangles() const {
    if (still_.fbo == 0) return 0;
    std::size_t n = 0;
    for (const auto& p : parts_) n += std::size_t(p.stillCount) / 3;
    return n;
}

void MeshRenderer::dropStill() {
    if (still_.fbo == 0) return;
    glDeleteFramebuffers(1, &still_.fbo);
    const unsigned buffers[] = {still_.colour, still_.depth};
    glDeleteRenderbuffers(2, buffers);
    still_ = {};
    for (auto& p : parts_) {
        p.stillCount = 0;
        p.stillVertices.clear();
    }
}

bool MeshRenderer::startFromStill(const glm::mat4& view, const glm::mat4& projection, int width,
                                  int height, const MeshDrawOptions& o) {
    const StillPicture& s = still_;
    if (s.fbo == 0 || !o.clear || s.width != width || s.height != height || s.view != view ||
        s.projection != projection || s.background != o.background)
        return false;
    int samples = 0, read = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);  // of the bound draw framebuffer
    if (samples != 0) return false;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    for (int k = 0; k < 16 && glGetError() != GL_NO_ERROR; ++k) {
    }
    // Same size, same formats, no scaling: Mesa copies the memory as it is, but only of whole
    // buffers: depth without its stencil (unused) goes through a shader, 20 times slower.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.fbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned>(read));
    return glGetError() == GL_NO_ERROR;  // another depth format: drawn in full instead
}

void MeshRenderer::drawPart(const Part& p, int first, int count) {
    const MeshMaterial& m = p.material;
    if (count <= 0) return;
    const bool twoSided = m.doubleSided && !p.closed;
    if (twoSided)
        glDisable(GL_CULL_FACE);
    else
        glEnable(GL_CULL_FACE);
    const unsigned program = programs_[(m.alpha == MeshAlpha::Mask ? 2 : 0) + (twoSided ? 0 : 1)];
    glUseProgram(program);
    glUniform4fv(glGetUniformLocation(program, "uBaseColour"), 1, glm::value_ptr(m.baseColour));
    const bool textured = m.texture >= 0 && p.hasUv;
    glUniform1i(glGetUniformLocation(program, "uTextured"), textured ? 1 : 0);
    glUniform1f(glGetUniformLocation(program, "uCutoff"), m.alphaCutoff);
    glUniformMatrix3fv(glGetUniformLocation(program, "uUvTransform"), 1, GL_FALSE,
                       glm::value_ptr(m.uvTransform));
    if (textured) glBindTexture(GL_TEXTURE_2D, textures_[m.texture]);
    glBindVertexArray(p.vao);
    if (!p.hasUv) glVertexAttrib2f(2, 0.0f, 0.0f);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::uintptr_t(first) * sizeof(std::uint32_t)));
}

void MeshRenderer::drawSolid(bool movingOnly, bool stillOnly) {
    const auto drawRange = [&](const Part& p) {
        const int first = movingOnly ? p.stillCount : 0;
        const int end = stillOnly ? p.stillCount : p.indexCount;
        drawPart(p, first, end - first);
    };
    // Closed parts first (a head's skin): what lies inside them (teeth, eyes, the mouth's
    // inside) then fails the depth test before it is shaded.
    for (const auto& p : parts_)
        if (p.material.alpha == MeshAlpha::Opaque && p.closed) drawRange(p);
    for (const auto& p : parts_)
        if (p.material.alpha != MeshAlpha::Blend &&
            !(p.material.alpha == MeshAlpha::Opaque && p.closed))
            drawRange(p);
}

void MeshRenderer::beginFrame(const Camera& camera, float aspect, bool clear,
                              const glm::vec3& background) {
    beginDraw(clear, background);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    for (const unsigned program : programs_) {
        setCameraUniforms(program, camera, aspect);
        glUniform1i(glGetUniformLocation(program, "uTexture"), 0);
    }
    glActiveTexture(GL_TEXTURE0);
}

void MeshRenderer::endFrame() {
    glDisable(GL_CULL_FACE);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void MeshRenderer::draw(const Camera& camera, int width, int height, const MeshDrawOptions& o) {
    const float aspect = height > 0 ? float(width) / float(height) : 1.0f;
    const bool fromStill =
        still_.fbo != 0 &&
        startFromStill(camera.view(), camera.projection(aspect), width, height, o);
    beginFrame(camera, aspect, o.clear && !fromStill, o.background);
    drawSolid(fromStill, false);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const auto& p : parts_)
        if (p.material.alpha == MeshAlpha::Blend) drawPart(p, 0, p.indexCount);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    endFrame();
}

}  // namespace articula::render
