// Zip archives as GDTF and MVR use them (libzip at the boundary): read whole into memory from a
// file or from bytes (a GDTF inside an MVR), their entries read with bounded sizes, and new
// archives built in memory so that a writer can save them atomically. Reading is tolerant as the
// field's files need (no consistency check: two real 2019 GDTFs have overlapping entries that
// strict readers refuse), but bounded: at most kMaxZipEntries entries, each read at most
// `max_bytes` uncompressed; and unambiguous: an archive with two members of one name is refused.
// Members are only ever read into memory by name, never extracted to disk.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "previs/core/result.hpp"

struct zip;

namespace previs::io {

inline constexpr std::uintmax_t kMaxZipFileBytes = 512ull << 20;
inline constexpr std::size_t kMaxZipEntries = 20000;

class ZipArchive {
public:
    // `label` names the archive in messages ("show.mvr", "show.mvr: Robe@Viva.gdtf"); `kind`
    // says what it should have been ("GDTF file"): "FILE: not a GDTF file: not a zip archive".
    static Result<ZipArchive> open(const std::filesystem::path& file, std::string_view kind);
    static Result<ZipArchive> from_bytes(std::string bytes, std::string label, std::string_view kind);

    ZipArchive(ZipArchive&&) noexcept;
    ZipArchive& operator=(ZipArchive&&) noexcept;
    ~ZipArchive();

    const std::string& label() const { return label_; }
    // Every entry's name as stored (folders end in '/'), in the archive's order.
    const std::vector<std::string>& names() const { return names_; }
    // The stored name of `name`, compared exactly, else ignoring ASCII case (files made on
    // Windows and macOS differ in case from the names their XML gives).
    std::optional<std::string> find(std::string_view name) const;
    // The whole of an entry, `what` naming it in messages ("FILE: ENTRY: too large: ...").
    Result<std::string> read(std::string_view name, std::uintmax_t max_bytes) const;

private:
    ZipArchive(std::shared_ptr<const std::string> bytes, zip* archive, std::string label,
               std::vector<std::string> names);

    std::shared_ptr<const std::string> bytes_;  // what libzip reads from; outlives archive_
    zip* archive_ = nullptr;
    std::string label_;
    std::vector<std::string> names_;
};

// A new archive of `entries` (name, contents), in that order, deflated, each dated 2000-01-01 so
// that the same entries give the same bytes; `label` names it in a message. The bytes come back
// for an atomic write.
Result<std::string> zip_bytes(const std::vector<std::pair<std::string, std::string>>& entries, std::string_view label);

}  // namespace previs::io
