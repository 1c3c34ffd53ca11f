#include "zip_archive.hpp"

#include <zip.h>

#include <algorithm>
#include <cstdio>
#include <string_view>
#include <unordered_set>

#include "input.hpp"

namespace previs::io {

namespace {

// libzip's message for an error code, on one line.
std::string zip_message(zip_error_t& error) {
    std::string text = zip_error_strerror(&error);
    zip_error_fini(&error);
    return one_line(text);
}

// 2000-01-01 12:00 UTC.
constexpr time_t kEntryTime = 946728000;

bool same_ignoring_case(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
               return lower(x) == lower(y);
           });
}

}  // namespace

ZipArchive::ZipArchive(std::shared_ptr<const std::string> bytes, zip* archive, std::string label,
                       std::vector<std::string> names)
    : bytes_(std::move(bytes)), archive_(archive), label_(std::move(label)), names_(std::move(names)) {}

ZipArchive::ZipArchive(ZipArchive&& other) noexcept
    : bytes_(std::move(other.bytes_)),
      archive_(std::exchange(other.archive_, nullptr)),
      label_(std::move(other.label_)),
      names_(std::move(other.names_)) {}

ZipArchive& ZipArchive::operator=(ZipArchive&& other) noexcept {
    if (this != &other) {
        if (archive_) zip_discard(archive_);
        bytes_ = std::move(other.bytes_);
        archive_ = std::exchange(other.archive_, nullptr);
        label_ = std::move(other.label_);
        names_ = std::move(other.names_);
    }
    return *this;
}

ZipArchive::~ZipArchive() {
    if (archive_) zip_discard(archive_);
}

Result<ZipArchive> ZipArchive::open(const std::filesystem::path& file, std::string_view kind) {
    PREVIS_TRY(bytes, read_input_file(file, kind, kMaxZipFileBytes, "no such " + std::string(kind)));
    return from_bytes(std::move(bytes), path_text(file), kind);
}

Result<ZipArchive> ZipArchive::from_bytes(std::string bytes, std::string label, std::string_view kind) {
    // "an MVR file", "a GDTF file": the article as the kind's first letter is spoken.
    const bool vowel_sound =
        !kind.empty() && std::string_view("AEFHILMNORSXaeiou").find(kind.front()) != std::string_view::npos;
    const std::string not_one = label + ": not " + (vowel_sound ? "an " : "a ") + std::string(kind) + ": ";
    auto owned = std::make_shared<const std::string>(std::move(bytes));
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* source = zip_source_buffer_create(owned->data(), owned->size(), 0, &error);
    if (!source) return fail(not_one + zip_message(error));
    zip* archive = zip_open_from_source(source, ZIP_RDONLY, &error);
    if (!archive) {
        zip_source_free(source);
        std::string reason = zip_message(error);
        if (reason == "Not a zip archive") reason = "not a zip archive";
        return fail(not_one + reason);
    }
    zip_error_fini(&error);

    const zip_int64_t count = zip_get_num_entries(archive, 0);
    if (count < 0 || std::uint64_t(count) > kMaxZipEntries) {
        zip_discard(archive);
        return fail(not_one + "more than " + std::to_string(kMaxZipEntries) + " entries");
    }
    std::vector<std::string> names;
    names.reserve(std::size_t(count));
    for (zip_int64_t i = 0; i < count; ++i) {
        const char* name = zip_get_name(archive, zip_uint64_t(i), 0);
        names.emplace_back(name ? name : "");
    }
    // libzip finds the first of two members of one name; a reader that finds it another way (or
    // another program) would take the second, so which one the archive means cannot be told.
    std::unordered_set<std::string_view> seen;
    for (const std::string& name : names)
        if (!seen.insert(name).second) {
            zip_discard(archive);
            return fail(not_one + "the member \"" + excerpt(name, 200) + "\" is in the archive twice");
        }
    return ZipArchive(std::move(owned), archive, std::move(label), std::move(names));
}

std::optional<std::string> ZipArchive::find(std::string_view name) const {
    for (const std::string& n : names_)
        if (n == name) return n;
    for (const std::string& n : names_)
        if (same_ignoring_case(n, name)) return n;
    return std::nullopt;
}

