#include "previs/io/autosave.hpp"

#include <system_error>

namespace previs::io {

std::filesystem::path autosave_path(const std::filesystem::path& file) {
    std::filesystem::path autosave = file;
    autosave += ".autosave";
    return autosave;
}

std::optional<std::filesystem::path> newer_autosave(const std::filesystem::path& file) {
    const std::filesystem::path autosave = autosave_path(file);
    std::error_code ec;
    const auto autosaved = std::filesystem::last_write_time(autosave, ec);
    if (ec) return std::nullopt;  // no autosave
    const auto saved = std::filesystem::last_write_time(file, ec);
    if (ec || autosaved > saved) return autosave;  // never saved, or changed since
    return std::nullopt;
}

Result<void> discard_autosave(const std::filesystem::path& file) {
    const std::filesystem::path autosave = autosave_path(file);
    std::error_code ec;
    std::filesystem::remove(autosave, ec);
    if (ec) return fail(autosave.string() + ": cannot remove the autosave: " + ec.message());
    return {};
}

}  // namespace previs::io
