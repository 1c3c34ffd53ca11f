#include "previs/io/command_file.hpp"

#include "input.hpp"
#include "previs/core/command_line.hpp"

namespace previs::io {

Result<std::vector<std::string>> read_command_file(const std::filesystem::path& file) {
    PREVIS_TRY(text, read_input_file(file, "command file", kMaxCommandFileBytes, "no such command file"));
    std::vector<std::string> lines;
    std::size_t at = 0;
    for (int number = 1; at < text.size(); ++number) {
        const std::size_t end = std::min(text.find('\n', at), text.size());
        std::string_view line = std::string_view(text).substr(at, end - at);
        at = end + 1;
        if (line.ends_with('\r')) line.remove_suffix(1);  // written on Windows
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string_view::npos || line[first] == '#') continue;
        if (auto parsed = parse_command(line); !parsed)
            return fail(path_text(file) + ":" + std::to_string(number) + ": " + parsed.error().message);
        lines.emplace_back(line);
    }
    return lines;
}

}  // namespace previs::io
