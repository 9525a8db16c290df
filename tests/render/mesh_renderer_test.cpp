// A character's own mesh drawn offscreen: the texture lands the way glTF's UVs mean it (v = 0
// at the image's top), KHR_texture_transform moves it, new positions move the picture, masked
// texels are cut out, the normals follow a moved mesh, and the video loop hands over every
// frame. Images are real llvmpipe renders, looked at pixel by pixel.
#include "articula/render/mesh_renderer.hpp"

#include <gtest/gtest.h>
#include <webp/encode.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>

#include "articula/render/framebuffer.hpp"
#include "articula/render/image.hpp"
#include "articula/render/mesh_video.hpp"
#include "articula/render/offscreen_context.hpp"
#include "articula/render/texture_decode.hpp"

namespace articula::render {
namespace {

class MeshRendering : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { unsetenv("DISPLAY"); }
};

// A unit square in the z = 0 plane facing +z, corners (-1,-1)..(1,1), UV (0,0) top-left.
struct Quad {
    std::vector<glm::vec3> positions{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    std::vector<glm::vec2> uvs{{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    std::vector<std::uint32_t> triangles{0, 1, 2, 0, 2, 3};
};

// Four texels: red top-left, green top-right, blue bottom-left, white bottom-right.
MeshTexture quadrants() {
    MeshTexture t;
    t.width = t.height = 2;
    t.rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    return t;
}

Camera facing(float distance = 4.0f) {
    Camera c;
    c.target = {0, 0, 0};
    c.distance = distance;
    return c;
}

// The strongest channel of a pixel (0 red, 1 green, 2 blue), or 3 when they are close (grey).
int dominant(const Image& image, int x, int y) {
    const auto* p = image.pixel(x, y);
    const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
    if (hi - lo < 40) return 3;
    return p[0] == hi ? 0 : p[1] == hi ? 1 : 2;
}

Image drawQuad(MeshMaterial material, const std::vector<glm::vec3>* moved = nullptr) {
    auto context = OffscreenContext::create();
    Framebuffer fb(64, 64, 0);
    MeshRenderer r;
    material.texture = r.addTexture(quadrants());
    Quad q;
    const int part = r.addPart({q.positions, {}, q.uvs, q.triangles, material});
    if (moved) r.setPositions(part, *moved);
    fb.bind();
    r.draw(facing(), 64, 64, {.background = {0, 0, 0}});
    return fb.read();
}

TEST(MeshNormals, AreAreaWeightedAndUnit) {
    const std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    // Two triangles sharing vertex 0: one in z = 0 (normal +z, area 0.5), one in y = 0 facing -y.
    const std::vector<std::uint32_t> t{0, 1, 2, 0, 1, 3};
    const auto n = vertexNormals(p, t);
    EXPECT_NEAR(n[2].z, 1.0f, 1e-6f);
    EXPECT_NEAR(n[3].y, -1.0f, 1e-6f);
    EXPECT_NEAR(n[0].z, std::sqrt(0.5f), 1e-6f);  // equal areas: the bisector
    EXPECT_NEAR(n[0].y, -std::sqrt(0.5f), 1e-6f);
    const auto lone = vertexNormals(std::vector<glm::vec3>{{0, 0, 0}}, {});
    EXPECT_EQ(lone[0], glm::vec3(0.0f));
}

TEST_F(MeshRendering, TheTextureLandsAsGltfUvsMeanIt) {
    const Image image = drawQuad({});
    // The quad covers the middle of the picture; its top-left quarter is the texture's
    // top-left texel (red), and so on.
    EXPECT_EQ(dominant(image, 26, 26), 0) << "top-left";
    EXPECT_EQ(dominant(image, 38, 26), 1) << "top-right";
    EXPECT_EQ(dominant(image, 26, 38), 2) << "bottom-left";
    EXPECT_EQ(dominant(image, 38, 38), 3) << "bottom-right";
    EXPECT_EQ(image.pixel(2, 2)[0], 0) << "background outside the quad";
}

TEST_F(MeshRendering, AFarTextureIsItsMeanNotItsTexels) {
    // A checkerboard of single texels drawn 8 times smaller than its texels: the mipmaps
    // (made on the CPU) average it to the grey a uniform mid-grey texture gives.
    const auto drawnWith = [](std::uint8_t (*texel)(int, int)) {
        auto context = OffscreenContext::create();
        Framebuffer fb(64, 64, 0);
        MeshRenderer r;
        MeshTexture t;
        t.width = 96;  // not a power of two: the last level is 1x1 all the same
        t.height = 64;
        for (int y = 0; y < t.height; ++y)
            for (int x = 0; x < t.width; ++x)
                for (int c = 0; c < 4; ++c) t.rgba.push_back(c == 3 ? 255 : texel(x, y));
        MeshMaterial m;
        m.texture = r.addTexture(t);
        Quad q;
        r.addPart({q.positions, {}, q.uvs, q.triangles, m});
        fb.bind();
        r.draw(facing(40.0f), 64, 64, {.background = {0, 0, 0}});
        return fb.read();
    };
    const Image board = drawnWith([](int x, int y) { return std::uint8_t((x + y) % 2 ? 255 : 0); });
    const Image grey = drawnWith([](int, int) { return std::uint8_t(128); });
    const auto* b = board.pixel(32, 32);
    const auto* g = grey.pixel(32, 32);
    EXPECT_GT(int(g[1]), 40) << "the quad is drawn there";
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(int(b[c]), int(g[c]), 12) << "channel " << c;
}

TEST_F(MeshRendering, TheTextureTransformShiftsTheImage) {
    MeshMaterial m;
    // KHR_texture_transform's offset by half the image in u: left and right swap.
    m.uvTransform = glm::mat3(1, 0, 0, 0, 1, 0, 0.5f, 0, 1);
    const Image image = drawQuad(m);
    EXPECT_EQ(dominant(image, 26, 26), 1);
    EXPECT_EQ(dominant(image, 38, 26), 0);
}

TEST_F(MeshRendering, NewPositionsMoveThePicture) {
    Quad q;
    auto moved = q.positions;
    for (auto& p : moved) p.x += 3.0f;  // off to the right, out of the middle
    const Image image = drawQuad({}, &moved);
    EXPECT_EQ(image.pixel(26, 26)[0], 0) << "nothing left where the quad was";
    EXPECT_THROW(
        {
            auto context = OffscreenContext::create();
            MeshRenderer r;
            const int part = r.addPart({q.positions, {}, {}, q.triangles, {}});
            r.setPositions(part, std::vector<glm::vec3>(3));
        },
        std::invalid_argument);
}

TEST_F(MeshRendering, MaskedTexelsAreCutOut) {
    auto context = OffscreenContext::create();
    Framebuffer fb(64, 64, 0);
    MeshRenderer r;
    MeshTexture t = quadrants();
    t.rgba[3] = 0;  // the red texel is transparent
    MeshMaterial m;
    m.texture = r.addTexture(t);
    m.alpha = MeshAlpha::Mask;
    Quad q;
    r.addPart({q.positions, {}, q.uvs, q.triangles, m});
    fb.bind();
    r.draw(facing(), 64, 64, {.background = {0, 0, 0}});
    const Image image = fb.read();
    EXPECT_EQ(image.pixel(12, 12)[0], 0) << "the transparent texel shows the background";
    EXPECT_EQ(dominant(image, 38, 26), 1);
}

TEST_F(MeshRendering, ShadingTurnsWithTheSurface) {
    // Tilting the quad away from the key light (upper left) darkens it: the normals moved.
    const Image flat = drawQuad({});
    Quad q;
    auto tilted = q.positions;
    for (auto& p : tilted) p.z = -0.8f * p.x;  // the right side goes back: faces the key less
    const Image turned = drawQuad({}, &tilted);
    int flatSum = 0, turnedSum = 0;
    for (int c = 0; c < 3; ++c) {
        flatSum += flat.pixel(38, 38)[c];
        turnedSum += turned.pixel(38, 38)[c];
    }
    EXPECT_LT(turnedSum, flatSum - 30);
}

TEST_F(MeshRendering, CullingLeavesOutOnlyWhatCannotBeSeen) {
    auto context = OffscreenContext::create();
    Framebuffer fb(64, 64, 0);
    MeshRenderer r;
    MeshMaterial m;
    m.texture = r.addTexture(quadrants());
    Quad q;
    r.addPart({q.positions, {}, q.uvs, q.triangles, m});
    // A quad much larger than the view, every corner outside it but on different sides: it
    // covers the whole picture and must stay.
    Quad big;
    for (auto& p : big.positions) p = p * 50.0f - glm::vec3(0, 0, 1);
    r.addPart({big.positions, {}, big.uvs, big.triangles, m});
    fb.bind();
    r.draw(facing(), 64, 64, {.background = {0, 0, 0}});
    const Image all = fb.read();
    r.cullOutsideView(facing(), 1.0f, 0.0f);
    fb.bind();
    r.draw(facing(), 64, 64, {.background = {0, 0, 0}});
    EXPECT_EQ(fb.read().rgb, all.rgb) << "nothing in view was left out";
    // Seen from elsewhere, the small quad is out of view: left out, unless the margin reaches it.
    Camera away = facing();
    away.target = {6.0f, 0.0f, 0.0f};
    r.cullOutsideView(away, 1.0f, 0.0f);
    fb.bind();
    r.draw(facing(), 64, 64, {.background = {0, 0, 0}});
    const Image culled = fb.read();
    EXPECT_NE(dominant(culled, 26, 26), 0) << "the small quad was culled: the big one shows";
    r.cullOutsideView(away, 1.0f, 10.0f);
    fb.bind();
    r.draw(facing(), 64, 64, {.background = {0, 0, 0}});
    EXPECT_EQ(fb.read().rgb, all.rgb) << "a margin wide enough keeps it";
}

// A unit sphere of rings x segments quads (the seam's and the poles' vertices repeated, as a
// file's UV seams are), every triangle wound counter-clockwise seen from outside.
struct Sphere {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> triangles;
    explicit Sphere(int rings = 48, int segments = 96) {
        for (int i = 0; i <= rings; ++i)
            for (int j = 0; j <= segments; ++j) {
                const float t = 3.14159265f * float(i) / float(rings);
                const float f = 2.0f * 3.14159265f * float(j) / float(segments);
                positions.push_back(
                    {std::sin(t) * std::cos(f), std::cos(t), std::sin(t) * std::sin(f)});
            }
        const auto at = [&](int i, int j) { return std::uint32_t(i * (segments + 1) + j); };
        for (int i = 0; i < rings; ++i)
            for (int j = 0; j < segments; ++j)
                for (const auto& tri : {std::array{at(i, j), at(i + 1, j), at(i + 1, j + 1)},
                                        std::array{at(i, j), at(i + 1, j + 1), at(i, j + 1)}}) {
                    const glm::vec3 &a = positions[tri[0]], &b = positions[tri[1]],
                                    &c = positions[tri[2]];
                    if (glm::length(glm::cross(b - a, c - a)) < 1e-9f) continue;  // at a pole
                    const bool outward = glm::dot(glm::cross(b - a, c - a), a + b + c) > 0.0f;
                    triangles.insert(triangles.end(), {tri[0], outward ? tri[1] : tri[2],
                                                       outward ? tri[2] : tri[1]});
                }
    }
};

// Pixels whose colour differs by more than 24 of 255 in a channel.
std::size_t differing(const Image& a, const Image& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 2 < a.rgb.size(); i += 3)
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])) > 24) {
                ++n;
                break;
            }
    return n;
}

