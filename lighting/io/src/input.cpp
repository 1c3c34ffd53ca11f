#include "input.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

namespace previs::io {

namespace {

std::string_view what_it_is(std::filesystem::file_type type) {
    using enum std::filesystem::file_type;
    switch (type) {
        case directory: return "a directory";
        case fifo: return "a FIFO";
        case character: return "a character device";
        case block: return "a block device";
        case socket: return "a socket";
        default: return "not a plain file";
    }
}

std::string mib(std::uintmax_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

Result<std::uintmax_t> check_input_file(const std::filesystem::path& file, std::string_view kind,
                                        std::uintmax_t max_bytes, std::string_view missing) {
    std::error_code ec;
    // status() follows links and, unlike opening, never blocks on a FIFO.
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status)) return fail(path_text(file) + ": " + std::string(missing));
    if (!std::filesystem::is_regular_file(status))
        return fail(path_text(file) + ": not a regular file (" + std::string(what_it_is(status.type())) + ")");
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec) return fail(path_text(file) + ": cannot read the file's size: " + ec.message());
    if (size > max_bytes)
        return fail(path_text(file) + ": too large: " + std::to_string(size) + " bytes, more than the " +
                    mib(max_bytes) + " a " + std::string(kind) + " may have");
    return size;
}

Result<std::string> read_input_file(const std::filesystem::path& file, std::string_view kind, std::uintmax_t max_bytes,
                                    std::string_view missing) {
    const auto size = check_input_file(file, kind, max_bytes, missing);
    if (!size) return std::unexpected(size.error());
    std::ifstream in(file, std::ios::binary);
    if (!in) return fail(path_text(file) + ": cannot open file");
    // Bounded as it is read too: the file may have grown since it was checked.
    std::string text;
    text.reserve(std::size_t(*size));
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, std::size_t(in.gcount()));
        if (text.size() > max_bytes)
            return fail(path_text(file) + ": too large: more than the " + mib(max_bytes) + " a " + std::string(kind) +
                        " may have");
    }
    if (in.bad()) return fail(path_text(file) + ": cannot read file");
    return text;
}

std::string format_number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string path_text(const std::filesystem::path& path) { return excerpt(path.string(), 240); }

std::string one_line(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\n' && text[i] != '\r') {
            out += text[i];
            continue;
        }
        while (i + 1 < text.size() && (text[i + 1] == '\n' || text[i + 1] == '\r')) ++i;
        if (i + 1 < text.size()) out += "; ";
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

}  // namespace previs::io
