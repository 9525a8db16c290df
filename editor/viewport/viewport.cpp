// The viewport: the shaded head drawn straight into the window's framebuffer under the
// "Viewport" window's canvas, camera gestures, picking on the face (muscle centres) and the
// control-net grid mode (select, box-select, drag points).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "articula/editing/library_commands.hpp"
#include "articula/render/gl.hpp"
#include "session/editor.hpp"
#include "ui/ui_map.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {

constexpr float kPickRadius = 10.0f;  // pixels (times the UI scale)
const glm::vec3 kBackground{0.20f, 0.22f, 0.25f};

}  // namespace

void Editor::drawViewport() {
    const ImGuiWindowFlags flags = kPanelFlags | ImGuiWindowFlags_NoScrollbar |
                                   ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoResize;
    view_.canvasMin = view_.canvasMax = {0, 0};
    if (ui::begin("Viewport", nullptr, flags)) {
        actionButton("view.front");
        ImGui::SameLine();
        actionButton("view.threeQuarter");
        ImGui::SameLine();
        actionButton("view.side");
        ImGui::SameLine();
        actionButton("view.frame", "Frame");
        ImGui::SameLine();
        ui::checkbox("Net", &view_.showNet);
        ImGui::SameLine();
        ui::checkbox("Markers", &view_.showMarkers);
        ImGui::SameLine();
        ui::checkbox("Heat map", &view_.showHeat);
        if (ui::radioButton("Orbit", view_.tool == Tool::Orbit)) view_.tool = Tool::Orbit;
        ImGui::SameLine();
        if (ui::radioButton("Place muscle", view_.tool == Tool::PlaceMuscle)) {
            view_.tool = Tool::PlaceMuscle;
            if (panel_ != Panel::Muscles) panelRequest_ = Panel::Muscles;
        }
        ImGui::SameLine();
        if (ui::radioButton("Grid", view_.tool == Tool::Grid)) {
            view_.tool = Tool::Grid;
            panelRequest_ = Panel::Net;
        }
        if (compare_.mode == CompareMode::AB) {
            ImGui::SameLine();
            if (ui::button(compare_.showB ? "Showing B###AB" : "Showing A###AB")) {
                compare_.showB = !compare_.showB;
                view_.source = FaceSource::Pose;
            }
        }
        {  // Which state the face shows: a pose, or the timeline at the playhead.
            char shows[96] = "";
            const Pose* shown = shownPose();
            if (view_.source == FaceSource::Timeline && playback_.timeline)
                std::snprintf(shows, sizeof shows, "Showing: timeline at %.2f s",
                              playback_.playhead);
            else if (shown)
                std::snprintf(shows, sizeof shows, "Showing: pose %s", shown->key.c_str());
            ImGui::SameLine();
            ImGui::TextDisabled("%s", shows);
            ui::record("showing", "text", shows);
        }
        drawVisemeStrip();
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        if (avail.x > 4 && avail.y > 4) {
            ui::invisibleButton("viewport", avail,
                                ImGuiButtonFlags_MouseButtonLeft |
                                    ImGuiButtonFlags_MouseButtonRight |
                                    ImGuiButtonFlags_MouseButtonMiddle);
            view_.canvasMin = ImGui::GetItemRectMin();
            view_.canvasMax = ImGui::GetItemRectMax();
            handleViewportInput(view_.canvasMin, view_.canvasMax);
            // In grid mode the visible control points are widgets too (for scripted tests).
            if (view_.tool == Tool::Grid && currentUiMap() && currentUiMap()->enabled()) {
                const int nu = doc_.library().head.spec.nu;
                const std::vector<char>& seen = controlPointsSeen();
                for (int k = 0; k < int(net_.size()); ++k) {
                    const ImVec2 p = project(net_[k]);
                    if (!seen[k] || p.x < view_.canvasMin.x || p.y < view_.canvasMin.y ||
                        p.x > view_.canvasMax.x || p.y > view_.canvasMax.y)
                        continue;
                    const std::string name = "control point " + std::to_string(k);
                    ui::recordRect(name, name, "point", {p.x - 3, p.y - 3}, {p.x + 3, p.y + 3},
                                   {k % nu, k / nu});
                }
            }

            // What is shown, in the canvas's corner.
            ImDrawList* dl = ImGui::GetWindowDrawList();
            std::string caption;
            if (view_.source == FaceSource::Timeline && playback_.timeline) {
                const TimedSound& s =
                    playback_.timeline->sounds()[playback_.timeline->soundAt(playback_.playhead)];
                char buf[96];
                std::snprintf(buf, sizeof buf, "timeline %.2f s · %s", playback_.playhead,
                              s.sound.kind == Sound::Kind::Letter ? s.sound.text.c_str() : "—");
                caption = buf;
            } else if (const Pose* p = shownPose()) {
                caption = "pose " + p->key +
                          (compare_.mode == CompareMode::AB && compare_.showB ? " (B)" : "");
                if (compare_.mode == CompareMode::Onion && !compare_.key.empty())
                    caption += " · onion: " + compare_.key;
            }
            const float pad = 6.0f * float(scale_);
            dl->AddText({view_.canvasMin.x + pad, view_.canvasMin.y + pad},
                        IM_COL32(235, 235, 235, 220), caption.c_str());
            if (view_.tool == Tool::PlaceMuscle)
                dl->AddText(
                    {view_.canvasMin.x + pad, view_.canvasMax.y - ImGui::GetTextLineHeight() - pad},
                    IM_COL32(255, 230, 120, 230),
                    "Click or drag on the face to place the selected muscle's centre");
            if (characterLandmarksShown()) drawLandmarkOverlay(dl);
            if (view_.gesture.kind == ViewportGesture::Kind::BoxSelect) {
                const ImVec2 m = ImGui::GetIO().MousePos;
                dl->AddRectFilled(view_.gesture.start, m, IM_COL32(90, 160, 255, 40));
                dl->AddRect(view_.gesture.start, m, IM_COL32(90, 160, 255, 200));
            }
        }
    }
    ui::end();
}

