#include "panel_digest.hpp"

namespace previs::app {

namespace {

template <class T>
void append(std::vector<char>& out, const T* data, std::size_t count) {
    const auto* bytes = reinterpret_cast<const char*>(data);
    out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

}  // namespace

void PanelDigest::append_list(const ImDrawList& list) {
    append(next_, list.VtxBuffer.Data, std::size_t(list.VtxBuffer.Size));
    append(next_, list.IdxBuffer.Data, std::size_t(list.IdxBuffer.Size));
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
        append(next_, &cmd.ClipRect, 1);
        append(next_, &cmd.TextureId, 1);
        append(next_, &cmd.VtxOffset, 1);
        append(next_, &cmd.IdxOffset, 1);
        append(next_, &cmd.ElemCount, 1);
        const bool callback = cmd.UserCallback != nullptr;
        append(next_, &callback, 1);
    }
}

bool PanelDigest::settle() {
    const bool differs = next_ != last_;  // not memcmp: an empty vector's data() may be null
    std::swap(last_, next_);
    return differs;
}

bool PanelDigest::changed(const ImDrawData& data, const ImDrawList* except) {
    next_.clear();
    append(next_, &data.DisplaySize, 1);
    for (int l = 0; l < data.CmdListsCount; ++l)
        if (data.CmdLists[l] != except) append_list(*data.CmdLists[l]);
    return settle();
}

bool PanelDigest::changed(const ImDrawList& list) {
    next_.clear();
    append_list(list);
    return settle();
}

ViewRect unfringed(const ViewRect& area, glm::vec2 display) {
    glm::vec2 lo = area.origin, hi = area.origin + area.size;
    if (lo.x > 0.0f) lo.x += kPanelFringe;
    if (lo.y > 0.0f) lo.y += kPanelFringe;
    if (hi.x < display.x) hi.x -= kPanelFringe;
    if (hi.y < display.y) hi.y -= kPanelFringe;
    return {lo, glm::max(hi - lo, glm::vec2(0.0f))};
}

bool draws_into(const ImDrawData& data, const ImDrawList* except, const ViewRect& area) {
    const glm::vec2 lo = area.origin, hi = area.origin + area.size;
    for (int l = 0; l < data.CmdListsCount; ++l) {
        const ImDrawList& list = *data.CmdLists[l];
        if (&list == except) continue;
        for (const ImDrawCmd& cmd : list.CmdBuffer) {
            // What the command draws: its triangles' bounds, inside its clip rectangle (x1, y1, x2, y2).
            glm::vec2 drawn_lo(cmd.ClipRect.z, cmd.ClipRect.w), drawn_hi(cmd.ClipRect.x, cmd.ClipRect.y);
            for (unsigned i = 0; i < cmd.ElemCount; ++i) {
                const ImVec2 p = list.VtxBuffer[int(cmd.VtxOffset + list.IdxBuffer[int(cmd.IdxOffset + i)])].pos;
                drawn_lo = glm::min(drawn_lo, glm::vec2(p.x, p.y));
                drawn_hi = glm::max(drawn_hi, glm::vec2(p.x, p.y));
            }
            drawn_lo = glm::max(drawn_lo, glm::vec2(cmd.ClipRect.x, cmd.ClipRect.y));
            drawn_hi = glm::min(drawn_hi, glm::vec2(cmd.ClipRect.z, cmd.ClipRect.w));
            if (drawn_lo.x < hi.x && drawn_hi.x > lo.x && drawn_lo.y < hi.y && drawn_hi.y > lo.y) return true;
        }
    }
    return false;
}

}  // namespace previs::app
