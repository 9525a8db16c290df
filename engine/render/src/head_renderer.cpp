#include "articula/render/head_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "articula/head/head_material.hpp"
#include "articula/render/gl.hpp"
#include "gl_program.hpp"

namespace articula::render {
namespace {

const char* kSurfaceVs = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 3) in float aOverlay;
uniform mat4 uView, uProj;
uniform int uSu, uSv;  // the sampling: vertex a + su*b is at u = a/su, v = b/(sv-1)
out vec3 vPos, vNormal, vHeat;
out vec2 vUV;       // (u, v) of the surface
out float vUShift;  // fract(u + 0.5): continuous across the seam where u jumps 1 -> 0
out float vOverlay;
// The heat map's colour (linear, gamma 2), per vertex: the fragment shader only blends it.
vec3 heat(float t) {
    vec3 c = clamp(vec3(1.5 * t, 1.5 * t - 0.5, 0.6 - 1.2 * t) + vec3(0.0, 0.0, 0.3 * t), 0.0, 1.0);
    return c * c;
}
void main() {
    vec4 p = uView * vec4(aPos, 1.0);
    vPos = p.xyz;
    vNormal = mat3(uView) * aNormal;
    int a = gl_VertexID % uSu, b = gl_VertexID / uSu;
    vUV = vec2(float(a) / float(uSu), float(b) / float(max(uSv - 1, 1)));
    vUShift = fract(vUV.x + 0.5);
    vOverlay = aOverlay;
    vHeat = heat(aOverlay);
    gl_Position = uProj * p;
})";

// Skin: a warm key light from the upper left, a cool fill, a rim from behind, soft
// specular; the mouth interior (dark albedo) gets no specular. Shading is linear with a
// gamma of 2 (albedo squared once on upload, sqrt on output) and the specular power is
// repeated squaring: llvmpipe pays for every pow in every pixel (measured: ~2 ms a frame).
// The albedo is a texture over (u, v), finer than any tessellation, so that the eyes and lips
// keep their shape however coarse the mesh: u is taken from whichever of u and u + 1/2 varies
// less across the pixel (the other jumps by 1 at its seam; the texture repeats in u).
const char* kSurfaceFs = R"(#version 330 core
in vec3 vPos, vNormal, vHeat;
in vec2 vUV;
in float vUShift, vOverlay;
uniform float uOverlayOn, uAlpha;
uniform sampler2D uAlbedo;
uniform vec2 uAlbedoScale, uAlbedoOffset;  // (u, v) -> texture coordinates of texel centres
out vec4 fragColour;
void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(-vPos);
    float u = fwidth(vUV.x) <= fwidth(vUShift) ? vUV.x : vUShift - 0.5;
    vec3 display = texture(uAlbedo, vec2(u, vUV.y) * uAlbedoScale + uAlbedoOffset).rgb;
    vec3 albedo = display * display;
    vec3 keyDir = normalize(vec3(-0.5, 0.6, 0.65));
    vec3 fillDir = normalize(vec3(0.7, 0.1, 0.5));
    vec3 rimDir = normalize(vec3(0.0, 0.4, -1.0));
    float key = max(dot(n, keyDir), 0.0);
    float fill = max(dot(n, fillDir), 0.0);
    float facing = 1.0 - max(dot(n, v), 0.0);
    float rim = facing * facing * facing * max(dot(n, rimDir) + 0.6, 0.0);
    float interior = 1.0 - smoothstep(0.02, 0.12, dot(albedo, vec3(0.33)));
    vec3 h = normalize(keyDir + v);
    float s8 = max(dot(n, h), 0.0);
    s8 *= s8;
    s8 *= s8;
    s8 *= s8;
    float spec = s8 * s8 * s8 * s8 * s8 * 0.18 * (1.0 - interior);  // power 40
    vec3 c = albedo * (0.16 + 1.05 * key * vec3(1.0, 0.96, 0.9) + 0.35 * fill * vec3(0.8, 0.87, 1.0))
           + spec * vec3(1.0) + rim * 0.25 * vec3(0.9, 0.95, 1.0) * (1.0 - interior);
    if (uOverlayOn > 0.5 && vOverlay > 0.002) c = mix(c, vHeat, 0.65);
    fragColour = vec4(sqrt(c), uAlpha);
})";