TEST_F(MeshRendering, WhatStandsStillIsDrawnSimplifiedAndLooksTheSame) {
    auto context = OffscreenContext::create();
    Framebuffer fb(128, 128, 0);
    const Sphere sphere;
    const std::size_t all = sphere.triangles.size() / 3;
    const Camera camera = facing(5.0f);  // the sphere ~45 pixels in radius
    const auto drawn = [&](MeshRenderer& r) {
        fb.bind();
        r.draw(camera, 128, 128, {.background = {0, 0, 0}});
        return fb.read();
    };
    MeshMaterial m;
    m.baseColour = {0.9f, 0.7f, 0.6f, 1.0f};
    // Still: far fewer triangles within a pixel's error, the picture all but the same.
    const std::vector<std::uint8_t> still(sphere.positions.size(), 0);
    MeshRenderer r;
    r.addPart({sphere.positions, {}, {}, sphere.triangles, m, true, still});
    const Image full = drawn(r);
    const float pixel = pixelSize(camera, 128);
    const std::size_t simplified = r.simplifyRigid(0.5f * pixel);
    EXPECT_LT(simplified, all / 2) << "of " << all;
    EXPECT_GT(simplified, 0u);
    EXPECT_LT(differing(drawn(r), full), 128u * 128u / 100u) << "under 1 % of the pixels";
    // The back half of a closed still part never shows: culled, the picture unchanged.
    EXPECT_EQ(r.simplifyRigid(-1.0f), all) << "a negative error: the part's own triangles";
    r.cullOutsideView(camera, 1.0f, 0.0f);
    EXPECT_LT(r.drawnTriangles(), all * 6 / 10);
    EXPECT_EQ(differing(drawn(r), full), 0u);

    // Moving on its own: nothing simplified, nothing culled for facing away.
    MeshRenderer own;
    const std::vector<std::uint8_t> bends(sphere.positions.size(), kOwnMotion);
    own.addPart({sphere.positions, {}, {}, sphere.triangles, m, true, bends});
    EXPECT_EQ(own.simplifyRigid(10.0f * pixel), all);
    own.cullOutsideView(camera, 1.0f, 0.0f);
    EXPECT_EQ(own.drawnTriangles(), all);

    // A moving cap facing the camera, the rest still: the still part is simplified up to the
    // seam, which keeps its vertices, so the cap, pushed out, leaves no crack (no background
    // shows inside the outline: the sphere's back faces are culled).
    std::vector<std::uint8_t> half(sphere.positions.size(), 0);
    for (std::size_t k = 0; k < half.size(); ++k)
        if (sphere.positions[k].z > 0.5f) half[k] = kOwnMotion;
    MeshRenderer mixed;
    const int part = mixed.addPart({sphere.positions, {}, {}, sphere.triangles, m, true, half});
    const std::size_t kept = mixed.simplifyRigid(20.0f * pixel);  // coarse: a torn seam would show
    EXPECT_LT(kept, all * 8 / 10);
    std::size_t touching = 0;
    for (std::size_t t = 0; t < sphere.triangles.size(); t += 3)
        if (half[sphere.triangles[t]] || half[sphere.triangles[t + 1]] ||
            half[sphere.triangles[t + 2]])
            ++touching;
    EXPECT_GT(kept, touching) << "every triangle touching a moving vertex is drawn as it is";
    auto pushed = sphere.positions;
    for (std::size_t k = 0; k < pushed.size(); ++k)
        if (half[k]) pushed[k] *= 1.0f + 0.2f * (pushed[k].z - 0.5f);
    mixed.setPositions(part, pushed);
    const Image moved = drawn(mixed);
    std::size_t holes = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const float dx = float(x) - 63.5f, dy = float(y) - 63.5f;
            const auto* p = moved.pixel(x, y);
            if (dx * dx + dy * dy < 30.0f * 30.0f && p[0] + p[1] + p[2] == 0) ++holes;
        }
    EXPECT_EQ(holes, 0u);
    EXPECT_THROW(
        mixed.addPart(
            {sphere.positions, {}, {}, sphere.triangles, m, true, std::vector<std::uint8_t>(3, 0)}),
        std::invalid_argument);
}

