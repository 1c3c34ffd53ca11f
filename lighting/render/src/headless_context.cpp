#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstring>
#include <vector>

#include "previs/render/context.hpp"

namespace previs::gl {

namespace {

class EglContext final : public Context {
public:
    EglContext(EGLDisplay display, EGLContext context, std::string platform)
        : display_(display), context_(context), platform_(std::move(platform)) {}
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;
    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    void make_current() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_); }
    std::string platform() const override { return platform_; }

private:
    EGLDisplay display_;
    EGLContext context_;
    std::string platform_;
};

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + n, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// A 4.5 core context on an initialised display, current without a surface; nullptr if refused.
std::unique_ptr<Context> make_context(EGLDisplay display, std::string platform) {
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) return nullptr;
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!has_extension(extensions, "EGL_KHR_surfaceless_context") || !eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(display);
        return nullptr;
    }
    // We render into framebuffer objects only, so no config is needed where the display allows
    // that (Mesa's surfaceless platform offers no configs at all).
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
        const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count == 0) {
            eglTerminate(display);
            return nullptr;
        }
    }
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         4,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
#ifndef NDEBUG
                                         EGL_CONTEXT_OPENGL_DEBUG,
                                         EGL_TRUE,
#endif
                                         EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
    if (context == EGL_NO_CONTEXT) {
        eglTerminate(display);
        return nullptr;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        eglTerminate(display);
        return nullptr;
    }
    return std::make_unique<EglContext>(display, context, std::move(platform));
}

// Hardware devices first; Mesa's software device is left to the surfaceless platform.
std::unique_ptr<Context> try_device_platform() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_device_enumeration") || !has_extension(client, "EGL_EXT_platform_device"))
        return nullptr;
    EGLint count = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return nullptr;
    std::vector<EGLDeviceEXT> devices(std::size_t(count), nullptr);
    eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLDeviceEXT device : devices) {
        const char* device_extensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
        if (has_extension(device_extensions, "EGL_MESA_device_software")) continue;
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
        if (auto context = make_context(display, "EGL device")) return context;
    }
    return nullptr;
}

std::unique_ptr<Context> try_surfaceless_platform() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless")) return nullptr;
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    return make_context(display, "EGL surfaceless");
}

}  // namespace

Result<std::unique_ptr<Context>> create_headless_context() {
    if (auto context = try_device_platform()) return context;
    if (auto context = try_surfaceless_platform()) return context;
    return fail(
        "no headless OpenGL 4.5 core context: neither the EGL device platform nor Mesa's "
        "surfaceless platform gave one (is libegl-mesa0 installed?)");
}

}  // namespace previs::gl