void Editor::handleViewportInput(ImVec2 min, ImVec2 max) {
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    const float h = std::max(1.0f, max.y - min.y);
    const PoseLibrary& lib = doc_.library();
    const bool muscleEditable = muscles_.selected >= 0 &&
                                muscles_.selected < int(lib.muscles.size()) &&
                                lib.muscles[muscles_.selected].mirrorOf.empty();

    if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f)
        view_.camera.zoom(std::pow(0.88f, io.MouseWheel));

    if (ImGui::IsItemActivated()) {
        view_.gesture.start = mouse;
        view_.gesture.camera = view_.camera;
        if (io.MouseClicked[ImGuiMouseButton_Right] || io.MouseClicked[ImGuiMouseButton_Middle] ||
            (io.MouseClicked[ImGuiMouseButton_Left] && io.KeyAlt && io.KeyShift)) {
            view_.gesture.kind = ViewportGesture::Kind::Pan;
        } else if (io.MouseClicked[ImGuiMouseButton_Left] && io.KeyAlt) {
            view_.gesture.kind = ViewportGesture::Kind::Orbit;
        } else if (io.MouseClicked[ImGuiMouseButton_Left]) {
            view_.gesture.kind = ViewportGesture::Kind::Orbit;
            if (view_.tool == Tool::PlaceMuscle) {
                if (muscleEditable)
                    view_.gesture.kind = ViewportGesture::Kind::PlaceCentre;
                else
                    setStatus(muscles_.selected < 0
                                  ? "Select (or add) a muscle to place first."
                                  : "A mirror twin follows its source: place the source instead.");
            } else if (view_.tool == Tool::Orbit && panel_ == Panel::Muscles && muscleEditable &&
                       surface_) {
                // Grabbing the selected muscle's centre marker moves it.
                const Muscle& m = lib.muscles[muscles_.selected];
                const SurfaceParameter uv = surfaceParameterAt(lib.head.spec, m.centerI, m.centerJ);
                bool front = false;
                const glm::dvec3 centre = surface_->evaluate(uv.u, uv.v).position;
                const ImVec2 p = project(centre, &front);
                const float dx = p.x - mouse.x, dy = p.y - mouse.y;
                if (front && !hiddenBySurface(centre) &&
                    dx * dx + dy * dy <= std::pow(kPickRadius * 1.4f * float(scale_), 2))
                    view_.gesture.kind = ViewportGesture::Kind::PlaceCentre;
            } else if (view_.tool == Tool::Orbit && characterLandmarksShown()) {
                if (beginLandmarkDrag(mouse))
                    view_.gesture.kind = ViewportGesture::Kind::MoveLandmark;
            } else if (view_.tool == Tool::Grid) {
                const int idx = nearestControlPoint(mouse, kPickRadius * float(scale_));
                if (idx < 0) {
                    view_.gesture.kind = ViewportGesture::Kind::BoxSelect;
                } else if (io.KeyShift || io.KeyCtrl) {
                    if (!grid_.selected.erase(idx)) grid_.selected.insert(idx);
                    view_.gesture.kind = ViewportGesture::Kind::None;
                } else {
                    if (!grid_.selected.count(idx)) grid_.selected = {idx};
                    view_.gesture.kind = ViewportGesture::Kind::MovePoints;
                    view_.gesture.moveStart.clear();
                    for (int k : grid_.selected) view_.gesture.moveStart[k] = lib.head.rest[k];
                    view_.gesture.moveAnchor = net_[idx];
                    view_.gesture.moveDepth = view_.camera.viewDepth(view_.gesture.moveAnchor);
                    doc_.beginGroup(grid_.selected.size() == 1 ? "Move a control point"
                                                               : "Move control points");
                }
            }
            if (view_.gesture.kind == ViewportGesture::Kind::PlaceCentre) {
                if (doc_.inGroup()) doc_.endGroup();
                doc_.beginGroup("Place muscle " + lib.muscles[muscles_.selected].name);
            }
        }
    }

    if (ImGui::IsItemActive()) {
        const ImVec2 d = io.MouseDelta;
        switch (view_.gesture.kind) {
            case ViewportGesture::Kind::Orbit:
                view_.camera.orbit(-d.x * 0.01f, d.y * 0.01f);
                break;
            case ViewportGesture::Kind::Pan:
                view_.camera.panPixels({d.x, d.y}, h);
                break;
            case ViewportGesture::Kind::PlaceCentre:
                if (muscleEditable)
                    if (auto g = pickGrid(mouse))
                        push(makeSetMuscleCentre(lib.muscles[muscles_.selected].name, g->i, g->j));
                break;
            case ViewportGesture::Kind::MoveLandmark:
                if (d.x != 0.0f || d.y != 0.0f) dragLandmark(mouse);
                break;
            case ViewportGesture::Kind::MovePoints:
                if (d.x != 0.0f || d.y != 0.0f) {
                    // Screen movement at the anchor's depth, as a world-space offset.
                    moveSelectedPoints(view_.camera.pixelOffsetAt(
                        {mouse.x - view_.gesture.start.x, mouse.y - view_.gesture.start.y},
                        view_.gesture.moveDepth, h));
                }
                break;
            default:
                break;
        }
    }

    if (ImGui::IsItemDeactivated()) {
        if (view_.gesture.kind == ViewportGesture::Kind::BoxSelect) {
            const float x0 = std::min(view_.gesture.start.x, mouse.x),
                        x1 = std::max(view_.gesture.start.x, mouse.x);
            const float y0 = std::min(view_.gesture.start.y, mouse.y),
                        y1 = std::max(view_.gesture.start.y, mouse.y);
            if (!io.KeyShift && !io.KeyCtrl) grid_.selected.clear();
            const std::vector<char>& seen = controlPointsSeen();
            for (int k = 0; k < int(net_.size()); ++k) {
                const ImVec2 p = project(net_[k]);
                if (seen[k] && p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1)
                    grid_.selected.insert(k);
            }
        }
        if ((view_.gesture.kind == ViewportGesture::Kind::PlaceCentre ||
             view_.gesture.kind == ViewportGesture::Kind::MovePoints) &&
            doc_.inGroup())
            doc_.endGroup();
        if (view_.gesture.kind == ViewportGesture::Kind::MoveLandmark) endLandmarkDrag();
        view_.gesture.kind = ViewportGesture::Kind::None;
    }
}