TEST_F(MeshRendering, WhatNeverChangesIsDrawnOnceAndThePictureStaysTheSame) {
    auto context = OffscreenContext::create();
    Framebuffer fb(128, 128, 0);
    const Sphere sphere;
    const Camera camera = facing(5.0f);
    MeshMaterial m;
    m.baseColour = {0.9f, 0.7f, 0.6f, 1.0f};
    // A cap facing the camera moves; the rest of the sphere stands still.
    std::vector<std::uint8_t> cap(sphere.positions.size(), 0);
    for (std::size_t k = 0; k < cap.size(); ++k)
        if (sphere.positions[k].z > 0.5f) cap[k] = kOwnMotion;
    MeshRenderer each, once;
    for (MeshRenderer* r : {&each, &once})
        r->addPart({sphere.positions, {}, {}, sphere.triangles, m, false, cap});
    const auto drawn = [&](MeshRenderer& r, const Camera& c) {
        fb.bind();
        r.draw(c, 128, 128, {.background = {0, 0, 0}});
        return fb.read();
    };
    const std::size_t kept = once.keepStill(camera, 128, 128, {.background = {0, 0, 0}});
    EXPECT_GT(kept, 0u);
    EXPECT_LT(kept, once.drawnTriangles());
    EXPECT_EQ(once.stillTriangles(), kept);
    const Image rest = drawn(each, camera);
    EXPECT_EQ(drawn(once, camera).rgb, rest.rgb) << "at rest";
    // The cap pulled aside: the still triangles around it turn their shading with it, so they
    // are not in the picture; the frame is the one drawn in full.
    auto pushed = sphere.positions;
    for (std::size_t k = 0; k < pushed.size(); ++k)
        if (cap[k]) pushed[k] += glm::vec3(0.6f, 0.3f, 0.0f) * (pushed[k].z - 0.5f);
    each.setPositions(0, pushed);
    once.setPositions(0, pushed);
    const Image moved = drawn(each, camera);
    EXPECT_GT(differing(moved, rest), 50u) << "the cap moved";
    EXPECT_EQ(drawn(once, camera).rgb, moved.rgb) << "the cap pulled aside";
    // Another camera, or a multisampled target: every triangle is drawn.
    Camera other = camera;
    other.yaw += 0.4f;
    EXPECT_EQ(drawn(once, other).rgb, drawn(each, other).rgb);
    {
        Framebuffer ms(128, 128, 4);
        ms.bind();
        once.draw(camera, 128, 128, {.background = {0, 0, 0}});
        const Image a = ms.read();
        ms.bind();
        each.draw(camera, 128, 128, {.background = {0, 0, 0}});
        EXPECT_EQ(a.rgb, ms.read().rgb);
    }
    // A still vertex that moves after all (the groups were wrong): the picture is dropped.
    auto wrong = pushed;
    for (std::size_t k = 0; k < wrong.size(); ++k)
        if (!cap[k] && sphere.positions[k].y > 0.6f) wrong[k].x += 0.3f;
    each.setPositions(0, wrong);
    once.setPositions(0, wrong);
    EXPECT_EQ(once.stillTriangles(), 0u);
    EXPECT_EQ(drawn(once, camera).rgb, drawn(each, camera).rgb) << "a still vertex moved";
    // Nothing still, nothing kept.
    MeshRenderer own;
    own.addPart({sphere.positions,
                 {},
                 {},
                 sphere.triangles,
                 m,
                 false,
                 std::vector<std::uint8_t>(sphere.positions.size(), kOwnMotion)});
    EXPECT_EQ(own.keepStill(camera, 128, 128), 0u);
}

