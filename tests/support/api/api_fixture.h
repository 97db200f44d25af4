/* api_fixture.h - what the API tests (test_api.c, test_api_render.c)
 * share: one surfaceless EGL context per process (GL 4.5 core, debug
 * output on), GL errors turned into test failures, the application's
 * loader, and a G-buffer ray-cast on the CPU from an analytic scene (a
 * sphere resting on a floor). Like src/sample it sees the public header
 * and nothing else of the project (its CMake target links curvao::curvao,
 * GL, EGL and cmocka alone). Include after cmocka.h; the target defines
 * GL_GLEXT_PROTOTYPES for it and its users. */
#ifndef CURVAO_TEST_API_FIXTURE_H
#define CURVAO_TEST_API_FIXTURE_H

#include <EGL/egl.h>
#include <GL/glcorearb.h>
#include <curvao.h>

#include <stdbool.h>
#include <stddef.h>

/* The process's context, made current on first use (later calls: no-op). */
void ta_context(void);
/* Its display and context, for tests that unbind and rebind it. */
EGLDisplay ta_display(void);
EGLContext ta_egl_context(void);

/* False (and "where: GL error: ..." in err) if a GL error was reported
 * through KHR_debug since the last call; each error is reported once. */
bool ta_gl_check(const char *where, char *err, size_t errlen);

/* The application's loader, handed to cao_desc.get_proc_address. */
void *ta_loader(const char *name);

/* A w x h GL_TEXTURE_2D of format, one level, nearest, clamped. */
GLuint ta_texture(GLenum format, int w, int h);

/* A 6x6 floor at y = 0 with a sphere of radius 0.35 standing on it, seen
 * from (0.5, 1.4, 3) towards (0, 0.3, 0) with a 50-degree perspective;
 * each pixel's ray is intersected on the CPU. Linear view depth in an R32F
 * texture (0 = background), view-space unit normals in an RGBA16F one, the
 * rows in GL order (row 0 at the bottom). */
typedef struct ta_gbuffer {
    int w, h;
    GLuint depth, normal;
    float proj[16];
} ta_gbuffer;

ta_gbuffer ta_gbuffer_make(int w, int h);
void ta_gbuffer_free(ta_gbuffer *g);
/* A frame of g's depth, normals and projection (everything else 0). */
cao_frame ta_frame_of(const ta_gbuffer *g);

/* A context for a method spec ("hbao:dirs=4,steps=3"), set through the
 * method table as a tool would, at w x h with R = 0.5; fails the test on
 * any error. */
cao_context *ta_create_ao(const char *spec, int w, int h);

#endif