render::ViewportRect Editor::viewportRect() const {
    return {view_.canvasMin.x, view_.canvasMin.y,
            std::max(1.0f, view_.canvasMax.x - view_.canvasMin.x),
            std::max(1.0f, view_.canvasMax.y - view_.canvasMin.y)};
}

Ray Editor::viewRay(ImVec2 mouse) const {
    return view_.camera.viewRay({mouse.x, mouse.y}, viewportRect());
}

std::optional<GridPosition> Editor::pickGrid(ImVec2 mouse) const {
    if (character_) return pickCharacterGrid(mouse);
    if (!surface_ || !scene_) return std::nullopt;
    const auto hit =
        pickSurface(*surface_, scene_->tessellator(), scene_->vertices(), viewRay(mouse));
    if (!hit) return std::nullopt;
    return gridPositionAt(doc_.library().head.spec, hit->u, hit->v);
}

ImVec2 Editor::project(const glm::dvec3& p, bool* inFront) const {
    const render::Projection q = view_.camera.project(p, viewportRect());
    if (inFront) *inFront = q.inFront;
    if (!q.inFront) return {-1e9f, -1e9f};
    return {float(q.pixel.x), float(q.pixel.y)};
}

int Editor::nearestControlPoint(ImVec2 mouse, float radius) const {
    int best = -1;
    float bestD = radius * radius;
    const std::vector<char>& seen = controlPointsSeen();
    for (int k = 0; k < int(net_.size()); ++k) {
        const ImVec2 p = project(net_[k]);
        const float dx = p.x - mouse.x, dy = p.y - mouse.y, d = dx * dx + dy * dy;
        if (seen[k] && d <= bestD) {
            bestD = d;
            best = k;
        }
    }
    return best;
}

