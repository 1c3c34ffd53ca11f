// The one renderer behind the window, `previs render`, `previs bench` and the GL tests: the
// venue lit by every spot through its gobo into a floating-point target, the haze in the air
// over it (single scattering through the same projector cameras, when the frame's atmosphere
// has haze), then the output pass into a framebuffer (the window's, or an OffscreenTarget's).
#pragma once

#include <array>
#include <cstdint>
#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "previs/core/image.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/render/fixture_bodies.hpp"
#include "previs/render/glare.hpp"
#include "previs/render/gl_object.hpp"
#include "previs/render/shadow_maps.hpp"
#include "previs/render/venue_geometry.hpp"

namespace previs::gl {

// The steps of gobo projection one by one (uv, gobo, clip; for one spot), the final picture, or
// only the light the haze scatters towards the camera (haze: in cd/m^2, exposed as lit is).
enum class ViewMode { lit, uv, gobo, clip, haze };
std::optional<ViewMode> parse_view_mode(std::string_view name);
std::string_view view_mode_name(ViewMode mode);

// The display transform of the lit view (shaders/tonemap.frag): standard keeps a light's hue as it
// brightens (the tone curve on luminance, chroma given up at the same CIELAB hue where the display
// cannot show it); aces is the per-channel ACES fit previs used before, for comparison. Greys are
// the same in both.
enum class DisplayLook { standard, aces };
std::optional<DisplayLook> parse_display_look(std::string_view name);
std::string_view display_look_name(DisplayLook look);

struct FrameSettings {
    glm::ivec2 size{1280, 720};
    glm::ivec2 origin{0, 0};  // where the picture goes in the target framebuffer (the window's view)
    ViewMode view = ViewMode::lit;
    std::size_t debug_spot = 0;  // the spot the uv, gobo and clip views show
    bool shadows = true;
    // The most spots with a shadow map: the first lit ones in rig order (at most kMaxShadowMaps,
    // shadow_maps.hpp); the others light without shadows.
    std::size_t max_shadow_maps = kMaxShadowMaps;
    // The share of a shadow map's side that the maps of spots whose projector changed are drawn
    // at (ShadowMaps::update): 1 in every headless command; the window's moving frames take less
    // (shadow_share_for in core render_scale.hpp), and its still frame 1 again, which redraws
    // them whole.
    float shadow_share = 1.0f;
    bool profile = false;                   // time each pass on the GPU (waits for the frame to finish)
    bool bodies = true;                     // draw the fixtures themselves
    bool glare = true;                      // the lit view's output glows where it over-exposes (glare.hpp)
    std::optional<float> exposure_ev100{};  // the lit view's exposure; empty: the show's
    DisplayLook look = DisplayLook::standard;
    Atmosphere atmosphere{};  // the air the beams cross (a frame's, from the frame step); clear: none
    // Full pixels per air pixel, a side: 2 draws the air at half resolution and brings it up with
    // a depth-aware upsample (what every command and the window use); 1 at full resolution, for
    // checking the upsample against it.
    int air_scale = 2;
    // The air pass walks only the spots whose cones its pixel's 8 x 8 part can see (cull.comp);
    // false: every lit spot, each tested per pixel, for checking that the masks lose nothing.
    bool air_masks = true;
    // Anti-aliasing: this many pictures of the same instant, each moved by a part of a pixel,
    // averaged in linear light; 1 to kMaxSamples. The shadow maps and the spots are drawn once. The
    // air is sampled afresh in each sample that draws it: at 4 and 8 samples two of them (their
    // offsets centred on the pixel), each walking its rays with the steps of several single frames,
    // their air weighted to the frame's mean; at other counts every sample, at a share of the steps.
    int samples = 1;
    // At several samples, the samples after the first shade the surfaces again only at the first
    // one's edges (edge_mask.frag); true shades every pixel at every sample, for comparison
    // (`previs bench --aa`).
    bool shade_every_sample = false;
    // True: every sample draws the air, together with as many steps as four single frames take (as
    // a progressive sum does, and as every frame did before), for the reference frame of `previs
    // bench --aa` and for comparison.
    bool air_every_sample = false;
    // Progressive anti-aliasing (the window's still picture, still_samples.hpp): with `samples` N
    // above 1, only sample `progressive_sample` of the N is drawn and added to the sum the
    // renderer keeps of the earlier ones (0 starts it; one progressive picture at a time), and the
    // picture is the mean of the samples so far; after the Nth it is the N-sample frame's. A sum
    // lost since (a resize, a frame of several samples) starts again at 0. -1: all N at once.
    int progressive_sample = -1;
    // The air's sampling pattern: a frame number, so that consecutive frames (and each of their
    // samples) sample the air differently and accumulate; a still at 0 is the same every time.
    std::uint32_t noise_seed = 0;
};

// The most samples a frame takes (FrameSettings::samples, --samples).
inline constexpr int kMaxSamples = 64;

struct FrameStats {
    int shadow_layers_rendered = 0;  // shadow maps redrawn this frame (the rest were cached)
    int samples_in_picture = 1;      // the samples the picture is the mean of (progressive_sample)
    // With FrameSettings::profile: GPU time of each pass, ms.
    enum Pass { shadows, prepass, culling, scene, haze, output, pass_count };
    std::array<double, pass_count> pass_ms{};
    // With FrameSettings::profile, at several samples: the share of the picture's pixels that the
    // later samples shade again (edge_mask.frag's edges of the first sample); 0 otherwise.
    double edge_share = 0.0;
};

// The pass's name as `previs bench` prints it.
std::string_view pass_name(FrameStats::Pass pass);

// The largest side of a gobo layer: GDTF's largest wheel image. Larger images are resampled.
inline constexpr int kMaxGoboLayerSize = 1024;

// The size every layer of the gobo texture array has: the largest image's on each axis, at most
// kMaxGoboLayerSize, so that one large gobo does not make every layer large. Each image is
// resampled into it; the projector keeps the image's own aspect ratio.
glm::ivec2 gobo_layer_size(std::span<const Gobo> gobos);

class Renderer {
public:
    // Builds the shader programs; needs a current 4.5 core context.
    static Result<Renderer> create();

