#include "previs/render/program.hpp"

#include <string>
#include <vector>

#include "previs/shaders.hpp"

namespace previs::gl {

namespace {

GLenum stage_of(std::string_view name) {
    if (name.ends_with(".vert")) return GL_VERTEX_SHADER;
    if (name.ends_with(".frag")) return GL_FRAGMENT_SHADER;
    return GL_COMPUTE_SHADER;
}

std::string shader_log(GLuint id) {
    GLint length = 0;
    glGetShaderiv(id, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    glGetShaderInfoLog(id, length, nullptr, log.data());
    return log.c_str();
}

constexpr std::string_view kIncludeExtension = "#extension GL_GOOGLE_include_directive : require";

// The text the driver compiles: `defines` after the #version line (which must stay first), and
// every `#include "NAME"` line replaced by that embedded file, which includes nothing itself. The
// extension line that lets glslangValidator follow the includes is the driver's business no more.
Result<std::string> shader_text(std::string_view name, std::string_view source, std::string_view defines) {
    std::string text;
    bool first = true;
    while (!source.empty()) {
        const std::size_t end = source.find('\n');
        const std::string_view line = source.substr(0, end);
        source = end == std::string_view::npos ? std::string_view{} : source.substr(end + 1);
        if (line.starts_with("#include \"") && line.ends_with('"')) {
            const std::string_view included = line.substr(10, line.size() - 11);
            const auto body = previs::shaders::find(included);
            if (!body)
                return fail("shader " + std::string(name) + ": includes " + std::string(included) + ", not embedded");
            text += *body;
            text += '\n';
        } else if (line != kIncludeExtension) {
            text += line;
            text += '\n';
        }
        if (first) text += defines;
        first = false;
    }
    return text;
}

}  // namespace

Result<Program> build_program(std::initializer_list<std::string_view> shader_names, std::string_view defines) {
    Program program(glCreateProgram());
    std::vector<Shader> shaders;
    std::string names;
    for (std::string_view name : shader_names) {
        const auto source = previs::shaders::find(name);
        if (!source) return fail("shader " + std::string(name) + ": not embedded");
        Shader shader(glCreateShader(stage_of(name)));
        const auto text = shader_text(name, *source, defines);
        if (!text) return std::unexpected(text.error());
        const char* text_ptr = text->c_str();
        const GLint length = GLint(text->size());
        glShaderSource(shader.id(), 1, &text_ptr, &length);
        glCompileShader(shader.id());
        GLint ok = GL_FALSE;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
        if (!ok) return fail("shader " + std::string(name) + ": compile error: " + shader_log(shader.id()));
        glAttachShader(program.id(), shader.id());
        shaders.push_back(std::move(shader));
        names += (names.empty() ? "" : " + ") + std::string(name);
    }
    glLinkProgram(program.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program.id(), length, nullptr, log.data());
        return fail("program " + names + ": link error: " + log.c_str());
    }
    for (const Shader& s : shaders) glDetachShader(program.id(), s.id());
    return program;
}

}  // namespace previs::gl