TEST_F(MeshRendering, BadPartsAreRefused) {
    auto context = OffscreenContext::create();
    MeshRenderer r;
    Quad q;
    const std::vector<std::uint32_t> outOfRange{0, 1, 4};
    EXPECT_THROW(r.addPart({q.positions, {}, {}, outOfRange, {}}), std::invalid_argument);
    MeshMaterial m;
    m.texture = 0;  // none added
    EXPECT_THROW(r.addPart({q.positions, {}, {}, q.triangles, m}), std::invalid_argument);
    EXPECT_THROW(r.addTexture({2, 2, std::vector<std::uint8_t>(3)}), std::invalid_argument);
}

TEST(TextureDecode, PngAndWebpReadBackTexelForTexel) {
    Image rgb(3, 2);
    for (std::size_t k = 0; k < rgb.rgb.size(); ++k) rgb.rgb[k] = std::uint8_t(k * 13);
    const auto png = encodePng(rgb);
    const MeshTexture fromPng = decodeTexture(png, "image/png", "test.glb: /images/0");
    ASSERT_EQ(fromPng.width, 3);
    ASSERT_EQ(fromPng.height, 2);
    for (int k = 0; k < 6; ++k) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(fromPng.rgba[k * 4 + c], rgb.rgb[k * 3 + c]);
        EXPECT_EQ(fromPng.rgba[k * 4 + 3], 255);
    }
    std::vector<std::uint8_t> rgba = fromPng.rgba;
    rgba[7] = 99;  // a translucent texel survives a lossless WebP
    std::uint8_t* webp = nullptr;
    const std::size_t size = WebPEncodeLosslessRGBA(rgba.data(), 3, 2, 12, &webp);
    ASSERT_GT(size, 0u);
    const std::vector<std::uint8_t> bytes(webp, webp + size);
    WebPFree(webp);
    const MeshTexture fromWebp = decodeTexture(bytes, "", "sniffed");
    EXPECT_EQ(fromWebp.rgba, rgba);
}

