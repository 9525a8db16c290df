#include "present/draw_list_damage.hpp"

#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <string_view>

namespace articula::editor {

std::vector<DamageLayer> DrawListDamage::layers(const ImDrawData& dd) {
    std::vector<DamageLayer> out;
    std::vector<Memory> memory;
    scale_ = dd.FramebufferScale;
    origin_ = dd.DisplayPos;
    for (int l = 0; l < dd.CmdListsCount; ++l) {
        const ImDrawList& list = *dd.CmdLists[l];
        Memory now;
        now.name = list._OwnerName ? list._OwnerName : "";
        now.vertices.assign(list.VtxBuffer.begin(), list.VtxBuffer.end());
        now.indices.assign(list.IdxBuffer.begin(), list.IdxBuffer.end());
        for (const ImDrawCmd& c : list.CmdBuffer)
            now.commands.push_back(
                {c.ClipRect, c.TextureId, c.UserCallback != nullptr, c.VtxOffset});
        DamageLayer layer;
        layer.name = now.name;
        layer.bounds = bounds(now, 0, now.vertices.size());
        layer.hash = hash(now);
        const Memory* last = std::size_t(l) < last_.size() ? &last_[l] : nullptr;
        if (last && last->name == now.name) layer.changed = changedRun(*last, now);
        out.push_back(std::move(layer));
        memory.push_back(std::move(now));
    }
    last_ = std::move(memory);
    return out;
}

bool DrawListDamage::same(const ImDrawVert& a, const ImDrawVert& b) {
    return a.pos.x == b.pos.x && a.pos.y == b.pos.y && a.uv.x == b.uv.x && a.uv.y == b.uv.y &&
           a.col == b.col;
}

std::uint64_t DrawListDamage::hash(const Memory& m) {
    const auto bytes = [](const void* p, std::size_t n) {
        return std::uint64_t(std::hash<std::string_view>{}({static_cast<const char*>(p), n}));
    };
    std::uint64_t h = bytes(m.vertices.data(), m.vertices.size() * sizeof(ImDrawVert));
    h = h * 1099511628211ull ^ bytes(m.indices.data(), m.indices.size() * sizeof(ImDrawIdx));
    for (const Command& c : m.commands) {
        const float clip[] = {c.clip.x, c.clip.y, c.clip.z, c.clip.w};
        h = h * 1099511628211ull ^ bytes(clip, sizeof clip);
        h = h * 1099511628211ull ^ std::uint64_t(reinterpret_cast<std::uintptr_t>(c.texture));
        h = h * 1099511628211ull ^ std::uint64_t(c.callback);
    }
    return h;
}

DamageRect DrawListDamage::bounds(const Memory& m, std::size_t from, std::size_t to) const {
    DamageRect clip{1e30f, 1e30f, -1e30f, -1e30f}, box = clip;
    for (const Command& c : m.commands) {
        clip.x0 = std::min(clip.x0, c.clip.x), clip.y0 = std::min(clip.y0, c.clip.y);
        clip.x1 = std::max(clip.x1, c.clip.z), clip.y1 = std::max(clip.y1, c.clip.w);
    }
    for (std::size_t k = from; k < to; ++k) {
        const ImVec2 p = m.vertices[k].pos;
        box.x0 = std::min(box.x0, p.x), box.y0 = std::min(box.y0, p.y);
        box.x1 = std::max(box.x1, p.x), box.y1 = std::max(box.y1, p.y);
    }
    DamageRect r{(std::max(clip.x0, box.x0 - 1) - origin_.x) * scale_.x,
                 (std::max(clip.y0, box.y0 - 1) - origin_.y) * scale_.y,
                 (std::min(clip.x1, box.x1 + 1) - origin_.x) * scale_.x,
                 (std::min(clip.y1, box.y1 + 1) - origin_.y) * scale_.y};
    return r.empty() ? DamageRect{} : r;
}

std::vector<DamageRect> DrawListDamage::changedRun(const Memory& last, const Memory& now) const {
    if (last.commands.size() != now.commands.size()) return {};
    for (std::size_t k = 0; k < now.commands.size(); ++k) {
        const Command &a = last.commands[k], &b = now.commands[k];
        if (a.clip.x != b.clip.x || a.clip.y != b.clip.y || a.clip.z != b.clip.z ||
            a.clip.w != b.clip.w || a.texture != b.texture || a.callback || b.callback ||
            a.vertexOffset != 0 || b.vertexOffset != 0)
            return {};
    }
    const std::size_t n0 = last.vertices.size(), n1 = now.vertices.size();
    std::vector<char> changed0(n0, 0), changed1(n1, 0);
    bool any = false;
    if (n0 == n1) {
        for (std::size_t k = 0; k < n0; ++k)
            any |= changed0[k] = changed1[k] = !same(last.vertices[k], now.vertices[k]);
    } else {
        std::size_t p = 0, q = 0;
        while (p < n0 && p < n1 && same(last.vertices[p], now.vertices[p])) ++p;
        while (q < n0 - p && q < n1 - p &&
               same(last.vertices[n0 - 1 - q], now.vertices[n1 - 1 - q]))
            ++q;
        std::fill(changed0.begin() + std::ptrdiff_t(p), changed0.end() - std::ptrdiff_t(q), 1);
        std::fill(changed1.begin() + std::ptrdiff_t(p), changed1.end() - std::ptrdiff_t(q), 1);
        any = true;
    }
    if (!any) {
        if (last.indices == now.indices) return {DamageRect{}};  // nothing changed
        return {};
    }
    std::vector<DamageRect> rects;
    for (const Memory* m : {&last, &now}) {
        const std::vector<char>& changed = m == &last ? changed0 : changed1;
        std::size_t runEnd = 0;  // triangles after the last damaged one, in the run
        DamageRect run{1e30f, 1e30f, -1e30f, -1e30f};
        bool open = false;
        for (std::size_t t = 0; t + 2 < m->indices.size(); t += 3) {
            const ImDrawIdx i = m->indices[t], j = m->indices[t + 1], k = m->indices[t + 2];
            if (i >= m->vertices.size() || j >= m->vertices.size() || k >= m->vertices.size())
                return {};
            if (!(changed[i] || changed[j] || changed[k])) {
                if (open && ++runEnd > 2) {  // a run ends after 2 unchanged triangles
                    rects.push_back(toPixels(run, *m));
                    run = {1e30f, 1e30f, -1e30f, -1e30f};
                    open = false;
                }
                continue;
            }
            for (const ImDrawIdx v : {i, j, k}) {
                const ImVec2 p = m->vertices[v].pos;
                run.x0 = std::min(run.x0, p.x), run.y0 = std::min(run.y0, p.y);
                run.x1 = std::max(run.x1, p.x), run.y1 = std::max(run.y1, p.y);
            }
            open = true;
            runEnd = 0;
        }
        if (open) rects.push_back(toPixels(run, *m));
    }
    rects = mergeOverlapping(std::move(rects));
    if (rects.size() > 8) {  // many: one box around them
        DamageRect all = rects.front();
        for (const DamageRect& r : rects)
            all = {std::min(all.x0, r.x0), std::min(all.y0, r.y0), std::max(all.x1, r.x1),
                   std::max(all.y1, r.y1)};
        rects = {all};
    }
    if (rects.empty()) rects.push_back(DamageRect{});
    return rects;
}

DamageRect DrawListDamage::toPixels(const DamageRect& box, const Memory& m) const {
    DamageRect clip{1e30f, 1e30f, -1e30f, -1e30f};
    for (const Command& c : m.commands) {
        clip.x0 = std::min(clip.x0, c.clip.x), clip.y0 = std::min(clip.y0, c.clip.y);
        clip.x1 = std::max(clip.x1, c.clip.z), clip.y1 = std::max(clip.y1, c.clip.w);
    }
    DamageRect r{(std::max(clip.x0, box.x0 - 1) - origin_.x) * scale_.x,
                 (std::max(clip.y0, box.y0 - 1) - origin_.y) * scale_.y,
                 (std::min(clip.x1, box.x1 + 1) - origin_.x) * scale_.x,
                 (std::min(clip.y1, box.y1 + 1) - origin_.y) * scale_.y};
    return r.empty() ? DamageRect{} : r;
}

void renderImGuiInside(const DamageRect& r) {
    ImDrawData* dd = ImGui::GetDrawData();
    const ImVec2 scale = dd->FramebufferScale, origin = dd->DisplayPos;
    const ImVec4 box{r.x0 / scale.x + origin.x, r.y0 / scale.y + origin.y,
                     r.x1 / scale.x + origin.x, r.y1 / scale.y + origin.y};
    std::vector<ImVec4> saved;
    for (int l = 0; l < dd->CmdListsCount; ++l)
        for (ImDrawCmd& c : dd->CmdLists[l]->CmdBuffer) {
            saved.push_back(c.ClipRect);
            c.ClipRect = {std::max(c.ClipRect.x, box.x), std::max(c.ClipRect.y, box.y),
                          std::min(c.ClipRect.z, box.z), std::min(c.ClipRect.w, box.w)};
        }
    ImGui_ImplOpenGL3_RenderDrawData(dd);
    std::size_t k = 0;
    for (int l = 0; l < dd->CmdListsCount; ++l)
        for (ImDrawCmd& c : dd->CmdLists[l]->CmdBuffer) c.ClipRect = saved[k++];
}

}  // namespace articula::editor
