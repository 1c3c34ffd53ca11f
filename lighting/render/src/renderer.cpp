#include "previs/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>
#include <glm/gtc/type_ptr.hpp>

#include "previs/core/exposure.hpp"
#include "previs/core/light_count.hpp"
#include "previs/core/mip_chain.hpp"
#include "previs/render/program.hpp"
#include "previs/render/spot_buffer.hpp"
#include "shader_locations.hpp"

namespace previs::gl {

namespace {

// The projection views show one spot's steps, without shadows; the haze view is the lit
// picture's air alone.
bool shows_one_spot(const FrameSettings& settings, std::size_t spots) {
    return settings.view != ViewMode::lit && settings.view != ViewMode::haze && spots > 0;
}

constexpr std::array<std::string_view, 5> kViewNames = {"lit", "uv", "gobo", "clip", "haze"};
constexpr std::array<std::string_view, 2> kLookNames = {"standard", "aces"};

constexpr int kTile = 16;  // pixels; must match cull.comp
// The surfaces' and the air's masks are per 8 x 8 part of a tile (cull.comp SUB, scene.frag,
// haze.frag): llvmpipe pays a whole light's shading, or a beam's whole walk through the air, for
// every candidate of the part a pixel is in.
constexpr int kPart = 8;

// FrameSettings::air_scale is 2 by default: the air at half resolution a side, brought up to the
// frame by a depth-aware upsample (haze_composite.frag). A quarter of the pixels is what makes
// haze affordable on a CPU rasteriser; the upsample keeps beam edges and silhouettes.

constexpr std::array<std::string_view, FrameStats::pass_count> kPassNames = {"shadows", "prepass", "culling",
                                                                             "scene",   "haze",    "output"};

// The cosine of a dark spot's cone for cull.comp: above 1, which no real cone's is, so that the
// spot stays out of every tile and costs the scene pass nothing. Must match cull.comp.
constexpr float kDarkCone = 2.0f;

// The radical inverse of i in `base` (Halton): low-discrepancy points in [0, 1).
float radical_inverse(int i, int base) {
    float inverse = 1.0f / float(base), f = inverse, r = 0.0f;
    for (; i > 0; i /= base, f *= inverse) r += f * float(i % base);
    return r;
}

// The standard multisample positions of Direct3D (and of most GL drivers) for 2, 4 and 8 samples,
// in sixteenths of a pixel from its centre: each row and column of the pixel holds one (n-rooks),
// which resolves edges at every angle better than Halton points do at these counts (measured:
// 8 samples' mean error against a box-filtered 4x frame 0.0066 against Halton's 0.0098; at 16 the
// standard pattern did worse, 0.0108 against 0.0072).
constexpr std::array<glm::ivec2, 2> kTwoSamples{{{4, 4}, {-4, -4}}};
constexpr std::array<glm::ivec2, 4> kFourSamples{{{-2, -6}, {6, -2}, {-6, 2}, {2, 6}}};
constexpr std::array<glm::ivec2, 8> kEightSamples{
    {{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}}};
// Sample `sample` of `samples`' offset from the pixel's centre, in pixels: the standard positions
// where there are some, else Halton (2, 3) from its second point, the set moved so that its mean is
// the centre. Either way the samples' mean is the pixel's box-filtered picture.
glm::vec2 sample_offset(int sample, int samples) {
    const auto standard = [&](const auto& positions) { return glm::vec2(positions[std::size_t(sample)]) / 16.0f; };
    switch (samples) {
        case 1: return glm::vec2(0.0f);
        case 2: return standard(kTwoSamples);
        case 4: return standard(kFourSamples);
        case 8: return standard(kEightSamples);
        default: break;
    }
    const auto point = [](int i) { return glm::vec2(radical_inverse(i + 1, 2), radical_inverse(i + 1, 3)); };
    glm::vec2 mean(0.0f);
    for (int i = 0; i < samples; ++i) mean += point(i) / float(samples);
    return point(sample) - mean;
}

// How a frame of `samples` samples the air: in how many of them, each taking what share of
// haze.frag's steps along its rays (u_step_share). Against a reference quiet enough to tell (the 4x
// frame at 4 samples, `previs bench --aa`) the air's error is along its rays more than across the
// pixel (it is drawn at half resolution and brought up smoothly), and a ray costs its steps as well
// as its candidate cones, so at 4 and 8 samples two of them draw it, each with the steps of several
// single frames (2 at 4 samples: in all as many as four single frames, as before; 2.5 at 8: five), and
// the other samples only attenuate their surfaces. Measured on the demo's cue 4 at 1920x1080, 8
// samples' error ratio from FOH and on a gobo close-up (goal 0.25), and the CPU time of an 8-sample
// FOH still (`previs stills`, alternated, load about 2): the air at every sample, half the steps
// each (before) 0.252 and 0.205, 4143 ms; in 4 samples, all the steps each, 0.253 and 0.205; in 4,
// twice the steps, 0.249 and 0.179 (6.4x one sample's time in-process, before 3.9x: steps cost); in
// 2, twice, 0.250 and 0.205, 3804 ms; in 2, three times, 0.248 and 0.187, 4124 ms; in 2, four
// times, 0.247 and 0.179 (0.96x before's time, under load). With the later samples' edges as now
// (the bend, the sums in one pass): in 2, twice, 0.2500 and 0.190; three times, 0.248 and 0.167;
// two and a half (now), 0.249 and 0.176, a sixth of the two air passes' steps less (the air was
// 42 % of an 8-sample still). One sample with six times the steps,
// its rays moved back to the pixels' centres (tried), 0.2500 and 0.170 for no time the noise let
// through, and the air's edges in front of a silhouette as one sample's depths draw them (a beam's
// edge along a wall's top lost in a row of pixels: 205 of 255 off). Other counts (Halton's points,
// whose halves are not centred on the pixel) draw the air at every sample, together with as many
// steps as four single frames; so do the progressive sum and FrameSettings::air_every_sample.
struct AirSampling {
    int samples = 1;          // that draw the air
    float step_share = 1.0f;  // of haze.frag's steps each of them takes
};
AirSampling air_sampling_of(int samples, bool every_sample) {
    if (!every_sample && samples == 4) return {2, 2.0f};
    if (!every_sample && samples == 8) return {2, 2.5f};
    return {samples, std::min(1.0f, 4.0f / float(samples))};
}

// Sample `sample`'s place among the `air` samples of a frame of `samples` that draw the air, or -1
// where it draws none: of 4 and of 8 the two standard positions whose mean is the pixel's centre
// ((-2, -6) and (2, 6) sixteenths; (1, -3) and (-1, 3)), so that the air is where the surfaces are.
int second_air_sample(int samples) { return samples == 4 ? 3 : 1; }
int air_index_of(int sample, int samples, int air) {
    if (air >= samples) return sample;
    assert(air == 2 && (samples == 4 || samples == 8));
    return sample == 0 ? 0 : sample == second_air_sample(samples) ? 1 : -1;
}

// The sample drawn k-th: in index order, but where only two samples draw the air the second of
// them is drawn last. The samples between draw their depths at the first one's edges alone (far
// elsewhere), so the frame's last depths, through which the kept surfaces are seen, are a whole
// sample's.
int sample_drawn(int k, int samples, int air) {
    if (air >= samples) return k;
    const int second = second_air_sample(samples);
    return k < second ? k : k == samples - 1 ? second : k + 1;
}

// The same as a clip-space translation of a frame of `size` pixels.
glm::mat4 sample_jitter(int sample, int samples, glm::ivec2 size) {
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(2.0f * sample_offset(sample, samples) / glm::vec2(size), 0.0f, 1.0f);
    return m;
}

// The stencil test of a pass held to the first sample's edges (stencil 1, keep_first_surfaces), or
// with GL_NOTEQUAL to the pixels between them; it writes no stencil.
void test_stencil_against_edges(GLenum func) {
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(func, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

// A level of a gobo's layer as RGBA texels, into `texels` (one buffer for all the levels: a process
// pays the first touch of fresh memory, and the gobos' levels came to 86 MB). Rows are flipped on
// upload because GL puts v = 0 at the bottom while images start at the top: the image's top stays
// the gobo's up.
void gobo_level_texels(const Image& level, std::vector<float>& texels) {
    texels.resize(std::size_t(level.width) * level.height * 4);
    for (int y = 0; y < level.height; ++y) {
        for (int x = 0; x < level.width; ++x) {
            float* t = &texels[(std::size_t(y) * level.width + x) * 4];
            for (int c = 0; c < 3; ++c) t[c] = level.at(x, level.height - 1 - y, c);
            t[3] = 1.0f;
        }
    }
}

}  // namespace

glm::ivec2 gobo_layer_size(std::span<const Gobo> gobos) {
    glm::ivec2 size{1, 1};
    for (const Gobo& g : gobos) size = glm::max(size, glm::ivec2(g.image.width, g.image.height));
    return glm::min(size, glm::ivec2(kMaxGoboLayerSize));
}

std::optional<ViewMode> parse_view_mode(std::string_view name) {
    for (std::size_t i = 0; i < kViewNames.size(); ++i)
        if (kViewNames[i] == name) return ViewMode(i);
    return std::nullopt;
}

std::string_view view_mode_name(ViewMode mode) { return kViewNames[std::size_t(mode)]; }

std::optional<DisplayLook> parse_display_look(std::string_view name) {
    for (std::size_t i = 0; i < kLookNames.size(); ++i)
        if (kLookNames[i] == name) return DisplayLook(i);
    return std::nullopt;
}

std::string_view display_look_name(DisplayLook look) { return kLookNames[std::size_t(look)]; }

std::string_view pass_name(FrameStats::Pass pass) { return kPassNames[std::size_t(pass)]; }

Result<Renderer> Renderer::create() {
    Renderer r;
    auto scene = build_program({"scene.vert", "scene.frag"});
    if (!scene) return std::unexpected(scene.error());
    auto full = build_program({"scene.vert", "scene.frag"}, "#define FULL_OPTICS\n");
    if (!full) return std::unexpected(full.error());
    auto depth = build_program({"scene.vert", "depth.frag"});
    if (!depth) return std::unexpected(depth.error());
    auto cull = build_program({"cull.comp"});
    if (!cull) return std::unexpected(cull.error());
    auto haze = build_program({"fullscreen.vert", "haze.frag"});
    if (!haze) return std::unexpected(haze.error());
    auto haze_full = build_program({"fullscreen.vert", "haze.frag"}, "#define FULL_OPTICS\n");
    if (!haze_full) return std::unexpected(haze_full.error());
    auto composite = build_program({"fullscreen.vert", "haze_composite.frag"});
    if (!composite) return std::unexpected(composite.error());
    auto sample_sum = build_program({"fullscreen.vert", "haze_composite.frag"}, "#define SAMPLE_SUM\n");
    if (!sample_sum) return std::unexpected(sample_sum.error());
    auto output = build_program({"fullscreen.vert", "tonemap.frag"});
    if (!output) return std::unexpected(output.error());
    auto accumulate = build_program({"fullscreen.vert", "accumulate.frag"});
    if (!accumulate) return std::unexpected(accumulate.error());
    auto edge_mask = build_program({"fullscreen.vert", "edge_mask.frag"});
    if (!edge_mask) return std::unexpected(edge_mask.error());
    auto recentre = build_program({"fullscreen.vert", "recentre.frag"});
    if (!recentre) return std::unexpected(recentre.error());
    auto edge_stencil = build_program({"fullscreen.vert", "edge_stencil.frag"});
    if (!edge_stencil) return std::unexpected(edge_stencil.error());
    r.scene_program_ = std::move(*scene);
    r.scene_full_optics_program_ = std::move(*full);
    r.depth_program_ = std::move(*depth);
    r.cull_program_ = std::move(*cull);
    r.haze_program_ = std::move(*haze);
    r.haze_full_optics_program_ = std::move(*haze_full);
    r.haze_composite_program_ = std::move(*composite);
    r.sample_sum_program_ = std::move(*sample_sum);
    r.output_program_ = std::move(*output);
    r.accumulate_program_ = std::move(*accumulate);
    r.edge_mask_program_ = std::move(*edge_mask);
    r.recentre_program_ = std::move(*recentre);
    r.edge_stencil_program_ = std::move(*edge_stencil);
    r.empty_vertex_array_ = create_vertex_array();
    auto bodies = FixtureBodies::create();
    if (!bodies) return std::unexpected(bodies.error());
    r.bodies_.emplace(std::move(*bodies));
    auto glare = Glare::create();
    if (!glare) return std::unexpected(glare.error());
    r.glare_.emplace(std::move(*glare));
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &r.max_storage_block_);
    // The air pass reads the spots as texels (spot_texels.glsl): all kMaxLights of them must fit.
    GLint texels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    constexpr std::size_t kSpotTexels = sizeof(SpotGpu) / sizeof(glm::vec4);
    if (std::size_t(texels) < kMaxLights * kSpotTexels)
        return fail("this GL's buffer textures hold " + std::to_string(texels) + " texels, fewer than the " +
                    std::to_string(kMaxLights * kSpotTexels) + " the air pass reads " + std::to_string(kMaxLights) +
                    " spots from");
    return r;
}

void Renderer::load(const Show& show) {
    venue_.upload(show.venue);
    shadows_.invalidate();

    // Gobos: one texture array, mipmapped, clamped to a black border (outside is only metal).
    const glm::ivec2 size = gobo_layer_size(show.gobos);
    const auto layers = GLsizei(std::max<std::size_t>(show.gobos.size(), 1));
    const auto levels = GLsizei(mip_levels(size.x, size.y));
    gobo_array_ = create_texture(GL_TEXTURE_2D_ARRAY);
    const GLuint t = gobo_array_.id();
    glTextureStorage3D(t, levels, GL_RGBA16F, size.x, size.y, layers);
    gobo_aspect_.clear();
    gobo_texels_ = float(std::max(size.x, size.y));
    std::vector<float> texels;
    for (std::size_t i = 0; i < show.gobos.size(); ++i) {
        const Image& image = show.gobos[i].image;
        // The image resampled over the whole layer (where it is not the layer's size), then its mip
        // chain (core mip_chain.hpp: not glGenerateTextureMipmap, whose blits took 75 of the 90 ms
        // the gobos took in a `previs render`).
        Image level;
        const Image* source = &image;
        if (image.width != size.x || image.height != size.y) source = &(level = resample(image, size.x, size.y));
        for (GLint l = 0; l < levels; ++l) {
            if (l > 0) source = &(level = next_mip_level(*source));
            gobo_level_texels(*source, texels);
            glTextureSubImage3D(t, l, 0, 0, GLint(i), source->width, source->height, 1, GL_RGBA, GL_FLOAT,
                                texels.data());
        }
        gobo_aspect_.push_back(image.aspect());
    }
    const float black[4] = {0, 0, 0, 0};
    glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTextureParameterfv(t, GL_TEXTURE_BORDER_COLOR, black);
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

void Renderer::resize_targets(glm::ivec2 size) {
    if (size == target_size_) return;
    target_size_ = size;
    scene_color_ = create_texture(GL_TEXTURE_2D);
    scene_depth_ = create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(scene_color_.id(), 1, GL_RGBA32F, size.x, size.y);
    // With a stencil: the later samples of an anti-aliased frame shade only where it marks an edge.
    glTextureStorage2D(scene_depth_.id(), 1, GL_DEPTH32F_STENCIL8, size.x, size.y);
    scene_framebuffer_ = create_framebuffer();
    glNamedFramebufferTexture(scene_framebuffer_.id(), GL_COLOR_ATTACHMENT0, scene_color_.id(), 0);
    glNamedFramebufferTexture(scene_framebuffer_.id(), GL_DEPTH_STENCIL_ATTACHMENT, scene_depth_.id(), 0);
    scene_color_framebuffer_ = create_framebuffer();
    glNamedFramebufferTexture(scene_color_framebuffer_.id(), GL_COLOR_ATTACHMENT0, scene_color_.id(), 0);
    sum_color_ = {};  // made at the size when a frame of several samples needs it (make_sum_target)
    sum_stencil_ = {};
    sum_framebuffer_ = {};
    surfaces_ = {};
    surfaces_framebuffer_ = {};
    edges_ = {};
    edges_framebuffer_ = {};
    progressive_samples_ = 0;
}

void Renderer::make_sum_target() {
    if (sum_color_) return;
    sum_color_ = create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(sum_color_.id(), 1, GL_RGBA32F, target_size_.x, target_size_.y);
    sum_stencil_ = create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(sum_stencil_.id(), 1, GL_STENCIL_INDEX8, target_size_.x, target_size_.y);
    sum_framebuffer_ = create_framebuffer();
    glNamedFramebufferTexture(sum_framebuffer_.id(), GL_COLOR_ATTACHMENT0, sum_color_.id(), 0);
    glNamedFramebufferTexture(sum_framebuffer_.id(), GL_STENCIL_ATTACHMENT, sum_stencil_.id(), 0);
    glNamedFramebufferTexture(scene_color_framebuffer_.id(), GL_STENCIL_ATTACHMENT, sum_stencil_.id(), 0);
}

void Renderer::add_seen(GLuint source, GLuint framebuffer, SumPixels pixels, float weight, const AirView& seen,
                        bool add) {
    fullscreen_into(framebuffer, add);
    // A pass that adds surfaces alone tells the pixels apart by the stencil (edge_stencil.frag's), which
    // llvmpipe tests before it runs the shader; one that adds the air too runs at every pixel.
    const bool air = seen.air_weight > 0.0f;
    const bool stencilled = pixels == SumPixels::between_edges || (pixels == SumPixels::edges && !air);
    if (stencilled) test_stencil_against_edges(pixels == SumPixels::edges ? GL_EQUAL : GL_NOTEQUAL);
    const GLuint k = sample_sum_program_.id();
    glUseProgram(k);
    set_air_view(k, seen);
    glProgramUniform1f(k, haze_loc::weight, weight);
    glProgramUniform1i(k, haze_loc::edges_only, pixels == SumPixels::edges && air);
    glProgramUniform1i(k, haze_loc::air_alone, seen.air_alone);
    glBindTextureUnit(kSurfacesUnit, source);
    glBindTextureUnit(kEdgesUnit, pixels == SumPixels::edges && air ? edges_.id() : 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
}

void Renderer::keep_first_surfaces(float exposure, glm::vec2 offset, int samples, bool count_edges) {
    if (!surfaces_) {
        surfaces_ = create_texture(GL_TEXTURE_2D);
        glTextureStorage2D(surfaces_.id(), 1, GL_RGBA32F, target_size_.x, target_size_.y);
        surfaces_framebuffer_ = create_framebuffer();
        glNamedFramebufferTexture(surfaces_framebuffer_.id(), GL_COLOR_ATTACHMENT0, surfaces_.id(), 0);
        edges_ = create_texture(GL_TEXTURE_2D);
        glTextureStorage2D(edges_.id(), 1, GL_R8, target_size_.x, target_size_.y);
        edges_framebuffer_ = create_framebuffer();
        glNamedFramebufferTexture(edges_framebuffer_.id(), GL_COLOR_ATTACHMENT0, edges_.id(), 0);
        glNamedFramebufferTexture(edges_framebuffer_.id(), GL_STENCIL_ATTACHMENT, scene_depth_.id(), 0);
    }
    fullscreen_into(surfaces_framebuffer_.id(), false);
    const GLuint k = recentre_program_.id();
    glUseProgram(k);
    const glm::vec2 shift = offset * float(samples) / float(samples - 1);
    glProgramUniform2f(k, recentre_loc::shift, shift.x, shift.y);
    glBindTextureUnit(0, scene_color_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    // The edges as 1 in edges_ and in the scene target's stencil, which the later samples' scene
    // pass tests before it shades: llvmpipe then skips the pixels between the edges, which a discard
    // in the shader did not (its lanes ran the lights' loops all the same). The depth clears of the
    // later samples leave the stencil as it is.
    const float none[4] = {0, 0, 0, 0};
    const GLint no_edge = 0;
    glStencilMask(0xFF);
    glClearNamedFramebufferfv(edges_framebuffer_.id(), GL_COLOR, 0, none);
    glClearNamedFramebufferiv(edges_framebuffer_.id(), GL_STENCIL, 0, &no_edge);
    glBindFramebuffer(GL_FRAMEBUFFER, edges_framebuffer_.id());  // fullscreen_into set the rest of the state
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    const GLuint e = edge_mask_program_.id();
    glUseProgram(e);
    glProgramUniform1f(e, edge_mask_loc::exposure, exposure);
    glBindTextureUnit(0, scene_color_.id());
    if (count_edges) {
        if (!edge_count_) edge_count_ = create_query(GL_SAMPLES_PASSED);
        glBeginQuery(GL_SAMPLES_PASSED, edge_count_.id());
    }
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (count_edges) glEndQuery(GL_SAMPLES_PASSED);

    // The same edges in the sum's stencil, for the passes that add the later samples' surfaces
    // (the sum's own: a depth texture's stencil cannot be tested by a pass that reads its depths).
    make_sum_target();
    glClearNamedFramebufferiv(sum_framebuffer_.id(), GL_STENCIL, 0, &no_edge);
    glBindFramebuffer(GL_FRAMEBUFFER, sum_framebuffer_.id());
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glUseProgram(edge_stencil_program_.id());
    glBindTextureUnit(kEdgesUnit, edges_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_STENCIL_TEST);
}

void Renderer::fullscreen_into(GLuint framebuffer, bool add) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, target_size_.x, target_size_.y);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (add) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);
    } else {
        glDisable(GL_BLEND);
    }
    glBindVertexArray(empty_vertex_array_.id());
}

void Renderer::copy_color(GLuint source, GLuint framebuffer, float weight, bool add) {
    fullscreen_into(framebuffer, add);
    const GLuint a = accumulate_program_.id();
    glUseProgram(a);
    glProgramUniform1f(a, accumulate_loc::weight, weight);
    glBindTextureUnit(0, source);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_BLEND);
}