    // Uploads the venue's geometry and the gobo images; again whenever either changes.
    void load(const Show& show);

    // Draws the show as seen by `camera` and leaves the result in `target_framebuffer`
    // (0 = the window), whose size must be settings.size. `spots` (the rig's, from frame_spots)
    // are re-read every frame; the buffers grow to hold them. Their gobo indices refer to
    // show.gobos. More than kMaxLights spots (light_count.hpp: the shows, MVRs and rig edits that
    // would make them are refused before), or tile masks larger than the GL's largest storage
    // block (a huge frame of many spots), are refused with one line and nothing is drawn.
    [[nodiscard]] Result<FrameStats> render(const Show& show, std::span<const Spot> spots, const Camera& camera,
                                            const FrameSettings& settings, GLuint target_framebuffer);
    // Redraws whole, up to `texels` of them, the shadow maps that frames at a shadow_share below 1
    // left coarse, and returns how many are still coarse; draws no picture. The window calls it
    // while its picture waits to settle, so that the still frame finds the maps whole.
    int refine_shadows(std::span<const Spot> spots, const FrameSettings& settings, std::size_t texels);

    // The last frame's floating-point scene target: linear cd/m^2 in lit, raw values otherwise.
    Image read_scene() const;
    // One pixel of it (x right, y down from the top left, as in images), or nullopt outside the
    // frame. In the lit view: the luminance (linear RGB, cd/m^2) in xyz and in w the illuminance
    // on the surface seen there, in lux: the house light and every spot through its gobo, with
    // its shadow, before the surface reflects it. A light meter's two readings.
    std::optional<glm::vec4> read_scene_pixel(glm::ivec2 pixel) const;
    // The scene target at `grid` pixels spread evenly over the frame (the nearest texel each), RGBA
    // as read_scene_pixel gives them: what an automatic exposure meters, without reading back the
    // whole frame.
    Image sample_scene(glm::ivec2 grid);

private:
    Renderer() = default;
    void resize_targets(glm::ivec2 size);
    void resize_air(glm::ivec2 size);
    // The spots as the shaders read them, their projectors spanning `air_box`.
    std::vector<SpotGpu> pack_spots(std::span<const Spot> spots, const Aabb& air_box) const;
    // The haze: the light the air scatters (haze.frag, on the prepass's depths and the tiles'
    // air masks) into air_color_, seen through the sample's `inverse_view_projection`.
    void draw_air(const Camera& camera, const glm::mat4& inverse_view_projection, const FrameSettings& settings,
                  bool full_optics, int parts_x, int words, float stratum, float step_share);
    // How a sample's surfaces are seen through the air (haze_composite.frag).
    struct AirView {
        glm::mat4 inverse_view_projection;  // the sample's, whose depths the scene target holds
        glm::vec3 eye;
        int scale;         // FrameSettings::air_scale
        float extinction;  // 1/m; 0 in clear air
        float air_weight;  // of air_color_ added; 0: none (the sample drew no air)
        bool air_alone;    // the haze view: the air without the surfaces
    };
    // `seen`'s uniforms and textures, for a program of haze_composite.frag.
    void set_air_view(GLuint program, const AirView& seen);
    // A frame of one sample: the air over the scene target, its surfaces attenuated.
    void composite_air(const AirView& seen);
    // Which pixels add_seen adds: every one; a later sample's surfaces at the first sample's edges
    // only (its air, if it draws some, everywhere); the kept surfaces between them.
    enum class SumPixels { all, edges, between_edges };
    // sum_color_ and its stencil (the first sample's edges, as the scene target's), at the targets' size.
    void make_sum_target();
    // Draws texture `source` (a sample's surfaces, or the kept ones), seen through the air, times
    // `weight` into `framebuffer` (sum_color_'s or the scene target's colour) at `pixels`, added or
    // replacing what is there.
    void add_seen(GLuint source, GLuint framebuffer, SumPixels pixels, float weight, const AirView& seen, bool add);
    // Keeps the first sample's surfaces (surfaces_, moved to the pixels' centres from `offset`,
    // the first of `samples`: recentre.frag) and marks their edges (edges_ and the scene target's
    // stencil), which the later samples of the frame shade again; counted with `count_edges`
    // (FrameStats::edge_share).
    void keep_first_surfaces(float exposure, glm::vec2 offset, int samples, bool count_edges);
    // Binds `framebuffer` at the targets' size for a full-screen triangle, no depth test, blending
    // added or off.
    void fullscreen_into(GLuint framebuffer, bool add);
    // Draws texture `source` times `weight` into `framebuffer` at the targets' size, added or not.
    void copy_color(GLuint source, GLuint framebuffer, float weight, bool add);

