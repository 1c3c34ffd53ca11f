#include "panel_digest.hpp"

#include <cstring>

namespace previs::app {

namespace {

template <class T>
void append(std::vector<char>& out, const T* data, std::size_t count) {
    const auto* bytes = reinterpret_cast<const char*>(data);
    out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

}  // namespace

bool PanelDigest::changed(const ImDrawData& data) {
    next_.clear();
    append(next_, &data.DisplaySize, 1);
    for (int l = 0; l < data.CmdListsCount; ++l) {
        const ImDrawList& list = *data.CmdLists[l];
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
    const bool differs = next_.size() != last_.size() || std::memcmp(next_.data(), last_.data(), next_.size()) != 0;
    std::swap(last_, next_);
    return differs;
}

}  // namespace previs::app