void Renderer::resize_air(glm::ivec2 size) {
    if (size == air_size_) return;
    air_size_ = size;
    air_color_ = create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(air_color_.id(), 1, GL_RGBA32F, size.x, size.y);
    air_framebuffer_ = create_framebuffer();
    glNamedFramebufferTexture(air_framebuffer_.id(), GL_COLOR_ATTACHMENT0, air_color_.id(), 0);
}

std::vector<SpotGpu> Renderer::pack_spots(std::span<const Spot> frame_spots, const Aabb& air_box) const {
    std::vector<SpotGpu> spots;
    spots.reserve(frame_spots.size());
    for (const Spot& spot : frame_spots) spots.push_back(pack_spot(spot, gobo_aspect_[spot.gobo_index], air_box));
    return spots;
}

int Renderer::refine_shadows(std::span<const Spot> frame_spots, const FrameSettings& settings, std::size_t texels) {
    if (shadows_.coarse_maps() == 0 || !settings.shadows || shows_one_spot(settings, frame_spots.size()) ||
        frame_spots.size() > kMaxLights)
        return shadows_.coarse_maps();
    std::vector<SpotGpu> spots = pack_spots(frame_spots, air_bounds(venue_.bounds(), frame_spots));
    if (shadows_.update(spots, venue_, depth_program_.id(), settings.max_shadow_maps, 1.0f, texels) > 0) {
        // As the output pass leaves it for what the window draws next (ImGui shares the context).
        glDisable(GL_DEPTH_TEST);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    return shadows_.coarse_maps();
}

Result<FrameStats> Renderer::render(const Show& show, std::span<const Spot> frame_spots, const Camera& camera,
                                    const FrameSettings& settings, GLuint target_framebuffer) {
    // The last guard of the light limit: what the buffers below are sized for, and tested with.
    if (frame_spots.size() > kMaxLights)
        return fail(std::to_string(frame_spots.size()) + " spots, more than the " + std::to_string(kMaxLights) +
                    " the renderer draws");
    // Tile culling: per 8 x 8 part of a 16 x 16 tile a bit mask of the spots that can reach it (the
    // surfaces' and, in haze, the air's), 32 a word, led by summary words (one bit a word; cull.comp).
    const glm::ivec2 tiles = (settings.size + kTile - 1) / kTile;
    const int words = std::max(1, int((frame_spots.size() + 31) / 32));
    const std::size_t mask_words = std::size_t(tiles.x) * tiles.y * std::size_t((words + 31) / 32 + words);
    constexpr int kParts = (kTile / kPart) * (kTile / kPart);  // masks a tile, of each kind
    const int parts_x = tiles.x * (kTile / kPart);             // parts a row, as scene.frag and haze.frag count them
    const std::size_t surface_mask_words = kParts * mask_words;
    if (GLint64(surface_mask_words * sizeof(std::uint32_t)) > max_storage_block_)
        return fail("the tile masks of " + std::to_string(frame_spots.size()) + " spots at " +
                    std::to_string(settings.size.x) + "x" + std::to_string(settings.size.y) + " take " +
                    std::to_string(surface_mask_words * sizeof(std::uint32_t)) + " bytes, more than this GL's " +
                    std::to_string(max_storage_block_) + " for a storage block");
    resize_targets(settings.size);
    FrameStats stats;

    // Spots: re-packed every frame, they are what the UI, cues and the network change. Their
    // frusta and the camera's span the air's box, not the venue's alone: a rig hung above a
    // plot's floor plane keeps its beams from the lens down.
    const Aabb air_box = air_bounds(venue_.bounds(), frame_spots);
    std::vector<SpotGpu> spots = pack_spots(frame_spots, air_box);
    if (spots.size() > spot_capacity_ || !spot_buffer_) {
        spot_capacity_ = std::max<std::size_t>(spots.size(), 8);
        spot_buffer_ = create_buffer();
        glNamedBufferStorage(spot_buffer_.id(), GLsizeiptr(spot_capacity_ * sizeof(SpotGpu)), nullptr,
                             GL_DYNAMIC_STORAGE_BIT);
        spot_texels_ = create_texture(GL_TEXTURE_BUFFER);
        glTextureBuffer(spot_texels_.id(), GL_RGBA32F, spot_buffer_.id());
        cull_cones_ = create_buffer();
        glNamedBufferStorage(cull_cones_.id(), GLsizeiptr(2 * spot_capacity_ * sizeof(glm::vec4)), nullptr,
                             GL_DYNAMIC_STORAGE_BIT);
        cull_cone_texels_ = create_texture(GL_TEXTURE_BUFFER);
        glTextureBuffer(cull_cone_texels_.id(), GL_RGBA32F, cull_cones_.id());
    }

    // Timestamps between the passes, when profiling.
    int mark = 0;
    bool sampling = true;  // false past the first sample: the later ones' time falls to the output pass
    const auto timestamp = [&] {
        if (!settings.profile || !sampling) return;
        if (!timestamps_[mark]) timestamps_[mark] = create_query(GL_TIMESTAMP);
        glQueryCounter(timestamps_[mark++].id(), GL_TIMESTAMP);
    };
    timestamp();

    const bool debug_view = shows_one_spot(settings, spots.size());
    // The shadow maps first: they give each spot its layer (frame.z), which the upload carries.
    if (settings.shadows && !debug_view)
        stats.shadow_layers_rendered =
            shadows_.update(spots, venue_, depth_program_.id(), settings.max_shadow_maps, settings.shadow_share);
    if (!spots.empty())
        glNamedBufferSubData(spot_buffer_.id(), 0, GLsizeiptr(spots.size() * sizeof(SpotGpu)), spots.data());

    timestamp();

    const float aspect = float(settings.size.x) / float(settings.size.y);
    const glm::mat4 unjittered = camera_projection(camera, aspect, air_box) * camera_view(camera);
    // Tile culling's buffers (the masks' size is checked above).
    if (mask_words > tile_mask_words_) {
        tile_mask_words_ = mask_words;
        tile_masks_ = create_buffer();
        glNamedBufferStorage(tile_masks_.id(), GLsizeiptr(surface_mask_words * sizeof(std::uint32_t)), nullptr, 0);
        air_masks_ = create_buffer();
        glNamedBufferStorage(air_masks_.id(), GLsizeiptr(surface_mask_words * sizeof(std::uint32_t)), nullptr, 0);
    }
    // The air is drawn in the lit view when there is haze (clear air costs nothing), and always in
    // the haze view, which shows it alone.
    const Atmosphere& air = settings.atmosphere;
    const bool hazy = !debug_view && (!air.clear() || settings.view == ViewMode::haze);
    std::vector<glm::vec4> cones;
    cones.reserve(2 * spots.size());
    for (const SpotGpu& s : spots) {
        cones.emplace_back(glm::vec3(s.position_intensity), lights(s) ? s.cone_cull.x : kDarkCone);
        cones.emplace_back(glm::vec3(s.direction_inv_scale), s.cone_cull.y);
    }
    if (!cones.empty())
        glNamedBufferSubData(cull_cones_.id(), 0, GLsizeiptr(cones.size() * sizeof(glm::vec4)), cones.data());

    // Each sample a whole picture of the same instant, moved by a part of a pixel; the shadow maps,
    // the spots and the cones are the frame's. Several are summed in linear light (sum_color_) and
    // their mean is put back in the scene target, where the output pass and the readbacks find it.
    const int samples = std::clamp(settings.samples, 1, kMaxSamples);
    const float footprint = 1.0f / std::sqrt(float(samples));
    // The air in only some of the samples (air_sampling_of), its light weighted by samples over
    // them; a progressive sum draws it at every sample, so that each of its pictures is a mean.
    const AirSampling air_sampling =
        air_sampling_of(samples, settings.air_every_sample || settings.progressive_sample >= 0);
    // Progressively one sample: the next of the sum kept, or the first when it is not that one.
    const bool progressive = samples > 1 && settings.progressive_sample >= 0;
    const bool continued = settings.progressive_sample == progressive_samples_ && progressive_samples_ < samples;
    const int first = progressive && continued ? progressive_samples_ : 0;
    const int end = progressive ? first + 1 : samples;
    // The samples after the first shade the surfaces again only at the first one's edges
    // (edge_mask.frag): the scene pass is about 40 % of a frame in haze, and most pixels are smooth
    // over their area; between the edges the first sample's surfaces, kept, stand for theirs (the
    // haze's attenuation is as smooth there). A progressive sum keeps its first sample's surfaces
    // between its frames.
    const bool adaptive = samples > 1 && !settings.shade_every_sample;
    const float exposure = exposure_from_ev100(settings.exposure_ev100.value_or(show.exposure_ev100));
    // A sample's surfaces seen through the air: over the scene target in a frame of one sample,
    // added to the samples' sum in a frame of several.
    const auto seen_through_air = [&](const glm::mat4& inverse_view_projection, float air_weight) {
        return AirView{inverse_view_projection,
                       camera.position,
                       settings.air_scale,
                       hazy ? air.extinction_per_m() : 0.0f,
                       air_weight,
                       settings.view == ViewMode::haze};
    };
    glm::mat4 view_projection = unjittered;
    for (int k = first; k < end; ++k) {
        const int sample = sample_drawn(k, samples, air_sampling.samples);
        const bool edges_only = adaptive && sample > 0 && surfaces_;
        const int air_index = hazy ? air_index_of(sample, samples, air_sampling.samples) : -1;
        // A later sample that draws no air needs its depths at the edges alone: it shades nothing
        // between them, so its culling need not see them there, and no air is drawn through them
        // (sample_drawn draws the last sample whole).
        const bool edge_depths = edges_only && air_index < 0;
        // Every pass sets all the state it relies on (ImGui shares the window's context).
        view_projection = sample_jitter(sample, samples, settings.size) * unjittered;
        glBindFramebuffer(GL_FRAMEBUFFER, scene_framebuffer_.id());
        glViewport(0, 0, settings.size.x, settings.size.y);
        glDisable(GL_BLEND);
        glDisable(GL_SCISSOR_TEST);
        glDisable(GL_CULL_FACE);  // thin planes and masking are seen from both sides
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_STENCIL_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);                       // clears obey the masks: the air pass leaves depth writes off
        const float clear_color[4] = {0, 0, 0, 0};  // alpha: no illuminance where nothing is
        const float clear_depth = 1.0f;
        glClearNamedFramebufferfv(scene_framebuffer_.id(), GL_COLOR, 0, clear_color);
        glClearNamedFramebufferfv(scene_framebuffer_.id(), GL_DEPTH, 0, &clear_depth);  // the stencil kept

        // Depth prepass: the scene pass then shades each pixel once, and the culling sees depths.
        // A later sample's passes only at the edges (the stencil's test): its prepass and bodies
        // with its depths there alone, its scene pass in every later sample.
        if (edge_depths) test_stencil_against_edges(GL_EQUAL);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glUseProgram(depth_program_.id());
        glProgramUniformMatrix4fv(depth_program_.id(), scene_loc::view_projection, 1, GL_FALSE,
                                  glm::value_ptr(view_projection));
        venue_.draw(depth_program_.id(), false);

        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        timestamp();

        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSpotsBinding, spot_buffer_.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kTileMasksBinding, tile_masks_.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kAirMasksBinding, air_masks_.id());
        const GLuint c = cull_program_.id();
        glUseProgram(c);
        const glm::mat4 inverse_view_projection = glm::inverse(view_projection);
        glProgramUniformMatrix4fv(c, cull_loc::inverse_view_projection, 1, GL_FALSE,
                                  glm::value_ptr(inverse_view_projection));
        glProgramUniform1i(c, cull_loc::spot_count, debug_view ? 0 : GLint(spots.size()));
        glProgramUniform1i(c, cull_loc::words, words);
        glProgramUniform2i(c, cull_loc::tiles, tiles.x, tiles.y);
        glProgramUniform3fv(c, cull_loc::eye, 1, glm::value_ptr(camera.position));
        // The air's masks only for a sample that draws the air (the others read none).
        glProgramUniform1i(c, cull_loc::air, air_index >= 0);
        glProgramUniform1i(c, cull_loc::air_every_spot, !settings.air_masks);
        glBindTextureUnit(kDepthUnit, scene_depth_.id());
        glBindTextureUnit(kConeTexelsUnit, cull_cone_texels_.id());
        glDispatchCompute(GLuint(tiles.x + 7) / 8, GLuint(tiles.y + 7) / 8, 1);  // 8 x 8 tiles a group
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        timestamp();

        // Scene pass. The fixtures first, on the prepass's depths: where one stands in front of the
        // venue, the venue then fails its depth test and is not shaded. They skip the prepass and the
        // culling, as they are shaded by house light and their own glow only (body.frag).
        if (settings.bodies)
            bodies_->draw(frame_spots, view_projection, camera.position, settings.size.y, show.house_lux);
        glDepthFunc(GL_EQUAL);
        glDepthMask(GL_FALSE);
        if (edges_only) test_stencil_against_edges(GL_EQUAL);
        const bool full_optics = std::any_of(frame_spots.begin(), frame_spots.end(), [](const Spot& s) {
            return s.optics.gobo2.has_value() || s.optics.prism_facets > 1;
        });
        const GLuint p = full_optics ? scene_full_optics_program_.id() : scene_program_.id();
        glUseProgram(p);
        glBindTextureUnit(kGoboUnit, gobo_array_.id());
        glBindTextureUnit(kShadowUnit, shadows_.texture());
        glProgramUniformMatrix4fv(p, scene_loc::view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
        glProgramUniform3fv(p, scene_loc::eye, 1, glm::value_ptr(camera.position));
        glProgramUniform1i(p, scene_loc::spot_count, GLint(spots.size()));
        glProgramUniform1i(p, scene_loc::view, debug_view ? GLint(settings.view) : 0);
        glProgramUniform1i(p, scene_loc::debug_spot,
                           GLint(std::min(settings.debug_spot, std::max<std::size_t>(spots.size(), 1) - 1)));
        glProgramUniform1f(p, scene_loc::house_lux, show.house_lux);
        glProgramUniform1i(p, scene_loc::tiles_x, parts_x);
        glProgramUniform1i(p, scene_loc::words, words);
        glProgramUniform1i(p, scene_loc::shadows_on, settings.shadows && shadows_.texture() != 0);
        glProgramUniform1f(p, scene_loc::extinction, hazy ? air.extinction_per_m() : 0.0f);
        glProgramUniform1f(p, scene_loc::footprint, footprint);
        venue_.draw(p, true);
        glDisable(GL_STENCIL_TEST);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
        const AirView seen = seen_through_air(inverse_view_projection,
                                              air_index < 0 ? 0.0f : float(samples) / float(air_sampling.samples));
        if (adaptive && sample == 0)
            keep_first_surfaces(exposure, sample_offset(0, samples), samples, settings.profile);
        timestamp();

        if (air_index >= 0)
            draw_air(camera, inverse_view_projection, settings, full_optics, parts_x, words,
                     float(air_index) / float(air_sampling.samples), air_sampling.step_share);
        if (samples == 1 && hazy) composite_air(seen);
        if (samples > 1) {
            make_sum_target();
            add_seen(scene_color_.id(), sum_framebuffer_.id(), edges_only ? SumPixels::edges : SumPixels::all,
                     1.0f / float(samples), seen, sample > 0);
        }
        timestamp();
        sampling = false;  // the passes' timestamps are the first sample's
    }
    // The mean of the samples summed so far: exactly the whole frame's once all are in. Between the
    // edges the kept surfaces stand for every sample after the first, added here (not in the sum, so
    // that a progressive sum ends as the whole frame, texel for texel), seen through the air from
    // the last sample's depths.
    if (samples > 1) {
        copy_color(sum_color_.id(), scene_color_framebuffer_.id(), float(samples) / float(end), false);
        if (adaptive && end > 1) {
            add_seen(surfaces_.id(), scene_color_framebuffer_.id(), SumPixels::between_edges,
                     float(end - 1) / float(end), seen_through_air(glm::inverse(view_projection), 0.0f), true);
        }
    }
    if (samples > 1) progressive_samples_ = progressive ? end : 0;
    stats.samples_in_picture = progressive ? end : samples;
    sampling = true;

    // Output pass, with the glare of what over-exposes in the lit view.
    const bool glare = settings.glare && settings.view == ViewMode::lit && !debug_view;
    if (glare) glare_->build(scene_color_.id(), settings.size, exposure, empty_vertex_array_.id());
    glBindFramebuffer(GL_FRAMEBUFFER, target_framebuffer);
    glViewport(settings.origin.x, settings.origin.y, settings.size.x, settings.size.y);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);  // the shader encodes
    const GLuint o = output_program_.id();
    glUseProgram(o);
    glBindVertexArray(empty_vertex_array_.id());
    const GLint mode = !debug_view ? 0 : settings.view == ViewMode::uv ? 1 : 2;
    glProgramUniform1i(o, output_loc::mode, mode);
    glProgramUniform2i(o, output_loc::origin, settings.origin.x, settings.origin.y);
    glProgramUniform1i(o, output_loc::look, settings.look == DisplayLook::aces ? 1 : 0);
    glProgramUniform1f(o, output_loc::exposure, exposure);
    // The finest level holds the sum of the levels' blurs: their mean, times the share spread.
    glProgramUniform1f(o, output_loc::glare_gain, glare ? kGlareShare / float(kGlareLevels) : 0.0f);
    glBindTextureUnit(0, scene_color_.id());
    glBindTextureUnit(1, glare ? glare_->texture() : 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    timestamp();
    if (settings.profile) {
        std::array<GLuint64, FrameStats::pass_count + 1> t{};
        for (std::size_t i = 0; i < t.size(); ++i) glGetQueryObjectui64v(timestamps_[i].id(), GL_QUERY_RESULT, &t[i]);
        for (std::size_t i = 0; i < FrameStats::pass_count; ++i) stats.pass_ms[i] = double(t[i + 1] - t[i]) * 1e-6;
        if (adaptive && first == 0) {
            GLuint64 edges = 0;
            glGetQueryObjectui64v(edge_count_.id(), GL_QUERY_RESULT, &edges);
            stats.edge_share = double(edges) / (double(settings.size.x) * double(settings.size.y));
        }
    }
    return stats;
}