TEST(TextureDecode, BadImagesNameTheImageAndWhatIsWrong) {
    auto message = [](std::vector<std::uint8_t> bytes, const char* type) {
        try {
            decodeTexture(bytes, type, "hero.glb: /images/2");
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message({}, "image/png"), "hero.glb: /images/2: the image has no bytes");
    EXPECT_NE(message({1, 2, 3}, "image/png").find("hero.glb: /images/2: not a readable png"),
              std::string::npos);
    EXPECT_NE(message({1, 2, 3}, "image/ktx2").find("'image/ktx2' are not read"),
              std::string::npos);
    // A PNG header claiming 10000 x 10000 pixels: refused before any pixel is decoded.
    const std::vector<std::uint8_t> huge{
        0x89, 'P', 'N',  'G',  13,  10,  26,   10,        // signature
        0,    0,   0,    13,   'I', 'H', 'D',  'R',       // the header chunk
        0,    0,   0x27, 0x10, 0,   0,   0x27, 0x10,      // 10000 x 10000
        8,    6,   0,    0,    0,   0,   0,    0,    0};  // RGBA8, CRC
    EXPECT_NE(message(huge, "image/png").find("10000x10000 pixels (at most 8192 a side)"),
              std::string::npos)
        << message(huge, "image/png");
    EXPECT_NE(message({'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'E', 'B', 'P'}, "")
                  .find("not a readable WebP image"),
              std::string::npos);
}

class Frames : public FrameSink {
  public:
    std::vector<Image> images;
    bool finished = false;
    void write(const Image& frame) override { images.push_back(frame); }
    void finish() override { finished = true; }
};

TEST_F(MeshRendering, TheVideoLoopDrawsEveryFrameItIsGiven) {
    MeshScene scene;
    scene.textures.push_back(quadrants());
    Quad q;
    MeshMaterial m;
    m.texture = 0;
    scene.parts.push_back({q.positions, {}, q.uvs, q.triangles, m});
    VideoSettings s;
    s.width = s.height = 64;
    s.background = {0, 0, 0};
    s.caption = false;
    s.multisamples = 0;
    Frames sink;
    const bool done = renderMeshVideo(
        scene, facing(), s, 3,
        [&](std::size_t k, MeshFrameContent& c) {
            if (k == 2) {  // the last frame moves the quad away
                c.positions[0] = q.positions;
                for (auto& p : c.positions[0]) p.x += 3.0f;
            }
        },
        sink);
    EXPECT_TRUE(done);
    ASSERT_EQ(sink.images.size(), 3u);
    EXPECT_TRUE(sink.finished);
    EXPECT_EQ(dominant(sink.images[0], 26, 26), 0);
    EXPECT_EQ(sink.images[0].rgb, sink.images[1].rgb);
    EXPECT_EQ(sink.images[2].rgb, std::vector<std::uint8_t>(sink.images[2].rgb.size(), 0))
        << "only the background is left";
}

TEST(FaceCamera, AHeadFillsSeventyPercentOfThePicture) {
    const Camera c = faceCamera({0, 1.6f, 0.1f}, 0.22f, ViewPreset::Front);
    const ViewportRect v{0, 0, 100, 100};
    const auto top = c.project({0, 1.6f + 0.11f, 0.1f}, v),
               bottom = c.project({0, 1.6f - 0.11f, 0.1f}, v);
    EXPECT_NEAR(bottom.pixel.y - top.pixel.y, 70.0, 0.5);
    EXPECT_NEAR(c.project({0, 1.6f, 0.1f}, v).pixel.x, 50.0, 1e-3);
}

}  // namespace
}  // namespace articula::render