const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aColour;
layout(location = 2) in float aSize;
uniform mat4 uView, uProj;
uniform float uDepthBias;
out vec3 vColour;
void main() {
    vColour = aColour;
    gl_Position = uProj * uView * vec4(aPos, 1.0);
    gl_Position.z -= uDepthBias * gl_Position.w;  // draw over the surface it lies on
    gl_PointSize = aSize;
})";

const char* kLineFs = R"(#version 330 core
in vec3 vColour;
uniform float uRound;
out vec4 fragColour;
void main() {
    if (uRound > 0.5 && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
    fragColour = vec4(vColour, 1.0);
})";

}  // namespace

HeadRenderer::HeadRenderer() {
    if (!glGetString(GL_VERSION))
        throw std::runtime_error("no current OpenGL context for the head renderer");
    program_ = linkProgram(kSurfaceVs, kSurfaceFs);
    lineProgram_ = linkProgram(kLineVs, kLineFs);
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glGenTextures(1, &albedoTexture_);
    const HeadColours skin;
    setAlbedo(skin.skin, 1, 1);  // all skin until a head's colours come
    glGenBuffers(1, &overlayVbo_);
    glBindBuffer(GL_ARRAY_BUFFER, overlayVbo_);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    glVertexAttrib1f(3, 0.0f);
    glGenBuffers(1, &ibo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);

    auto makeLineVao = [](unsigned& vao, unsigned& vbo) {
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        glGenBuffers(1, &vbo);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                              reinterpret_cast<void*>(3 * sizeof(float)));
        glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                              reinterpret_cast<void*>(6 * sizeof(float)));
        for (int a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
    };
    makeLineVao(netVao_, netVbo_);
    glGenBuffers(1, &netIbo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, netIbo_);
    makeLineVao(markerVao_, markerVbo_);
    glBindVertexArray(0);
}

HeadRenderer::~HeadRenderer() {
    const unsigned buffers[] = {vbo_, overlayVbo_, ibo_, netVbo_, netIbo_, markerVbo_};
    glDeleteBuffers(6, buffers);
    glDeleteTextures(1, &albedoTexture_);
    const unsigned arrays[] = {vao_, netVao_, markerVao_};
    glDeleteVertexArrays(3, arrays);
    glDeleteProgram(program_);
    glDeleteProgram(lineProgram_);
}

void HeadRenderer::setTopology(std::span<const std::uint32_t> indices, int su, int sv) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size_bytes(), indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    indexCount_ = static_cast<int>(indices.size());
    vertexCount_ = su * sv;
    su_ = su;
    sv_ = sv;
}

void HeadRenderer::setVertices(std::span<const float> positionNormal) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    // Same size as before: overwrite in place. A new glBufferData every frame makes llvmpipe
    // allocate (and page-fault in) a fresh buffer each time.
    const auto bytes = static_cast<long>(positionNormal.size_bytes());
    if (bytes == vertexBytes_) {
        glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, positionNormal.data());
    } else {
        glBufferData(GL_ARRAY_BUFFER, bytes, positionNormal.data(), GL_DYNAMIC_DRAW);
        vertexBytes_ = bytes;
    }
}

void HeadRenderer::setAlbedo(std::span<const float> rgb, int width, int height) {
    if (width < 1 || height < 1 || rgb.size() != std::size_t(width) * height * 3)
        throw std::invalid_argument("albedo texture: " + std::to_string(rgb.size()) +
                                    " floats for " + std::to_string(width) + "x" +
                                    std::to_string(height) + " texels");
    std::vector<std::uint8_t> bytes(rgb.size());
    for (std::size_t k = 0; k < rgb.size(); ++k)
        bytes[k] = std::uint8_t(std::lround(std::clamp(rgb[k], 0.0f, 1.0f) * 255.0f));
    glBindTexture(GL_TEXTURE_2D, albedoTexture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 bytes.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    // Texel (a, b) holds the colour at u = a/width, v = b/(height-1) (a Tessellator's samples):
    // its centre is at ((a + 0.5)/width, (b + 0.5)/height).
    albedoScale_[0] = 1.0f;
    albedoOffset_[0] = 0.5f / float(width);
    albedoScale_[1] = height > 1 ? float(height - 1) / float(height) : 0.0f;
    albedoOffset_[1] = 0.5f / float(height);
}

void HeadRenderer::setOverlay(std::span<const float> weights) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, overlayVbo_);
    glBufferData(GL_ARRAY_BUFFER, weights.size_bytes(), weights.data(), GL_DYNAMIC_DRAW);
    if (weights.empty())
        glDisableVertexAttribArray(3);
    else
        glEnableVertexAttribArray(3);
    glBindVertexArray(0);
}