bool Editor::hiddenBySurface(const glm::dvec3& p) const {
    if (!scene_) return false;
    const SurfaceOcclusion& occlusion = occlusion_.get({sceneVersion_}, [&] {
        return SurfaceOcclusion(scene_->tessellator(), scene_->vertices());
    });
    // Seen as drawn: the net's lines are lifted by kNetDepthBias, so a point less than that
    // behind the surface still shows its lines, and may be picked.
    const glm::dvec3 eye(view_.camera.eye());
    const glm::dvec3 forward = view_.camera.forward();
    const double along = glm::length(p - eye);
    const double depth = std::max(0.0, glm::dot(p - eye, forward));
    // The allowance is in view depth; visible() measures along the line of sight.
    const double cosine = along > 0.0 ? std::max(0.1, depth / along) : 1.0;
    const double tolerance =
        view_.camera.worldDepthOfNdcOffset(render::kNetDepthBias, float(depth)) / cosine;
    return !occlusion.visible(eye, p, std::max(1e-6, tolerance));
}

const std::vector<char>& Editor::controlPointsSeen() const {
    const glm::vec3 eye = view_.camera.eye();
    return seen_.get({sceneVersion_, eye.x, eye.y, eye.z, net_.size()}, [&] {
        std::vector<char> seen(net_.size(), 0);
        for (std::size_t k = 0; k < net_.size(); ++k) {
            bool front = false;
            project(net_[k], &front);
            seen[k] = front && !hiddenBySurface(net_[k]);
        }
        return seen;
    });
}

void Editor::frameFace() {
    if (net_.empty()) return;
    glm::dvec3 lo = net_.front(), hi = net_.front();
    for (const auto& p : net_) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double radius = 0.5 * glm::length(hi - lo);
    view_.camera.target = glm::vec3(centre);
    view_.camera.distance =
        std::clamp(float(radius / std::sin(view_.camera.fovY * 0.5f) * 0.85), 1.0f, 20.0f);
}

