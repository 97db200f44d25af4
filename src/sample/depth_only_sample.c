/* depth_only_sample.c - curvao in a forward renderer that has nothing but a
 * reverse-Z depth buffer: the shortest path to copy.
 *
 * Uses the public header and nothing else of the project. A forward pass
 * lights a box standing on a floor into a colour target, with the depth
 * set-up of most current engines: glClipControl(GL_LOWER_LEFT,
 * GL_ZERO_TO_ONE), an infinite-far reverse-Z projection, depth cleared to 0
 * and tested with GL_GREATER into a GL_DEPTH_COMPONENT32F texture. curvao
 * asks nothing more of it - no normal or linear-depth output: cao_frame
 * gets that depth buffer as it is (depth_kind = CAO_DEPTH_HARDWARE,
 * depth_zero_to_one = 1; the library linearises it, docs/DESIGN.md 11),
 * the same buffer again as zbuffer_texture (the sky skips all work; the
 * library samples it only in the pass that linearises it and attaches it,
 * read-only, only after), and normal_texture = 0 (normals reconstructed
 * from depth, docs/DESIGN.md 13.1). With "half" the AO runs at half
 * resolution and is upsampled (cao_desc.resolution_scale = 0.5,
 * docs/DESIGN.md 13.2), with "full" at full resolution (1), without
 * either at the method's default (0: half for curv, full for the others,
 * 13.3). The AO goes to a PGM; a renderer would multiply its ambient term
 * by it in its next pass.
 *   usage: curvao_depth_only_sample [OUT.pgm] [METHOD] [half|full]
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
#include <string.h>

enum { W = 640, H = 360 };

/* The forward pass: Lambert from a fixed light. Nothing in it is for
   curvao. */
static const char *k_vs =
    "#version 450 core\n"
    "layout(location=0) in vec3 p; layout(location=1) in vec3 n;\n"
    "uniform mat4 view, proj; out vec3 wn;\n"
    "void main(){ vec4 q = view*vec4(p,1); wn=n;"
    " gl_Position=proj*q; }\n";
static const char *k_fs =
    "#version 450 core\n in vec3 wn;\n"
    "layout(location=0) out vec4 colour;\n"
    "void main(){ float l = max(dot(normalize(wn), normalize(vec3(.4,1,.3))),"
    " 0.0); colour=vec4(vec3(.2 + .7*l),1); }\n";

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

/* A 6x6 floor at y = 0, a unit box on it and a wall behind: 7 quads with
   flat normals (the renderer's own, for its lighting). */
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
 * perspective; a renderer has these already. The projection is reverse-Z
 * with an infinite far plane, for GL_ZERO_TO_ONE clip control: z_clip =
 * zn and w_clip = d (the view depth), so window depth = zn / d: 1 at the
 * near plane, 0 at infinity. */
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
    const float t = 1 / tanf(0.5f * 50 * 3.14159265f / 180), zn = 0.05f;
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
    proj[11] = -1; /* w_clip = -z_view = d */
    proj[14] = zn; /* z_clip = zn (proj[10] = 0: no far plane) */
}

/* The forward pass into colour (tex[0]) and reverse-Z depth (tex[1]). */
static void draw_forward(const GLuint tex[2], const float view[16],
                         const float proj[16])
{
    GLuint fbo, vao, vbo;
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, tex[0], 0);
    glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, tex[1], 0);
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
    GLuint prog = program();
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "view"), 1, GL_FALSE, view);
    glUniformMatrix4fv(glGetUniformLocation(prog, "proj"), 1, GL_FALSE, proj);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, W, H);
    static const float sky[4] = {0.5f, 0.6f, 0.8f, 1}, far_depth = 0;
    glClearBufferfv(GL_COLOR, 0, sky);
    glClearBufferfv(GL_DEPTH, 0, &far_depth); /* reverse-Z: far is 0 */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER); /* nearer is larger */
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, nv);
}

