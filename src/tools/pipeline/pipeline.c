/* pipeline.c - scene -> G-buffer (+ per-vertex curvature) -> AO, and the
 * depth kinds (pipeline.h); the method spec is pipeline_spec.c. */
#include "pipeline.h"
#include "util.h"

#include "vcurv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static vcurv_mesh vcurv_mesh_of(const scene *s)
{
    const scene_mesh *m = &s->mesh;
    return (vcurv_mesh){m->positions, m->normals, m->indices, m->vertex_count,
                        m->index_count};
}

bool pipe_check_method(const pipe_method *m, const scene *s, char *err,
                       size_t errlen)
{
    if (m->kind != PIPE_KIND_AO || !m->mesh_source || !(m->smooth > 0))
        return true;
    vcurv_mesh vm = vcurv_mesh_of(s);
    vcurv_desc d = {.smooth_radius = m->smooth * s->ao_radius};
    vcurv_stats st;
    char why[256];
    if (!vcurv_smooth_work(&vm, &d, &st, why, sizeof why)) {
        snprintf(err, errlen, "--method %s: %s: %s", m->spec, s->file, why);
        return false;
    }
    if (!st.over_bound)
        return true;
    /* The work grows with the square of the radius while the disc is
       small against the mesh: a radius that fits, with a margin. */
    double fits =
        0.9 * m->smooth * sqrt(st.smooth_visits_bound / st.smooth_visits);
    snprintf(err, errlen,
             "--method %s: smooth: expected a smoothing whose work fits the "
             "bound of %.3g vertex visits (about 20 s of precompute); "
             "smooth=%g (%g world units) on %s's mesh would visit about %.3g "
             "(%.0f for each of its %u vertices); smooth=%.2g or less fits",
             m->spec, st.smooth_visits_bound, (double)m->smooth,
             (double)d.smooth_radius, s->file, st.smooth_visits,
             st.smooth_visits / (double)st.estimated_vertices,
             st.estimated_vertices, fits);
    return false;
}

static bool compute_vertex_curvature(const scene *s, float smooth, pipe_view *v,
                                     char *err, size_t errlen)
{
    const scene_mesh *m = &s->mesh;
    v->vertex_curvature = malloc(2 * sizeof(float) * m->vertex_count);
    if (!v->vertex_curvature) {
        snprintf(err, errlen, "out of memory for per-vertex curvature");
        return false;
    }
    vcurv_mesh vm = vcurv_mesh_of(s);
    vcurv_desc d = {.smooth_radius = smooth * s->ao_radius};
    vcurv_stats st;
    double t0 = util_now_s();
    bool ok = vcurv_compute(&vm, &d, v->vertex_curvature, &st, err, errlen);
    v->vcurv_s = util_now_s() - t0;
    return ok;
}

bool pipe_parse_depth(const char *name, pipe_depth *out)
{
    static const pipe_depth all[] = {PIPE_DEPTH_LINEAR, PIPE_DEPTH_HW,
                                     PIPE_DEPTH_HW_REVERSE};
    for (size_t i = 0; name && i < sizeof all / sizeof all[0]; i++)
        if (strcmp(name, pipe_depth_name(all[i])) == 0)
            return *out = all[i], true;
    return false;
}

const char *pipe_depth_name(pipe_depth d)
{
    switch (d) {
    case PIPE_DEPTH_HW: return "hw";
    case PIPE_DEPTH_HW_REVERSE: return "hw-reverse";
    default: return "linear";
    }
}

/* The z row of proj for reverse-Z with glClipControl ZERO_TO_ONE: near maps
 * to 1 and infinity to 0 (z_ndc = near / d) for a perspective camera; near
 * to 1 and far to 0 for an orthographic one (z_ndc = (far - d) / (far -
 * near): no infinite far plane with parallel rays). x, y, w rows unchanged. */
static void reverse_z_proj(const scene_camera *c, float p[16])
{
    double n = c->near_z, f = c->far_z;
    if (c->projection == SCENE_ORTHOGRAPHIC) {
        p[10] = (float)(1.0 / (f - n)); /* P[2][2] */
        p[14] = (float)(f / (f - n));   /* P[3][2] */
    } else {
        p[10] = 0.0f;
        p[14] = (float)n;
    }
}

bool pipe_view_create(const scene *s, int width, int height, bool albedo,
                      float mesh_smooth, pipe_view *out, char *err,
                      size_t errlen)
{
    return pipe_view_create_depth(s, width, height, albedo, mesh_smooth,
                                  PIPE_DEPTH_LINEAR, out, err, errlen);
}