void Editor::updateMarkers() {
    std::vector<render::Marker> markers;
    const PoseLibrary& lib = doc_.library();
    const float s = float(scale_);
    if (view_.showMarkers && surface_ && view_.tool != Tool::Grid) {
        const std::vector<Muscle> muscles = resolveMirrors(lib);
        for (int k = 0; k < int(muscles.size()); ++k) {
            const Muscle& m = muscles[k];
            const SurfaceParameter uv = surfaceParameterAt(lib.head.spec, m.centerI, m.centerJ);
            render::Marker marker;
            marker.position = glm::vec3(surface_->evaluate(uv.u, uv.v).position);
            const bool selected = k == muscles_.selected;
            marker.colour = selected             ? glm::vec3(1.0f, 0.9f, 0.1f)
                            : m.mirrorOf.empty() ? glm::vec3(0.2f, 0.85f, 1.0f)
                                                 : glm::vec3(0.95f, 0.4f, 0.95f);
            marker.size = (selected ? 13.0f : 8.0f) * s;
            markers.push_back(marker);
        }
    }
    if (view_.tool == Tool::Grid || panel_ == Panel::Net)
        for (int k : grid_.selected)
            if (k >= 0 && k < int(net_.size()))
                markers.push_back({glm::vec3(net_[k]), {1.0f, 0.55f, 0.1f}, 10.0f * s});
    const auto same = [](const render::Marker& a, const render::Marker& b) {
        return a.position == b.position && a.colour == b.colour && a.size == b.size;
    };
    if (markers.size() == markers_.size() &&
        std::equal(markers.begin(), markers.end(), markers_.begin(), same))
        return;
    for (const std::vector<render::Marker>* m : {&markers_, &markers})
        movedMarkers_.insert(movedMarkers_.end(), m->begin(), m->end());
    markers_ = std::move(markers);
    scene_->renderer().setMarkers(markers_);
    surfaceMoved();
}

render::Sampling Editor::viewSampling() {
    const render::Sampling finest{options_.samplesU, options_.samplesV};
    const ImVec2 fs = ImGui::GetIO().DisplayFramebufferScale;
    const int w = int((view_.canvasMax.x - view_.canvasMin.x) * fs.x),
              h = int((view_.canvasMax.y - view_.canvasMin.y) * fs.y);
    render::Sampling want = viewSampling_.su > 0 ? viewSampling_ : finest;
    if (w >= 16 && h >= 16 && !net_.empty()) {
        // Samples ~9 px apart on screen: the colours are a texture, so only the silhouette and
        // the shading follow the mesh, and both look the same as at the finest sampling
        // (tests/render/viewport_quality_test.cpp).
        want = render::samplingForScreen(doc_.library().head.spec, net_, view_.camera, w, h, finest,
                                         render::kViewportPixelsPerSample,
                                         render::kViewportMinSamplesPerSpan);
        // Zooming changes the face's size a little every frame: keep the sampling until it
        // is 1/8 off (a new one re-uploads the topology).
        const render::Sampling& last = viewSampling_;
        if (last.su > 0 && std::abs(want.su - last.su) <= last.su / 8 &&
            std::abs(want.sv - last.sv) <= last.sv / 8 && last.su <= finest.su &&
            last.sv <= finest.sv)
            want = last;
        viewSampling_ = want;
    }
    if (!view_.coarse) return want;
    return {std::min(want.su, std::max(24, want.su / 2)),
            std::min(want.sv, std::max(16, want.sv / 2))};
}

// `scissor` (x, y, w, h in GL's window coordinates) narrows what is drawn to part of it.
void Editor::drawHead(int x, int y, int w, int h, const int* scissor) {
    ++viewDraws_;
    render::DrawOptions o;
    o.controlNet = view_.showNet || view_.tool == Tool::Grid;
    o.markers = true;
    o.overlay = view_.showHeat && muscles_.selected >= 0;
    o.background = kBackground;
    glEnable(GL_SCISSOR_TEST);
    if (scissor) {
        const int x0 = std::max(x, scissor[0]), y0 = std::max(y, scissor[1]);
        const int x1 = std::min(x + w, scissor[0] + scissor[2]);
        const int y1 = std::min(y + h, scissor[1] + scissor[3]);
        glScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
    } else {
        glScissor(x, y, w, h);
    }
    glViewport(x, y, w, h);
    if (character_) {
        // The character, then the head's surface (translucent: the heat map, or on request),
        // its net and markers over it.
        drawCharacter(w, h);
        glClear(GL_DEPTH_BUFFER_BIT);
        o.clear = false;
        o.surface = characterSurface_ || o.overlay;
        o.surfaceAlpha = 0.45f;
        // Not fitted yet: the head's surface, net and markers are not on this mesh.
        if (character_->fitted()) scene_->draw(view_.camera, w, h, o);
    } else {
        scene_->draw(view_.camera, w, h, o);
    }
    if (compare_.mode == CompareMode::Onion && compareScene_ && onionShown_) {
        render::DrawOptions g;
        g.clear = false;
        g.markers = false;
        g.surfaceAlpha = 0.35f;
        compareScene_->draw(view_.camera, w, h, g);
    }
    glDisable(GL_SCISSOR_TEST);
}