static bool write_pgm(const char *path, const float *px)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return false;
    fprintf(f, "P5\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--) /* GL rows are bottom-up */
        for (int x = 0; x < W; x++)
            fputc((int)(fminf(fmaxf(px[y * W + x], 0), 1) * 255 + 0.5f), f);
    return fclose(f) == 0;
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "ao.pgm";
    bool half = argc > 3 && strcmp(argv[3], "half") == 0;
    bool full = argc > 3 && strcmp(argv[3], "full") == 0;
    if (!make_context()) {
        fprintf(stderr, "depth-only sample: no EGL context\n");
        return 1;
    }
    /* The renderer's own targets: colour and its reverse-Z depth buffer
       (32-bit float keeps the precision reverse-Z is for). */
    GLuint tex[2];
    glCreateTextures(GL_TEXTURE_2D, 2, tex);
    glTextureStorage2D(tex[0], 1, GL_RGBA8, W, H);
    glTextureStorage2D(tex[1], 1, GL_DEPTH_COMPONENT32F, W, H);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE); /* window depth = z_ndc */
    float view[16], proj[16];
    camera(view, proj);
    draw_forward(tex, view, proj);

    /* The post-process: the depth buffer in, AO out; no normals anywhere. */
    cao_desc desc = {0}; /* zero = the documented defaults */
    desc.method = argc > 2 ? cao_method_from_name(argv[2]) : CAO_METHOD_DEFAULT;
    if (argc > 2 && desc.method == CAO_METHOD_DEFAULT) {
        /* a name only: settings such as gtao:denoise=1 are the CLI's */
        fprintf(stderr,
                "depth-only sample: unknown method \"%s\", expected one of:",
                argv[2]);
        for (int m = 1; m < CAO_METHOD_COUNT_; m++)
            fprintf(stderr, " %s", cao_method_name((cao_method)m));
        fprintf(stderr, "\n");
        return 2;
    }
    desc.radius = 0.5f; /* AO radius, world units */
    desc.width = W;
    desc.height = H;
    /* 0 = the method's default */
    desc.resolution_scale = half ? 0.5f : full ? 1.0f : 0.0f;
    cao_context *ao = NULL;
    if (cao_create(&desc, &ao) != CAO_OK) {
        fprintf(stderr, "depth-only sample: %s\n", cao_last_error(ao));
        cao_destroy(ao);
        return 1;
    }
    cao_frame frame = {0};
    frame.depth_texture = tex[1];                /* the depth buffer itself */
    frame.depth_kind = CAO_DEPTH_HARDWARE;       /* ... as written with proj */
    frame.depth_zero_to_one = 1;                 /* ... under GL_ZERO_TO_ONE */
    frame.normal_texture = 0;                    /* reconstructed from depth */
    frame.zbuffer_texture = tex[1];              /* optional: skip the sky */
    memcpy(frame.proj, proj, sizeof frame.proj); /* reverse-Z follows from it */
    if (cao_render(ao, &frame) != CAO_OK) {
        fprintf(stderr, "depth-only sample: %s\n", cao_last_error(ao));
        cao_destroy(ao);
        return 1;
    }
    static float px[W * H];
    glGetTextureImage(cao_output_texture(ao), 0, GL_RED, GL_FLOAT, sizeof px,
                      px);
    cao_resources r;
    cao_get_resources(ao, &r);
    cao_destroy(ao);
    if (!write_pgm(out, px)) {
        fprintf(stderr, "depth-only sample: cannot write %s\n", out);
        return 1;
    }
    printf("depth-only sample: wrote %s (%dx%d, %s%s, passes:", out, W, H,
           cao_method_name(desc.method),
           cao_desc_defaults(&desc).resolution_scale == 0.5f
               ? ", half resolution"
               : "");
    for (int i = 0; i < r.passes; i++)
        printf(" %s", r.pass_names[i]);
    printf(")\n");
    return 0;
}
