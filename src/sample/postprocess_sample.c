/* postprocess_sample.c - how a renderer adds curvao as a post-process.
 *
 * Uses the public header and nothing else of the project: it makes its own
 * headless EGL context, draws a minimal deferred G-buffer of a box standing
 * on a floor (view-space normals RGBA16F + linear depth R32F), hands both
 * textures and the projection to cao_render, and writes the AO as a PGM.
 *   usage: curvao_sample [OUT.pgm] [METHOD]   (default ao.pgm, the library's
 * default method, curv)
 */
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>
#include <curvao.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 640, H = 360 };

static const char *k_vs =
    "#version 450 core\n"
    "layout(location=0) in vec3 p; layout(location=1) in vec3 n;\n"
    "uniform mat4 view, proj; out vec3 vp, vn;\n"
    "void main(){ vec4 q = view*vec4(p,1); vp=q.xyz; vn=mat3(view)*n;"
    " gl_Position=proj*q; }\n";
/* The normal goes to the camera's side of its triangle (g, the plane from
   the position's screen derivatives), not by its own facing: at a
   silhouette an interpolated normal of a triangle that faces the camera can
   face slightly away, and negating it would point it into the surface
   (docs/DESIGN.md 10.5). */
static const char *k_fs =
    "#version 450 core\n in vec3 vp, vn;\n"
    "layout(location=0) out vec4 normal; layout(location=1) out float depth;\n"
    "void main(){ vec3 n=normalize(vn), g=cross(dFdx(vp),dFdy(vp));"
    " if(dot(n,g)*dot(g,-vp)<0.0) n=-n;"
    " normal=vec4(n,1); depth=-vp.z; }\n";

static bool make_context(void)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress(
            "eglGetPlatformDisplayEXT");
    EGLDisplay d = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA,
                                             EGL_DEFAULT_DISPLAY, NULL)
                               : EGL_NO_DISPLAY;
    static const EGLint attr[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  4,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_NONE};
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, NULL, NULL) ||
        !eglBindAPI(EGL_OPENGL_API))
        return false;
    EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attr);
    return c != EGL_NO_CONTEXT &&
           eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c);
}