    Program scene_program_;
    Program scene_full_optics_program_;  // with the second gobo wheel and the prism
    Program depth_program_;
    Program cull_program_;
    Program haze_program_;
    Program haze_full_optics_program_;
    Program haze_composite_program_;
    Program sample_sum_program_;  // haze_composite.frag into the samples' sum
    Program output_program_;
    Program accumulate_program_;
    Program edge_mask_program_;
    Program recentre_program_;
    Program edge_stencil_program_;
    VertexArray empty_vertex_array_;  // the output pass's triangle needs no attributes
    VenueGeometry venue_;
    std::optional<FixtureBodies> bodies_;
    std::optional<Glare> glare_;
    ShadowMaps shadows_;
    Buffer spot_buffer_;
    Texture spot_texels_;            // spot_buffer_ as RGBA32F texels, as the air pass reads it (spot_texels.glsl)
    Buffer cull_cones_;              // the cones cull.comp tests, two vec4 a spot
    Texture cull_cone_texels_;       // cull_cones_ as RGBA32F texels, as cull.comp reads them
    std::size_t spot_capacity_ = 0;  // the spots the buffers hold
    Buffer tile_masks_;
    Buffer air_masks_;  // per 8 x 8 part, the spots whose cones the part's view rays can cross
    std::size_t tile_mask_words_ = 0;
    GLint64 max_storage_block_ = 0;  // GL_MAX_SHADER_STORAGE_BLOCK_SIZE, bytes
    Texture gobo_array_;
    std::vector<float> gobo_aspect_;
    float gobo_texels_ = 1.0f;  // a gobo layer's larger side
    std::array<Query, FrameStats::pass_count + 1> timestamps_;
    Query edge_count_;  // the edge mask's pixels, when profiling

    glm::ivec2 target_size_{0, 0};
    Texture scene_color_;
    Texture scene_depth_;
    Framebuffer scene_framebuffer_;
    // The colour without the depth, for the passes that read the depth: the air's composite, add_seen.
    Framebuffer scene_color_framebuffer_;
    Texture sum_color_;            // the sum of a frame's samples (FrameSettings::samples)
    int progressive_samples_ = 0;  // of them in sum_color_ by progressive_sample, in order
    Texture sum_stencil_;          // the edges of keep_first_surfaces, for add_seen (also the scene colour's stencil)
    Framebuffer sum_framebuffer_;
    Texture surfaces_;  // the first sample's scene target, before the air, recentred (keep_first_surfaces)
    Framebuffer surfaces_framebuffer_;
    Texture edges_;  // where the later samples shade again: edge_mask.frag's
    Framebuffer edges_framebuffer_;
    Texture air_color_;  // the air pass's target, at FrameSettings::air_scale's resolution
    Framebuffer air_framebuffer_;
    glm::ivec2 air_size_{0, 0};
    Texture sample_color_;  // sample_scene's grid
    Framebuffer sample_framebuffer_;
    glm::ivec2 sample_size_{0, 0};
};

// A floating-point framebuffer's colour as RGB floats, rows top to bottom.
Image read_framebuffer(GLuint framebuffer, glm::ivec2 size);
// An 8-bit framebuffer's colour (0 = the window's back buffer) as RGB bytes, rows top to bottom.
DisplayImage read_display_framebuffer(GLuint framebuffer, glm::ivec2 size);

// An 8-bit RGBA framebuffer for headless output, read back as display values.
class OffscreenTarget {
public:
    explicit OffscreenTarget(glm::ivec2 size);
    GLuint framebuffer() const { return framebuffer_.id(); }
    glm::ivec2 size() const { return size_; }
    DisplayImage read_display() const;                       // RGB bytes, rows top to bottom
    Image read() const { return to_image(read_display()); }  // RGB in [0, 1], rows top to bottom

private:
    glm::ivec2 size_;
    Texture color_;
    Framebuffer framebuffer_;
};

}  // namespace previs::gl