Result<std::string> ZipArchive::read(std::string_view name, std::uintmax_t max_bytes) const {
    const std::string where = label_ + ": " + excerpt(name, 200);
    const auto stored = find(name);
    if (!stored) return fail(where + ": not in the archive");
    const zip_int64_t index = zip_name_locate(archive_, stored->c_str(), 0);
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (index < 0 || zip_stat_index(archive_, zip_uint64_t(index), 0, &stat) != 0 || !(stat.valid & ZIP_STAT_SIZE))
        return fail(where + ": cannot read: " + one_line(zip_strerror(archive_)));
    if (stat.size > max_bytes)
        return fail(where + ": too large: " + std::to_string(stat.size) + " bytes, more than the " +
                    std::to_string(max_bytes) + " it may have");
    zip_file_t* entry = zip_fopen_index(archive_, zip_uint64_t(index), 0);
    if (!entry) return fail(where + ": cannot read: " + one_line(zip_strerror(archive_)));
    std::string contents(std::size_t(stat.size), '\0');
    zip_int64_t got = 0;
    while (std::uint64_t(got) < stat.size) {
        const zip_int64_t n = zip_fread(entry, contents.data() + got, stat.size - std::uint64_t(got));
        if (n <= 0) break;
        got += n;
    }
    // One byte more must not come: the stored size is what the entry may have, not a promise.
    char extra = 0;
    const bool longer = std::uint64_t(got) == stat.size && zip_fread(entry, &extra, 1) > 0;
    std::string reason = got < 0 || std::uint64_t(got) != stat.size ? one_line(zip_file_strerror(entry)) : "";
    zip_fclose(entry);
    if (longer) return fail(where + ": cannot read: longer than its stored size");
    if (!reason.empty() || std::uint64_t(got) != stat.size)
        return fail(where + ": cannot read: " + (reason.empty() ? "truncated" : reason));
    return contents;
}

Result<std::string> zip_bytes(const std::vector<std::pair<std::string, std::string>>& entries, std::string_view label) {
    const std::string cannot = std::string(label) + ": cannot build the archive: ";
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
    if (!buffer) return fail(cannot + zip_message(error));
    zip* archive = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
    if (!archive) {
        zip_source_free(buffer);
        return fail(cannot + zip_message(error));
    }
    zip_error_fini(&error);
    // The buffer outlives zip_close, which writes the archive into it.
    zip_source_keep(buffer);
    const auto give_up = [&](std::string reason) -> Result<std::string> {
        zip_discard(archive);
        zip_source_free(buffer);
        return fail(cannot + reason);
    };
    for (const auto& [name, contents] : entries) {
        zip_source_t* data = zip_source_buffer(archive, contents.data(), contents.size(), 0);
        if (!data) return give_up(one_line(zip_strerror(archive)));
        const zip_int64_t index = zip_file_add(archive, name.c_str(), data, ZIP_FL_ENC_UTF_8);
        if (index < 0) {
            zip_source_free(data);
            return give_up(name + ": " + one_line(zip_strerror(archive)));
        }
        // One time for every entry, not the clock's: the same contents give the same bytes.
        if (zip_file_set_mtime(archive, zip_uint64_t(index), kEntryTime, 0) != 0)
            return give_up(name + ": " + one_line(zip_strerror(archive)));
    }
    if (zip_close(archive) != 0) return give_up(one_line(zip_strerror(archive)));

    std::string bytes;
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (zip_source_stat(buffer, &stat) != 0 || !(stat.valid & ZIP_STAT_SIZE) || zip_source_open(buffer) != 0) {
        zip_source_free(buffer);
        return fail(cannot + "cannot read it back");
    }
    bytes.resize(std::size_t(stat.size));
    const zip_int64_t got = zip_source_read(buffer, bytes.data(), stat.size);
    zip_source_close(buffer);
    zip_source_free(buffer);
    if (got < 0 || std::uint64_t(got) != stat.size) return fail(cannot + "cannot read it back");
    return bytes;
}

}  // namespace previs::io