void Renderer::draw_air(const Camera& camera, const glm::mat4& inverse_view_projection, const FrameSettings& settings,
                        bool full_optics, int parts_x, int words, float stratum, float step_share) {
    const Atmosphere& air = settings.atmosphere;
    assert(settings.air_scale >= 1);
    const int scale = settings.air_scale;
    const glm::ivec2 air_size = (settings.size + scale - 1) / scale;
    resize_air(air_size);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    glBindVertexArray(empty_vertex_array_.id());
    glBindTextureUnit(kGoboUnit, gobo_array_.id());
    glBindTextureUnit(kShadowUnit, shadows_.texture());
    glBindTextureUnit(kSceneDepthUnit, scene_depth_.id());
    glBindTextureUnit(kSpotTexelsUnit, spot_texels_.id());

    // The air pass, at its reduced resolution.
    glBindFramebuffer(GL_FRAMEBUFFER, air_framebuffer_.id());
    glViewport(0, 0, air_size.x, air_size.y);
    const GLuint h = full_optics ? haze_full_optics_program_.id() : haze_program_.id();
    glUseProgram(h);
    glProgramUniformMatrix4fv(h, haze_loc::inverse_view_projection, 1, GL_FALSE,
                              glm::value_ptr(inverse_view_projection));
    glProgramUniform3fv(h, haze_loc::eye, 1, glm::value_ptr(camera.position));
    glProgramUniform1i(h, haze_loc::scale, scale);
    glProgramUniform1i(h, haze_loc::parts_x, parts_x);
    glProgramUniform1i(h, haze_loc::words, words);
    glProgramUniform1f(h, haze_loc::scattering, air.scattering_per_m());
    glProgramUniform1f(h, haze_loc::extinction, air.extinction_per_m());
    glProgramUniform1f(h, haze_loc::anisotropy, air.anisotropy);
    // The angle one air pixel spans at the centre of the view, vertically.
    glProgramUniform1f(h, haze_loc::pixel_angle,
                       2.0f * std::tan(0.5f * glm::radians(camera.fov_deg)) / float(air_size.y));
    glProgramUniform1f(h, haze_loc::gobo_texels, gobo_texels_);
    glProgramUniform1ui(h, haze_loc::noise, settings.noise_seed);
    glProgramUniform1f(h, haze_loc::stratum, stratum);
    glProgramUniform1f(h, haze_loc::step_share, step_share);
    glProgramUniform1i(h, haze_loc::shadows_on, settings.shadows && shadows_.texture() != 0);
    glProgramUniform1i(h, haze_loc::centred, settings.samples > 1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void Renderer::set_air_view(GLuint program, const AirView& seen) {
    glProgramUniformMatrix4fv(program, haze_loc::inverse_view_projection, 1, GL_FALSE,
                              glm::value_ptr(seen.inverse_view_projection));
    glProgramUniform3fv(program, haze_loc::eye, 1, glm::value_ptr(seen.eye));
    glProgramUniform1i(program, haze_loc::scale, seen.scale);
    glProgramUniform1f(program, haze_loc::extinction, seen.extinction);
    glProgramUniform1f(program, haze_loc::air_weight, seen.air_weight);
    glBindTextureUnit(kAirUnit, seen.air_weight > 0.0f ? air_color_.id() : 0);
    glBindTextureUnit(kSceneDepthUnit, scene_depth_.id());
}

void Renderer::composite_air(const AirView& seen) {
    // dst * a + src (the alpha, the illuminance, kept); the haze view replaces the surfaces with
    // the air alone.
    fullscreen_into(scene_color_framebuffer_.id(), false);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    if (seen.air_alone) glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ZERO, GL_ONE);
    else glBlendFuncSeparate(GL_ONE, GL_SRC_ALPHA, GL_ZERO, GL_ONE);
    const GLuint k = haze_composite_program_.id();
    glUseProgram(k);
    set_air_view(k, seen);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_BLEND);
}