Editor::CanvasPixels Editor::canvasPixels() const {
    const ImVec2 fs = ImGui::GetIO().DisplayFramebufferScale;
    CanvasPixels c;
    c.x = int(std::floor(view_.canvasMin.x * fs.x));
    c.w = int(std::ceil(view_.canvasMax.x * fs.x)) - c.x;
    c.top = int(std::floor(view_.canvasMin.y * fs.y));
    c.h = int(std::ceil(view_.canvasMax.y * fs.y)) - c.top;
    c.shown =
        view_.canvasMax.x - view_.canvasMin.x >= 2 && view_.canvasMax.y - view_.canvasMin.y >= 2;
    return c;
}

std::vector<DamageRect> Editor::viewportDamage() {
    std::vector<DamageRect> rects = viewportDamageRects();
    // The share of the canvas this frame draws again (the ui-map's view_damage).
    const CanvasPixels c = canvasPixels();
    double area = 0.0;
    for (const DamageRect& r : rects) area += double(r.x1 - r.x0) * double(r.y1 - r.y0);
    viewDamage_ = c.shown && c.w > 0 && c.h > 0 ? area / (double(c.w) * double(c.h)) : 0.0;
    return rects;
}

std::vector<DamageRect> Editor::viewportDamageRects() {
    const CanvasPixels c = canvasPixels();
    if (!scene_ || !c.shown) {
        windowView_.reset();
        viewMoving_ = false;
        return {};
    }
    updateMarkers();
    // The Parts step's tint (opened, closed, a role changed) is part of the image.
    const std::uint64_t tint = characterTinted()           ? character_->setup().revision * 4 + 1
                               : characterHeatShown()      ? 2
                               : characterLandmarksShown() ? 3
                                                           : 0;
    // The whole mesh changes colour (or pose: the Landmarks step shows the rest): all of it.
    if (tint != characterTintKey_) characterTintKey_ = tint, sceneChanged();
    const bool onion = compare_.mode == CompareMode::Onion && compareScene_ && onionShown_;
    const bool netDrawn = view_.showNet || view_.tool == Tool::Grid;
    viewKey_ = {sceneVersion_,
                c.w,
                c.h,
                view_.camera.target.x,
                view_.camera.target.y,
                view_.camera.target.z,
                view_.camera.yaw,
                view_.camera.pitch,
                view_.camera.distance,
                view_.camera.fovY,
                scale_,
                netDrawn,
                view_.showHeat && muscles_.selected >= 0,
                onion,
                int(view_.tool)};
    // An image that changes every frame (playback, a drag) is drawn straight into the window;
    // one that stands still comes from the view cache (renderScene).
    viewMoving_ = viewShown_.update(viewKey_);
    ViewKey key = viewKey_;
    std::get<0>(key) = structureVersion_;
    const std::vector<render::Marker> moved = std::move(movedMarkers_);
    movedMarkers_.clear();
    const DamageRect whole{float(c.x), float(c.top), float(c.x + c.w), float(c.top + c.h)};
    // The control net's lines follow the net too: with them drawn, any change is the whole.
    if (windowView_.update({key, c.x, c.top}) || netDrawn || onion) {
        scene_->markShown();
        if (character_) characterDamage_.markShown(character_->shownHead());
        return {whole};
    }
    std::vector<DamageRect> rects;
    const auto add = [&](const render::PixelBox& b) {  // y up in the canvas -> y down
        rects.push_back({float(c.x + b.x0), float(c.top + c.h - b.y1), float(c.x + b.x1),
                         float(c.top + c.h - b.y0)});
    };
    // The head's surface: over a character it is drawn only on request (or with the heat map).
    const bool headSurface =
        !character_ || characterSurface_ || (view_.showHeat && muscles_.selected >= 0);
    const std::optional<render::PixelBox> surface =
        scene_->changedSinceShown(view_.camera, c.w, c.h);
    if (surface && headSurface) add(*surface);
    if (character_) {  // the posed mesh: the box around its moved triangles
        const auto& parts = character_->scene().scene.parts;
        characterTriangles_.clear();
        for (const auto& p : parts) characterTriangles_.emplace_back(p.triangles);
        if (const auto box = characterDamage_.changedSinceShown(
                view_.camera, c.w, c.h, character_->shownHead(), characterTriangles_))
            add(*box);
    }
    if (!moved.empty()) {  // each marker's square, where it was and where it is
        const render::ViewportRect pixels{double(c.x), double(c.top), double(c.w), double(c.h)};
        DamageRect box{1e30f, 1e30f, -1e30f, -1e30f};
        for (const render::Marker& k : moved) {
            const render::Projection q = view_.camera.project(glm::dvec3(k.position), pixels);
            if (!q.inFront) return {whole};
            const float px = float(q.pixel.x), py = float(q.pixel.y), r = k.size * 0.5f + 2.0f;
            box = {std::min(box.x0, px - r), std::min(box.y0, py - r), std::max(box.x1, px + r),
                   std::max(box.y1, py + r)};
        }
        box = {std::max(box.x0, whole.x0), std::max(box.y0, whole.y0), std::min(box.x1, whole.x1),
               std::min(box.y1, whole.y1)};
        if (!box.empty()) rects.push_back(box);
    }
    return rects;
}

