/* depth_only_sample.c - curvao in a forward renderer that has a depth buffer
 * and no normal buffer: the shortest path to copy.
 *
 * Uses the public header and nothing else of the project. A forward pass
 * lights a box standing on a floor into a colour target; the only change
 * curvao asks of it is a second output with the fragment's linear view
 * depth (R32F, 0 = sky). cao_frame then gets that depth, the depth buffer
 * (optional: the sky skips all work) and normal_texture = 0: the library
 * reconstructs the normals from depth itself (docs/DESIGN.md 13.1). With
 * "half", the AO runs at half resolution and is upsampled
 * (cao_desc.resolution_scale = 0.5, docs/DESIGN.md 13.2). The AO goes to a
 * PGM; a renderer would multiply its ambient term by it in its next pass.
 *   usage: curvao_depth_only_sample [OUT.pgm] [METHOD] [half]
 *
 * Hardware depth: once the library takes the depth buffer itself
 * (cao_frame.depth_kind = CAO_DEPTH_HARDWARE, with depth_zero_to_one for a
 * reverse-Z [0,1] buffer), the second output goes too: depth_texture is the
 * depth buffer, and the frame names its kind.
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

/* The forward pass: Lambert from a fixed light, plus linear depth. */
static const char *k_vs =
    "#version 450 core\n"
    "layout(location=0) in vec3 p; layout(location=1) in vec3 n;\n"
    "uniform mat4 view, proj; out vec3 vp, wn;\n"
    "void main(){ vec4 q = view*vec4(p,1); vp=q.xyz; wn=n;"
    " gl_Position=proj*q; }\n";
static const char *k_fs =
    "#version 450 core\n in vec3 vp, wn;\n"
    "layout(location=0) out vec4 colour;\n"
    "layout(location=1) out float linear_depth; // the line curvao needs\n"
    "void main(){ float l = max(dot(normalize(wn), normalize(vec3(.4,1,.3))),"
    " 0.0); colour=vec4(vec3(.2 + .7*l),1); linear_depth=-vp.z; }\n";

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

/* The forward pass into colour + linear depth + depth buffer (tex[0..2]). */
static void draw_forward(const GLuint tex[3], const float view[16],
                         const float proj[16])
{
    GLuint fbo, vao, vbo;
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
    GLuint prog = program();
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "view"), 1, GL_FALSE, view);
    glUniformMatrix4fv(glGetUniformLocation(prog, "proj"), 1, GL_FALSE, proj);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, W, H);
    static const float sky[4] = {0.5f, 0.6f, 0.8f, 1}, zero[4] = {0}, one = 1;
    glClearBufferfv(GL_COLOR, 0, sky);
    glClearBufferfv(GL_COLOR, 1, zero); /* linear depth 0 = sky */
    glClearBufferfv(GL_DEPTH, 0, &one);
    glEnable(GL_DEPTH_TEST);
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
    if (!make_context()) {
        fprintf(stderr, "depth-only sample: no EGL context\n");
        return 1;
    }
    GLuint tex[3]; /* colour, linear depth, depth buffer */
    glCreateTextures(GL_TEXTURE_2D, 3, tex);
    glTextureStorage2D(tex[0], 1, GL_RGBA8, W, H);
    glTextureStorage2D(tex[1], 1, GL_R32F, W, H);
    glTextureStorage2D(tex[2], 1, GL_DEPTH_COMPONENT32F, W, H);
    float view[16], proj[16];
    camera(view, proj);
    draw_forward(tex, view, proj);

    /* The post-process: depth in, AO out; no normals anywhere. */
    cao_desc desc = {0};
    desc.method = argc > 2 ? cao_method_from_name(argv[2]) : CAO_METHOD_DEFAULT;
    desc.radius = 0.5f;
    desc.width = W;
    desc.height = H;
    desc.resolution_scale = half ? 0.5f : 0; /* 0 = full resolution */
    cao_context *ao = NULL;
    if (cao_create(&desc, &ao) != CAO_OK) {
        fprintf(stderr, "depth-only sample: %s\n", cao_last_error(ao));
        cao_destroy(ao);
        return 1;
    }
    cao_frame frame = {0};
    frame.depth_texture = tex[1];
    frame.normal_texture = 0; /* reconstructed from depth by the library */
    frame.zbuffer_texture = tex[2];
    memcpy(frame.proj, proj, sizeof frame.proj);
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
           cao_method_name(desc.method), half ? ", half resolution" : "");
    for (int i = 0; i < r.passes; i++)
        printf(" %s", r.pass_names[i]);
    printf(")\n");
    return 0;
}