void HeadRenderer::setControlNet(std::span<const glm::dvec3> net, int nu, int nv) {
    std::vector<float> vertices;
    vertices.reserve(net.size() * 7);
    for (const auto& p : net)
        vertices.insert(vertices.end(), {float(p.x), float(p.y), float(p.z), 0, 0, 0, 4.0f});
    glBindVertexArray(netVao_);
    glBindBuffer(GL_ARRAY_BUFFER, netVbo_);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(),
                 GL_DYNAMIC_DRAW);
    if (nu != netNu_ || nv != netNv_) {  // the lines only change with the net's size
        std::vector<std::uint32_t> lines;
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                const std::uint32_t k = i + nu * j;
                lines.insert(lines.end(), {k, std::uint32_t((i + 1) % nu + nu * j)});
                if (j + 1 < nv) lines.insert(lines.end(), {k, std::uint32_t(k + nu)});
            }
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, netIbo_);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, lines.size() * sizeof(std::uint32_t), lines.data(),
                     GL_STATIC_DRAW);
        netIndexCount_ = static_cast<int>(lines.size());
        netNu_ = nu;
        netNv_ = nv;
    }
    glBindVertexArray(0);
}

void HeadRenderer::setMarkers(std::span<const Marker> markers) {
    std::vector<float> vertices;
    for (const auto& m : markers)
        vertices.insert(vertices.end(), {m.position.x, m.position.y, m.position.z, m.colour.r,
                                         m.colour.g, m.colour.b, m.size});
    glBindBuffer(GL_ARRAY_BUFFER, markerVbo_);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(),
                 GL_DYNAMIC_DRAW);
    markerCount_ = static_cast<int>(markers.size());
}

void HeadRenderer::draw(const Camera& camera, int width, int height, const DrawOptions& o) {
    const float aspect = height > 0 ? float(width) / float(height) : 1.0f;
    beginDraw(o.clear, o.background);
    glEnable(GL_PROGRAM_POINT_SIZE);
    if (o.surface && indexCount_ > 0) {
        if (o.cullBackFaces) {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
            glFrontFace(GL_CCW);
        }
        setCameraUniforms(program_, camera, aspect);
        glUniform1f(glGetUniformLocation(program_, "uOverlayOn"), o.overlay ? 1.0f : 0.0f);
        glUniform1f(glGetUniformLocation(program_, "uAlpha"), o.surfaceAlpha);
        glUniform1i(glGetUniformLocation(program_, "uSu"), su_);
        glUniform1i(glGetUniformLocation(program_, "uSv"), sv_);
        glUniform1i(glGetUniformLocation(program_, "uAlbedo"), 0);
        glUniform2fv(glGetUniformLocation(program_, "uAlbedoScale"), 1, albedoScale_);
        glUniform2fv(glGetUniformLocation(program_, "uAlbedoOffset"), 1, albedoOffset_);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, albedoTexture_);
        if (o.surfaceAlpha < 1.0f) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }
        glBindVertexArray(vao_);
        glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    if (o.controlNet && netIndexCount_ > 0) {
        setCameraUniforms(lineProgram_, camera, aspect);
        glUniform1f(glGetUniformLocation(lineProgram_, "uRound"), 0.0f);
        glUniform1f(glGetUniformLocation(lineProgram_, "uDepthBias"), kNetDepthBias);
        glBindVertexArray(netVao_);
        glDisableVertexAttribArray(1);  // one colour for every line: the constant attribute
        glVertexAttrib3f(1, o.netColour.r, o.netColour.g, o.netColour.b);
        glDrawElements(GL_LINES, netIndexCount_, GL_UNSIGNED_INT, nullptr);
        glEnableVertexAttribArray(1);
    }
    if (o.markers && markerCount_ > 0) {
        setCameraUniforms(lineProgram_, camera, aspect);
        glUniform1f(glGetUniformLocation(lineProgram_, "uRound"), 1.0f);
        glUniform1f(glGetUniformLocation(lineProgram_, "uDepthBias"), kNetDepthBias);
        glDisable(GL_DEPTH_TEST);
        glBindVertexArray(markerVao_);
        glDrawArrays(GL_POINTS, 0, markerCount_);
        glEnable(GL_DEPTH_TEST);
    }
    glBindVertexArray(0);
}

}  // namespace articula::render