namespace {

// glReadPixels' RGBA rows (bottom-up; RGBA is the layout drivers copy without a conversion pass)
// as rows top to bottom of the picture's channels (RGB or RGBA).
template <class Sample, class Picture>
void read_pixels(GLuint framebuffer, GLenum type, Picture& picture) {
    const int w = picture.width, h = picture.height, n = picture.channels;
    std::vector<Sample> rgba(std::size_t(w) * h * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, type, rgba.data());
    for (int y = 0; y < h; ++y) {
        const Sample* row = rgba.data() + std::size_t(y) * w * 4;
        auto* out = picture.pixels.data() + std::size_t(h - 1 - y) * w * n;
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < n; ++c) out[x * n + c] = row[x * 4 + c];
    }
}

}  // namespace

Image read_framebuffer(GLuint framebuffer, glm::ivec2 size) {
    Image image(size.x, size.y, 3);
    read_pixels<float>(framebuffer, GL_FLOAT, image);
    return image;
}

DisplayImage read_display_framebuffer(GLuint framebuffer, glm::ivec2 size) {
    DisplayImage image(size.x, size.y, 3);
    read_pixels<std::uint8_t>(framebuffer, GL_UNSIGNED_BYTE, image);
    return image;
}

Image Renderer::read_scene() const { return read_framebuffer(scene_framebuffer_.id(), target_size_); }

