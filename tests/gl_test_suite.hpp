// What the GL tests share: one headless context (EGL; llvmpipe without a GPU) and one renderer
// for a whole suite, made once in SetUpTestSuite; and the GL debug output's errors
// (GL_DEBUG_TYPE_ERROR), each of which fails the test during which GL raised it.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "previs/core/show.hpp"
#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"

namespace previs::test {

// Fails the current test once per GL error raised since the last check, naming its message
// (gl::enable_debug_error_checks must be on for the current context).
inline void expect_no_gl_errors() {
    const gl::DebugErrors errors = gl::take_debug_errors();
    for (const std::string& message : errors.messages) ADD_FAILURE() << "GL error: " << message;
    if (errors.count > errors.messages.size())
        ADD_FAILURE() << "and " << errors.count - errors.messages.size() << " more GL errors";
}

// A frame's stats; a failure of the test, with the renderer's message, where it refused the frame.
inline gl::FrameStats drawn(const Result<gl::FrameStats>& frame) {
    EXPECT_TRUE(frame.has_value()) << frame.error().message;
    return frame.value_or(gl::FrameStats{});
}

// A show with the spots the renderer is given: these suites test the pictures of spots placed
// directly, as the renderer's API takes them (a rig's fixtures become spots through frame_spots,
// which FixtureSpotTest covers).
struct Scene : Show {
    std::vector<Spot> spots;
};

class GlTestSuite : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto c = gl::create_headless_context();
        ASSERT_TRUE(c) << c.error().message;
        context_ = std::move(*c);
        gl::enable_debug_error_checks();
        auto r = gl::Renderer::create();
        ASSERT_TRUE(r) << r.error().message;
        renderer_ = std::make_unique<gl::Renderer>(std::move(*r));
        expect_no_gl_errors();
    }
    static void TearDownTestSuite() {
        renderer_.reset();
        expect_no_gl_errors();
        context_.reset();
    }
    void TearDown() override { expect_no_gl_errors(); }

    static inline std::unique_ptr<gl::Context> context_;
    static inline std::unique_ptr<gl::Renderer> renderer_;
};

}  // namespace previs::test
