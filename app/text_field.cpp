#include "text_field.hpp"

#include <cstring>

namespace previs::app {

bool text_field(const char* label, const char* hint, std::string& text, std::size_t max_bytes,
                ImGuiInputTextFlags flags) {
    // ImGui edits a fixed buffer of max_bytes + 1 (its NUL) in place; the string keeps its capacity.
    if (text.size() > max_bytes) text.resize(max_bytes);
    text.resize(max_bytes + 1, '\0');
    const bool changed = hint ? ImGui::InputTextWithHint(label, hint, text.data(), max_bytes + 1, flags)
                              : ImGui::InputText(label, text.data(), max_bytes + 1, flags);
    text.resize(std::strlen(text.c_str()));
    return changed;
}

}  // namespace previs::app
