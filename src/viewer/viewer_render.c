/* viewer_render.c - the viewer's GL side: set-up and teardown, the AO
 * contexts (cao_create, or a cached one), the G-buffer, and the redraw of
 * what changed (G-buffer, AO pass, composite) into the kept picture. */
#include "viewer_internal.h"

#include "glh.h"
#include "gpu_shaders.h"
#include "util.h"

#include <stdio.h>
#include <string.h>

/* ---- AO, G-buffer, picture ---------------------------------------------- */

static void *gl_loader(const char *name)
{
    return (void *)glfwGetProcAddress(name);
}

/* Two descs that differ at most in R: one context serves both, R moved by
 * cao_set_radius (a uniform; nothing rebuilt). */
static bool same_but_radius(const cao_desc *a, const cao_desc *b)
{
    cao_desc x = *a, y = *b;
    x.radius = y.radius = 0;
    return memcmp(&x, &y, sizeof x) == 0;
}

/* The AO context for desc and R: cao_create (programs built, and llvmpipe
 * compiles them again at their first draw), or one of the last
 * VIEW_AO_CACHE contexts when the desc is one seen before but for R (the R
 * slider dragged: cao_set_radius; an integer slider dragged back and forth,
 * a method flipped and back). `keep` (the other side of the split) is never
 * the one evicted. */
static bool ao_for(viewer *vw, const cao_desc *want, cao_context *keep,
                   cao_context **out)
{
    cao_desc d;
    memset(&d, 0, sizeof d);
    d = *want;
    d.width = vw->o.width;
    d.height = vw->o.height;
    d.radius = vw->ui.radius;
    d.get_proc_address = gl_loader;
    vw->tick++;
    vw->ao_dirty = true;
    ao_slot *lru = NULL;
    for (int i = 0; i < VIEW_AO_CACHE; i++) {
        ao_slot *sl = &vw->cache[i];
        if (sl->ao && same_but_radius(&sl->desc, &d) &&
            (sl->desc.radius == d.radius ||
             cao_set_radius(sl->ao, d.radius) == CAO_OK)) {
            sl->desc.radius = d.radius;
            sl->used = vw->tick;
            *out = sl->ao;
            vw->ao_cache_hits++;
            return true;
        }
        if ((!sl->ao || sl->ao != keep) && (!lru || sl->used < lru->used))
            lru = sl;
    }
    cao_destroy(lru->ao);
    memset(lru, 0, sizeof *lru);
    *out = NULL;
    cao_context *ao = NULL;
    if (cao_create(&d, &ao) != CAO_OK) {
        snprintf(vw->message, sizeof vw->message, "cao_create: %s",
                 cao_last_error(ao));
        cao_destroy(ao);
        return false;
    }
    lru->desc = d;
    lru->ao = ao;
    lru->used = vw->tick;
    *out = ao;
    vw->message[0] = '\0';
    return true;
}

bool viewer_make_ao(viewer *vw)
{
    return ao_for(vw, &vw->ui.desc, vw->ui.split ? vw->ao_b : NULL, &vw->ao);
}

/* The split's right side; none (and nothing made) when the split is off. */
bool viewer_make_ao_b(viewer *vw)
{
    if (!vw->ui.split) {
        vw->ao_b = NULL;
        vw->pic_dirty = true;
        return true;
    }
    return ao_for(vw, &vw->ui.desc_b, vw->ao, &vw->ao_b);
}

static bool wants_mesh_curvature(const viewer *vw)
{
    return vw->ui.desc.source == CAO_SOURCE_TEXTURE ||
           (vw->ui.split && vw->ui.desc_b.source == CAO_SOURCE_TEXTURE);
}

/* The G-buffer; with per-vertex curvature when the method reads it. */
bool viewer_make_view(viewer *vw, char *err, size_t n)
{
    bool mesh = wants_mesh_curvature(vw);
    /* per-vertex curvature is smoothed at a fraction of R: recomputed when
       R changes, as `render` of the saved state would */
    if (vw->have_view && (vw->v.vertex_curvature != NULL) == mesh &&
        (!mesh || vw->view_radius == vw->ui.radius))
        return true;
    vw->view_radius = vw->ui.radius;
    if (vw->have_view)
        pipe_view_destroy(&vw->v);
    vw->have_view = false;
    vw->s.ao_radius = vw->ui.radius;
    float smooth =
        mesh ? (vw->method.smooth >= 0 ? vw->method.smooth : 0.25f) : -1.0f;
    if (!pipe_view_create(&vw->s, vw->o.width, vw->o.height, true, smooth,
                          &vw->v, err, n))
        return false;
    vw->have_view = true;
    vw->gbuf_dirty = true;
    return true;
}

