// What the GL tests share: one headless context (EGL; llvmpipe without a GPU) and one renderer
// for a whole suite, made once in SetUpTestSuite.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "previs/core/show.hpp"
#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"

namespace previs::test {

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
