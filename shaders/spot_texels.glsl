// The spots (spot_light.glsl's Spots buffer) read through a buffer texture over the same buffer,
// 13 RGBA32F texels a spot (SpotGpu, std430): llvmpipe loads a storage buffer's element lane by
// lane, in a loop with a branch per lane and per vector, wherever the index may differ between
// lanes (a pixel's candidates do), while a texel fetch loads all 8 lanes in one go. The air pass
// reads its candidates' spots so: CPU time a frame of 512 generated fixtures in 50 % haze fell by
// about a tenth (README, Benchmarks). Included after spot_light.glsl; texture unit 3
// (kSpotTexelsUnit in lighting/render/src/shader_locations.hpp).

layout(binding = 3) uniform samplerBuffer u_spot_texels;

const int kSpotTexels = 13;  // sizeof(SpotGpu) / 16

// spots[i], from the texels (the same bits: the ivec4 is stored as it is).
Spot spot_texels(int i) {
    int t = kSpotTexels * i;
    Spot s;
    s.view_projection = mat4(texelFetch(u_spot_texels, t), texelFetch(u_spot_texels, t + 1),
                             texelFetch(u_spot_texels, t + 2), texelFetch(u_spot_texels, t + 3));
    s.position_intensity = texelFetch(u_spot_texels, t + 4);
    s.direction_inv_scale = texelFetch(u_spot_texels, t + 5);
    s.color_exponent = texelFetch(u_spot_texels, t + 6);
    s.cone_cull = texelFetch(u_spot_texels, t + 7);
    s.gobo_rotation = texelFetch(u_spot_texels, t + 8);
    s.optics = texelFetch(u_spot_texels, t + 9);
    s.frame = texelFetch(u_spot_texels, t + 10);
    s.gobo = floatBitsToInt(texelFetch(u_spot_texels, t + 11));
    s.shadow_map = texelFetch(u_spot_texels, t + 12);
    return s;
}