/* The view's matrices; its vertex_curvature is already set (or NULL). */
static bool finish_view(const scene *s, int width, int height, bool albedo,
                        pipe_depth depth, pipe_view *out, char *err,
                        size_t errlen)
{
    out->width = width;
    out->height = height;
    out->depth = depth;
    scene_view_matrix(&s->camera, out->view);
    scene_proj_matrix(&s->camera, width, height, out->proj);
    if (depth == PIPE_DEPTH_HW_REVERSE)
        reverse_z_proj(&s->camera, out->proj);
    gbuf_desc gd = {width, height, albedo, out->vertex_curvature,
                    depth == PIPE_DEPTH_HW_REVERSE ? GBUF_DEPTH_REVERSE
                                                   : GBUF_DEPTH_STANDARD};
    if (!gbuf_create(&gd, s, &out->gbuffer, err, errlen)) {
        free(out->vertex_curvature);
        out->vertex_curvature = NULL;
        return false;
    }
    gbuf_draw(&out->gbuffer, out->view, out->proj);
    return true;
}

bool pipe_view_create_depth(const scene *s, int width, int height, bool albedo,
                            float mesh_smooth, pipe_depth depth, pipe_view *out,
                            char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (mesh_smooth >= 0 &&
        !compute_vertex_curvature(s, mesh_smooth, out, err, errlen))
        return false;
    return finish_view(s, width, height, albedo, depth, out, err, errlen);
}

bool pipe_view_create_like(const scene *s, const pipe_view *like, int width,
                           int height, bool albedo, pipe_view *out, char *err,
                           size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (like->vertex_curvature) {
        size_t bytes = 2 * sizeof(float) * s->mesh.vertex_count;
        out->vertex_curvature = malloc(bytes);
        if (!out->vertex_curvature) {
            snprintf(err, errlen, "out of memory for per-vertex curvature");
            return false;
        }
        memcpy(out->vertex_curvature, like->vertex_curvature, bytes);
    }
    return finish_view(s, width, height, albedo, like->depth, out, err, errlen);
}

void pipe_view_destroy(pipe_view *v)
{
    gbuf_destroy(&v->gbuffer);
    free(v->vertex_curvature);
    memset(v, 0, sizeof *v);
}

cao_result pipe_create_ao(const pipe_method *m, const scene *s,
                          const pipe_view *v, const ctx *c, cao_context **out)
{
    cao_desc d = m->desc;
    d.width = v->width;
    d.height = v->height;
    d.radius = s->ao_radius;
    d.get_proc_address = ctx_loader(c);
    return cao_create(&d, out);
}

cao_frame pipe_frame_for(const pipe_method *m, const pipe_view *v)
{
    cao_frame f = pipe_frame(v);
    if (m && m->normals_from_depth)
        f.normal_texture = 0;
    return f;
}

cao_frame pipe_frame(const pipe_view *v)
{
    cao_frame f = {0};
    f.depth_texture = v->gbuffer.depth_tex;
    f.normal_texture = v->gbuffer.normal_tex;
    f.curvature_texture = v->gbuffer.curvature_tex;
    f.zbuffer_texture = v->gbuffer.zbuffer_tex;
    memcpy(f.proj, v->proj, sizeof f.proj);
    if (v->depth != PIPE_DEPTH_LINEAR) {
        f.depth_kind = CAO_DEPTH_HARDWARE;
        f.depth_texture = v->gbuffer.zbuffer_tex;
        f.depth_zero_to_one = v->depth == PIPE_DEPTH_HW_REVERSE;
    }
    return f;
}

void pipe_print_resources(const char *label, const cao_context *ao,
                          const pipe_view *v)
{
    cao_resources r;
    cao_get_resources(ao, &r);
    printf("resources %s:\n  passes:", label);
    for (int i = 0; i < r.passes; i++)
        printf(" %s", r.pass_names[i]);
    printf("\n  programs:");
    for (int i = 0; i < r.programs; i++)
        printf(" %s", r.program_names[i]);
    printf("\n  ao textures: %zu bytes (noise textures %d, blur targets %d)\n",
           r.texture_bytes, r.noise_textures, r.blur_targets);
    printf("  g-buffer: %d attachments + depth, %zu bytes textures, %zu bytes "
           "vertex/index buffers%s\n",
           v->gbuffer.attachments, v->gbuffer.texture_bytes,
           v->gbuffer.buffer_bytes,
           v->vertex_curvature ? " (with per-vertex curvature)" : "");
}
