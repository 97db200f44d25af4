// view_ao.frag - the viewer's "AO only" display: the AO texture as grey,
// exactly the values `curvao render` writes to ao.png. Not an AO method.
#include "common.glsl"

layout(binding = 3) uniform sampler2D u_ao;

void main()
{
    float ao = texelFetch(u_ao, ivec2(gl_FragCoord.xy), 0).r;
    o_color = vec4(vec3(ao), 1.0);
}