static double median_ms(const viewer *vw)
{
    double t[VIEW_TIMING_FRAMES];
    int n = vw->ao_n;
    memcpy(t, vw->ao_ms, sizeof t);
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && t[j - 1] > t[j]; j--) {
            double x = t[j];
            t[j] = t[j - 1];
            t[j - 1] = x;
        }
    return n ? (n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2])) : 0;
}

static double timed_render(viewer *vw, cao_context *ao)
{
    cao_frame f = pipe_frame(&vw->v);
    glFinish();
    double t0 = util_now_s();
    cao_result r = cao_render(ao, &f);
    glFinish();
    if (r != CAO_OK)
        snprintf(vw->message, sizeof vw->message, "cao_render: %s",
                 cao_last_error(ao));
    return 1e3 * (util_now_s() - t0);
}

/* The AO pass (both sides when split); the panel's ms is the left's. */
static void run_ao(viewer *vw)
{
    double ms = timed_render(vw, vw->ao);
    if (vw->ui.split && vw->ao_b)
        timed_render(vw, vw->ao_b);
    vw->ao_ms[vw->ao_i] = ms;
    vw->ao_i = (vw->ao_i + 1) % VIEW_TIMING_FRAMES;
    if (vw->ao_n < VIEW_TIMING_FRAMES)
        vw->ao_n++;
    vw->ui.ao_ms = median_ms(vw);
    vw->ui.ao_runs++;
    vw->pic_dirty = true;
    vw->metrics_dirty = true;
}

void viewer_redraw(viewer *vw)
{
    if (vw->gbuf_dirty) {
        scene_view_matrix(&vw->s.camera, vw->v.view);
        gbuf_draw(&vw->v.gbuffer, vw->v.view, vw->v.proj);
        vw->ui.gbuf_runs++;
        vw->gbuf_dirty = false;
        vw->ao_dirty = true;
        vw->curv_dirty = true;
        vw->view_gen++;
        vw->view_changed_t = util_now_s();
    }
    if (vw->ao_dirty && vw->ao)
        run_ao(vw);
    vw->ao_dirty = false;
    int mode = vw->ui.display;
    if ((mode == UI_DISPLAY_K1 || mode == UI_DISPLAY_K2) && vw->curv_dirty)
        viewer_display_curvature(vw);
    if (vw->ui.error.on && vw->metrics_dirty)
        viewer_ref_metrics(vw);
    if (vw->pic_dirty) {
        viewer_display_draw(vw);
        vw->pic_dirty = false;
    }
}

bool viewer_gl_setup(viewer *vw, char *err, size_t n)
{
    const char *missing = NULL;
    if (!cao__gl_load(gl_loader, &missing)) {
        snprintf(err, n, "OpenGL function %s is missing", missing);
        return false;
    }
    vw->blit = (void (*)(GLuint, GLuint, GLint, GLint, GLint, GLint, GLint,
                         GLint, GLint, GLint, GLbitfield,
                         GLenum))glfwGetProcAddress("glBlitNamedFramebuffer");
    vw->scissor = (void (*)(GLint, GLint, GLsizei, GLsizei))glfwGetProcAddress(
        "glScissor");
    if (!vw->blit || !vw->scissor) {
        snprintf(err, n, "OpenGL function %s is missing",
                 vw->blit ? "glScissor" : "glBlitNamedFramebuffer");
        return false;
    }
    vw->shade_prog =
        glh_program(gpu_shader_find, "fullscreen.vert", "shade.frag",
                    "#define CAO_SHADE_AO 1\n", err, n);
    vw->aoview_prog = vw->shade_prog
                          ? glh_program(gpu_shader_find, "fullscreen.vert",
                                        "view_ao.frag", NULL, err, n)
                          : 0;
    if (!vw->aoview_prog)
        return false;
    vw->vao = glh_empty_vao();
    vw->pic_tex = glh_texture(GL_RGBA8, vw->o.width, vw->o.height);
    vw->pic_fbo = glh_framebuffer(&vw->pic_tex, 1, 0, err, n);
    return vw->pic_fbo != 0;
}

void viewer_gl_teardown(viewer *vw)
{
    viewer_display_teardown(vw);
    for (int i = 0; i < VIEW_AO_CACHE; i++)
        cao_destroy(vw->cache[i].ao);
    memset(vw->cache, 0, sizeof vw->cache);
    vw->ao = vw->ao_b = NULL;
    if (vw->have_view)
        pipe_view_destroy(&vw->v);
    vw->have_view = false;
    if (vw->pic_fbo)
        glDeleteFramebuffers(1, &vw->pic_fbo);
    if (vw->pic_tex)
        glDeleteTextures(1, &vw->pic_tex);
    if (vw->vao)
        glDeleteVertexArrays(1, &vw->vao);
    if (vw->shade_prog)
        glDeleteProgram(vw->shade_prog);
    if (vw->aoview_prog)
        glDeleteProgram(vw->aoview_prog);
}