std::optional<glm::vec4> Renderer::read_scene_pixel(glm::ivec2 pixel) const {
    if (glm::any(glm::lessThan(pixel, glm::ivec2(0))) || glm::any(glm::greaterThanEqual(pixel, target_size_)))
        return std::nullopt;
    glm::vec4 texel{0.0f};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, scene_framebuffer_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(pixel.x, target_size_.y - 1 - pixel.y, 1, 1, GL_RGBA, GL_FLOAT, &texel.x);  // GL rows go up
    return texel;
}

Image Renderer::sample_scene(glm::ivec2 grid) {
    grid = glm::clamp(grid, glm::ivec2(1), glm::max(target_size_, glm::ivec2(1)));
    if (grid != sample_size_) {
        sample_size_ = grid;
        sample_color_ = create_texture(GL_TEXTURE_2D);
        glTextureStorage2D(sample_color_.id(), 1, GL_RGBA32F, grid.x, grid.y);
        sample_framebuffer_ = create_framebuffer();
        glNamedFramebufferTexture(sample_framebuffer_.id(), GL_COLOR_ATTACHMENT0, sample_color_.id(), 0);
    }
    glDisable(GL_SCISSOR_TEST);  // blits are scissored
    glBlitNamedFramebuffer(scene_framebuffer_.id(), sample_framebuffer_.id(), 0, 0, target_size_.x, target_size_.y, 0,
                           0, grid.x, grid.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    Image samples(grid.x, grid.y, 4);
    read_pixels<float>(sample_framebuffer_.id(), GL_FLOAT, samples);
    return samples;
}

OffscreenTarget::OffscreenTarget(glm::ivec2 size) : size_(size) {
    color_ = create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(color_.id(), 1, GL_RGBA8, size.x, size.y);
    framebuffer_ = create_framebuffer();
    glNamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
}

DisplayImage OffscreenTarget::read_display() const { return read_display_framebuffer(framebuffer_.id(), size_); }

}  // namespace previs::gl
