// downsample.glsl - the 2x2 block that a half-size pixel of
// resolution_scale 0.5 stands for (docs/DESIGN.md 13.2): its four depths
// and the nearest of them, as downsample_depth.frag chooses it and
// downsample_normal.frag finds it again. Included after common.glsl.

// CAO_DOWNSAMPLE_TIE: cao_constants.h.

// The block's four depths (cao_depth_block order); texels outside the
// image (an odd size's last block) are background, as cao_depth reads them.
vec4 cao_block_in_image(ivec2 q)
{
    vec4 depth = cao_depth_block(q);
    for (int i = 0; i < 4; i++)
        if (!cao_in_image(q + ivec2(i & 1, i >> 1)))
            depth[i] = 0.0;
    return depth;
}

// The nearest geometry depth of the block whose lowest texel is q; 0 when
// all four are background. A later sample replaces an earlier one only
// when nearer by more than CAO_DOWNSAMPLE_TIE, so that ties on a plane
// facing the camera pick the same corner in every block.
float cao_nearest_in(vec4 depth)
{
    float best = 0.0;
    for (int i = 0; i < 4; i++) {
        if (cao_is_background(depth[i]))
            continue;
        if (best == 0.0 || depth[i] < best * (1.0 - CAO_DOWNSAMPLE_TIE))
            best = depth[i];
    }
    return best;
}

float cao_nearest_of_block(ivec2 q)
{
    return cao_nearest_in(cao_block_in_image(q));
}
