/* ref_fixtures.c - see ref_fixtures.h. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "ref_fixtures.h"
#include "harness.h"

#include <stdio.h>
#include <string.h>

#define TH_REF_PI 3.14159265358979323846

ref_image th_ref_render(const scene *s, int w, int h, int spp, float target,
                        uint32_t seed, int threads, ref_stats *st_out)
{
    ref_desc d;
    memset(&d, 0, sizeof d);
    d.width = w;
    d.height = h;
    d.spp = spp;
    d.target_stderr = target;
    d.seed = seed;
    d.threads = threads;
    d.quiet = true;
    ref_image img;
    ref_stats st;
    char err[512];
    if (!ref_render(s, &d, &img, &st, err, sizeof err))
        fail_msg("ref_render: %s", err);
    if (st_out)
        *st_out = st;
    return img;
}

void th_camera_ray(const scene_camera *c, int x, int y, int w, int h,
                   double d[3])
{
    double f[3], r[3], u[3], len = 0.0;
    for (int i = 0; i < 3; i++) {
        f[i] = (double)c->target[i] - (double)c->eye[i];
        len += f[i] * f[i];
    }
    for (int i = 0; i < 3; i++)
        f[i] /= sqrt(len);
    r[0] = f[1] * c->up[2] - f[2] * c->up[1];
    r[1] = f[2] * c->up[0] - f[0] * c->up[2];
    r[2] = f[0] * c->up[1] - f[1] * c->up[0];
    len = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    for (int i = 0; i < 3; i++)
        r[i] /= len;
    u[0] = r[1] * f[2] - r[2] * f[1];
    u[1] = r[2] * f[0] - r[0] * f[2];
    u[2] = r[0] * f[1] - r[1] * f[0];
    double th = tan(0.5 * (double)c->fov_y_deg * TH_REF_PI / 180.0),
           aspect = (double)w / h;
    double nx = (2.0 * x + 1.0) / w - 1.0, ny = 1.0 - (2.0 * y + 1.0) / h;
    for (int i = 0; i < 3; i++)
        d[i] = f[i] + nx * th * aspect * r[i] + ny * th * u[i];
}

static const char *wall_json(char *buf, size_t n, double scale)
{
    snprintf(buf, n,
             "{\"camera\": {\"eye\": [0,%g,%g], \"target\": [0,0,%g], "
             "\"fov_y_deg\": 50,"
             " \"near\": %g, \"far\": %g}, \"ao\": {\"radius\": %g},"
             " \"objects\": [{\"type\": \"plane\", \"size\": [%g,%g]},"
             " {\"type\": \"box\", \"size\": [%g,%g,%g],"
             "  \"transform\": {\"translate\": [0,%g,%g]}}]}",
             2.5 * scale, 2.2 * scale, 0.7 * scale, 0.01 * scale, 100.0 * scale,
             1.0 * scale, 20.0 * scale, 20.0 * scale, 6.0 * scale, 3.0 * scale,
             0.2 * scale, 1.5 * scale, -0.1 * scale);
    return buf;
}

void th_wall_scene(double scale, scene *out)
{
    char json[1024];
    th_scene(wall_json(json, sizeof json, scale), out);
}

bool th_ref_same_image(const ref_image *a, const ref_image *b)
{
    size_t px = (size_t)a->width * (size_t)a->height;
    return a->width == b->width && a->height == b->height &&
           memcmp(a->ao, b->ao, px * sizeof(float)) == 0 &&
           memcmp(a->stderr_, b->stderr_, px * sizeof(float)) == 0 &&
           memcmp(a->depth, b->depth, px * sizeof(float)) == 0 &&
           memcmp(a->normal, b->normal, 3 * px * sizeof(float)) == 0;
}
