// What the GL tests share: one headless context (EGL; llvmpipe without a GPU) and one renderer
// for a whole suite, made once in SetUpTestSuite.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"

namespace previs::test {

class GlTestSuite : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto c = gl::create_headless_context();
        ASSERT_TRUE(c) << c.error().message;
        context_ = std::move(*c);
        auto r = gl::Renderer::create();
        ASSERT_TRUE(r) << r.error().message;
        renderer_ = std::make_unique<gl::Renderer>(std::move(*r));
    }
    static void TearDownTestSuite() {
        renderer_.reset();
        context_.reset();
    }

    static inline std::unique_ptr<gl::Context> context_;
    static inline std::unique_ptr<gl::Renderer> renderer_;
};

}  // namespace previs::test
