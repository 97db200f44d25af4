// floor.frag - the cost floor of any post-process (docs/DESIGN.md section 5):
// read the G-buffer once, write one value per pixel. Not AO: it writes 1.
// The fetched values feed the output so the compiler cannot drop them.
#include "common.glsl"

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    vec3 n = texelFetch(u_normal, p, 0).xyz;
    cao_write_ao(1.0 + 1e-30 * (d + n.x + n.y + n.z));
}