/* A 6x6 floor at y = 0 and a unit box on it: 7 quads, flat normals. */
static int build_scene(float *v)
{
    static const float q[7][4][3] = {
        {{-3, 0, 3}, {3, 0, 3}, {3, 0, -3}, {-3, 0, -3}},
        {{-.5f, 1, .5f}, {.5f, 1, .5f}, {.5f, 1, -.5f}, {-.5f, 1, -.5f}},
        {{-.5f, 0, .5f}, {.5f, 0, .5f}, {.5f, 1, .5f}, {-.5f, 1, .5f}},
        {{.5f, 0, -.5f}, {-.5f, 0, -.5f}, {-.5f, 1, -.5f}, {.5f, 1, -.5f}},
        {{.5f, 0, .5f}, {.5f, 0, -.5f}, {.5f, 1, -.5f}, {.5f, 1, .5f}},
        {{-.5f, 0, -.5f}, {-.5f, 0, .5f}, {-.5f, 1, .5f}, {-.5f, 1, -.5f}},
        {{-3, 0, -3}, {3, 0, -3}, {3, 3, -3}, {-3, 3, -3}}};
    static const int tri[6] = {0, 1, 2, 0, 2, 3};
    int n = 0;
    for (int f = 0; f < 7; f++) {
        float e1[3], e2[3], nn[3];
        for (int k = 0; k < 3; k++) {
            e1[k] = q[f][1][k] - q[f][0][k];
            e2[k] = q[f][2][k] - q[f][0][k];
        }
        nn[0] = e1[1] * e2[2] - e1[2] * e2[1];
        nn[1] = e1[2] * e2[0] - e1[0] * e2[2];
        nn[2] = e1[0] * e2[1] - e1[1] * e2[0];
        float l = sqrtf(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        for (int t = 0; t < 6; t++, n++)
            for (int k = 0; k < 3; k++) {
                v[6 * n + k] = q[f][tri[t]][k];
                v[6 * n + 3 + k] = nn[k] / l;
            }
    }
    return n;
}

static GLuint program(void)
{
    GLuint p = glCreateProgram(), s[2] = {glCreateShader(GL_VERTEX_SHADER),
                                          glCreateShader(GL_FRAGMENT_SHADER)};
    glShaderSource(s[0], 1, &k_vs, NULL);
    glShaderSource(s[1], 1, &k_fs, NULL);
    for (int i = 0; i < 2; i++) {
        glCompileShader(s[i]);
        glAttachShader(p, s[i]);
    }
    glLinkProgram(p);
    return p;
}

/* Column-major look-at from (2.5, 2, 3.5) to (0, 0.4, 0) and a 50-degree
 * perspective; a renderer has these already. */
static void camera(float view[16], float proj[16])
{
    const float eye[3] = {2.5f, 2, 3.5f}, at[3] = {0, 0.4f, 0};
    float f[3], s[3], u[3], l = 0, m = 0;
    for (int k = 0; k < 3; k++) {
        f[k] = at[k] - eye[k];
        l += f[k] * f[k];
    }
    for (int k = 0; k < 3; k++)
        f[k] /= sqrtf(l);
    s[0] = -f[2];
    s[1] = 0;
    s[2] = f[0]; /* f x (0,1,0) */
    for (int k = 0; k < 3; k++)
        m += s[k] * s[k];
    for (int k = 0; k < 3; k++)
        s[k] /= sqrtf(m);
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    const float t = 1 / tanf(0.5f * 50 * 3.14159265f / 180), zn = 0.05f,
                zf = 50;
    for (int i = 0; i < 16; i++)
        view[i] = proj[i] = 0;
    for (int k = 0; k < 3; k++) {
        view[4 * k] = s[k];
        view[4 * k + 1] = u[k];
        view[4 * k + 2] = -f[k];
        view[12] -= s[k] * eye[k];
        view[13] -= u[k] * eye[k];
        view[14] += f[k] * eye[k];
    }
    view[15] = 1;
    proj[0] = t * H / W;
    proj[5] = t;
    proj[10] = (zf + zn) / (zn - zf);
    proj[11] = -1;
    proj[14] = 2 * zf * zn / (zn - zf);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "ao.pgm";
    if (!make_context()) {
        fprintf(stderr, "sample: no EGL context\n");
        return 1;
    }
    GLuint tex[3], fbo, vao, vbo;
    glCreateTextures(GL_TEXTURE_2D, 3, tex);
    glTextureStorage2D(tex[0], 1, GL_RGBA16F, W, H);
    glTextureStorage2D(tex[1], 1, GL_R32F, W, H);
    glTextureStorage2D(tex[2], 1, GL_DEPTH_COMPONENT32F, W, H);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, tex[0], 0);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT1, tex[1], 0);
    glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, tex[2], 0);
    static const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glNamedFramebufferDrawBuffers(fbo, 2, bufs);
    static float verts[42 * 6];
    int nv = build_scene(verts);
    glCreateBuffers(1, &vbo);
    glNamedBufferStorage(vbo, sizeof verts, verts, 0);
    glCreateVertexArrays(1, &vao);
    glVertexArrayVertexBuffer(vao, 0, vbo, 0, 6 * sizeof(float));
    for (GLuint a = 0; a < 2; a++) {
        glEnableVertexArrayAttrib(vao, a);
        glVertexArrayAttribFormat(vao, a, 3, GL_FLOAT, GL_FALSE,
                                  3 * a * sizeof(float));
        glVertexArrayAttribBinding(vao, a, 0);
    }
    float view[16], proj[16];
    camera(view, proj);
    GLuint prog = program();
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "view"), 1, GL_FALSE, view);
    glUniformMatrix4fv(glGetUniformLocation(prog, "proj"), 1, GL_FALSE, proj);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, W, H);
    static const float zero[4] = {0, 0, 0, 0}, one = 1;
    glClearBufferfv(GL_COLOR, 0, zero);
    glClearBufferfv(GL_COLOR, 1, zero); /* depth 0 = background */
    glClearBufferfv(GL_DEPTH, 0, &one);
    glEnable(GL_DEPTH_TEST);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, nv);

    /* The post-process: everything curvao needs is in these two structs. */
    cao_desc desc = {0};
    desc.method = argc > 2 ? cao_method_from_name(argv[2]) : CAO_METHOD_DEFAULT;
    if (argc > 2 && desc.method == CAO_METHOD_DEFAULT) {
        /* a name only: settings such as gtao:denoise=1 are the CLI's */
        fprintf(stderr,
                "sample: unknown method \"%s\", expected one of:", argv[2]);
        for (int m = 1; m < CAO_METHOD_COUNT_; m++)
            fprintf(stderr, " %s", cao_method_name((cao_method)m));
        fprintf(stderr, "\n");
        return 2;
    }
    desc.radius = 0.5f;
    desc.width = W;
    desc.height = H;
    cao_context *ao = NULL;
    if (cao_create(&desc, &ao) != CAO_OK) {
        fprintf(stderr, "sample: %s\n", cao_last_error(ao));
        cao_destroy(ao);
        return 1;
    }
    cao_frame frame = {0};
    frame.depth_texture = tex[1];
    frame.normal_texture = tex[0];
    frame.zbuffer_texture =
        tex[2]; /* optional: lets the depth test skip the sky */
    for (int i = 0; i < 16; i++)
        frame.proj[i] = proj[i];
    if (cao_render(ao, &frame) != CAO_OK) {
        fprintf(stderr, "sample: %s\n", cao_last_error(ao));
        cao_destroy(ao);
        return 1;
    }
    static float px[W * H];
    glGetTextureImage(cao_output_texture(ao), 0, GL_RED, GL_FLOAT, sizeof px,
                      px);
    cao_destroy(ao);
    FILE *f = fopen(out, "wb");
    if (!f) {
        fprintf(stderr, "sample: cannot write %s\n", out);
        return 1;
    }
    fprintf(f, "P5\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--) /* GL rows are bottom-up */
        for (int x = 0; x < W; x++)
            fputc((int)(fminf(fmaxf(px[y * W + x], 0), 1) * 255 + 0.5f), f);
    fclose(f);
    printf("sample: wrote %s (%dx%d, %s)\n", out, W, H,
           cao_method_name(desc.method));
    return 0;
}