void Editor::renderScene(int fbWidth, int fbHeight, const DamageRect* clip) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fbWidth, fbHeight);
    // Only the damaged part of the window, as a scissor box in GL's window coordinates.
    int box[4] = {0, 0, fbWidth, fbHeight};
    if (clip) {
        box[0] = int(std::floor(clip->x0));
        box[1] = fbHeight - int(std::ceil(clip->y1));
        box[2] = int(std::ceil(clip->x1)) - box[0];
        box[3] = int(std::ceil(clip->y1)) - int(std::floor(clip->y0));
        glEnable(GL_SCISSOR_TEST);
        glScissor(box[0], box[1], box[2], box[3]);
    }
    // The panels' background (they draw none of their own: see Editor::layoutWindows).
    const ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    const CanvasPixels c = canvasPixels();
    if (!scene_ || !c.shown) return;
    const int x = c.x, w = c.w, top = c.top, h = c.h;
    const int* scissor = clip ? box : nullptr;
    if (clip && (box[0] >= x + w || box[0] + box[2] <= x || box[1] >= fbHeight - top ||
                 box[1] + box[3] <= fbHeight - top - h))
        return;  // the damage misses the viewport: its pixels are still right
    // viewportDamage's key: everything the image depends on; the same key means the cached
    // image is still right.
    const ViewKey& key = viewKey_;
    // An image that changes every frame (playback, a drag) is drawn straight into the window:
    // going through the cache would add a copy (~2.5 ms a frame on llvmpipe). Once it stands
    // still for a frame, it is drawn into the cache, and later frames only copy it.
    bool drawn = false;
    if (!viewMoving_ && !viewCacheFailed_) {
        try {
            if (viewCache_.resize(w, h)) viewCached_.reset();  // a new, undefined image
            if (!viewCached_.current(key)) {
                viewCache_.bind();
                drawHead(0, 0, w, h);
                viewCached_.update(key);
            }
            if (scissor) {
                glEnable(GL_SCISSOR_TEST);
                glScissor(box[0], box[1], box[2], box[3]);
            }
            viewCache_.blitToWindow(x, fbHeight - top - h);
            glDisable(GL_SCISSOR_TEST);
            drawn = true;
        } catch (const std::exception& e) {
            setStatus(e.what());  // no offscreen framebuffer: always draw into the window
            viewCacheFailed_ = true;
        }
    }
    if (!drawn) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        drawHead(x, fbHeight - top - h, w, h, scissor);
    }
    glViewport(0, 0, fbWidth, fbHeight);
}

}  // namespace articula::editor
