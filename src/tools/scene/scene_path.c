/* scene_path.c - the scene file's "camera_path": keyframes interpolated by
 * non-uniform Catmull-Rom (Barry-Goldman, parameterised by time), or an orbit
 * around a centre; its keys, ranges and checks; the camera at a time.
 * Internal to the scene component (scene_path.h); the schema and the
 * interpolation are documented in README's "Scene files". */
#include "scene_path.h"

#include "scene_camera.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* An orbit's cameras are checked at this many evenly spaced times over its
 * duration (beside the exact cone test in up_off_cone): what they catch is
 * an eye that rounds onto a far-away centre in float. */
#define SCENE_PATH_ORBIT_SAMPLES 64

static const double k_pi = 3.14159265358979323846;

void scene_path_free(scene_path *p)
{
    free(p->keys);
    memset(p, 0, sizeof *p);
}

/* ---------------------------------------------------------------------- */
/* evaluation                                                             */
/* ---------------------------------------------------------------------- */

static const float *key_point(const scene_path_key *k, int target)
{
    return target ? k->target : k->eye;
}

/* dP/dt at key i: the Barry-Goldman tangent of non-uniform Catmull-Rom,
 * the time-weighted mean of the two neighbouring chords' velocities. The
 * end keys are reflected (a phantom key 2 P0 - P1 at t 2 t0 - t1), which
 * makes their tangent the velocity of their one chord: two keys give a
 * straight line at constant speed. */
static void key_tangent(const scene_path *p, uint32_t i, int target,
                        double m[3])
{
    const scene_path_key *k = p->keys;
    uint32_t lo = i > 0 ? i - 1 : 0;
    uint32_t hi = i + 1 < p->key_count ? i + 1 : i;
    if (i == 0 || i + 1 == p->key_count) {
        double dt = (double)k[hi].t - (double)k[lo].t;
        for (int j = 0; j < 3; j++)
            m[j] = ((double)key_point(&k[hi], target)[j] -
                    (double)key_point(&k[lo], target)[j]) /
                   dt;
        return;
    }
    double d0 = (double)k[i].t - (double)k[lo].t;
    double d1 = (double)k[hi].t - (double)k[i].t;
    for (int j = 0; j < 3; j++) {
        double pm = key_point(&k[lo], target)[j];
        double pi = key_point(&k[i], target)[j];
        double pp = key_point(&k[hi], target)[j];
        m[j] = (d1 * (pi - pm) / d0 + d0 * (pp - pi) / d1) / (d0 + d1);
    }
}

/* The segment [keys[i].t, keys[i+1].t) holding t (t inside the path). */
static uint32_t segment_of(const scene_path *p, double t)
{
    uint32_t lo = 0, hi = p->key_count - 1;
    while (hi - lo > 1) {
        uint32_t mid = lo + (hi - lo) / 2;
        if ((double)p->keys[mid].t <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* Cubic Hermite on segment i with the keys' tangents: at s = 0 the weights
 * are exactly (1, 0, 0, 0), so a key's time gives the key's point. */
static void spline_point(const scene_path *p, uint32_t i, double t, int target,
                         float out[3])
{
    const scene_path_key *a = &p->keys[i], *b = &p->keys[i + 1];
    double dt = (double)b->t - (double)a->t, s = (t - (double)a->t) / dt;
    double s2 = s * s, s3 = s2 * s;
    double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
    double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    double ma[3], mb[3];
    key_tangent(p, i, target, ma);
    key_tangent(p, i + 1, target, mb);
    for (int j = 0; j < 3; j++) {
        double x = h00 * key_point(a, target)[j] + h10 * dt * ma[j] +
                   h01 * key_point(b, target)[j] + h11 * dt * mb[j];
        /* Keys very unevenly spaced in time (1e-30 s then 1e6 s) overshoot
           without bound: held to the scene's coordinate bound, which the
           rest of the tools assume (an inf eye would also fail the basis
           check and fall back to the key). */
        out[j] = (float)fmax(-SCENE_MAX_COORD, fmin(SCENE_MAX_COORD, x));
    }
}

static double path_duration(const scene_path *p)
{
    switch (p->kind) {
    case SCENE_PATH_KEYFRAMES: return (double)p->keys[p->key_count - 1].t;
    case SCENE_PATH_ORBIT: return (double)p->seconds;
    default: return 0;
    }
}

static void orbit_eye(const scene_path *p, double t, float eye[3])
{
    double deg = (double)p->start_deg +
                 360.0 * (double)p->turns * t / (double)p->seconds;
    double a = deg * k_pi / 180.0;
    eye[0] = (float)((double)p->center[0] + (double)p->radius * sin(a));
    eye[1] = (float)((double)p->center[1] + (double)p->height);
    eye[2] = (float)((double)p->center[2] + (double)p->radius * cos(a));
}

static void path_camera_at(const scene_path *p, const scene_camera *still,
                           double t, scene_camera *out)
{
    *out = *still;
    double d = path_duration(p);
    t = t > 0 ? (t < d ? t : d) : 0; /* NaN -> 0 */
    if (p->kind == SCENE_PATH_ORBIT) {
        orbit_eye(p, t, out->eye);
        memcpy(out->target, p->center, sizeof out->target);
    } else if (p->kind == SCENE_PATH_KEYFRAMES) {
        const scene_path_key *first = &p->keys[0];
        const scene_path_key *last = &p->keys[p->key_count - 1];
        const scene_path_key *k = t <= (double)first->t  ? first
                                  : t >= (double)last->t ? last
                                                         : NULL;
        if (k) {
            memcpy(out->eye, k->eye, sizeof out->eye);
            memcpy(out->target, k->target, sizeof out->target);
            return;
        }
        uint32_t i = segment_of(p, t);
        spline_point(p, i, t, 0, out->eye);
        spline_point(p, i, t, 1, out->target);
        /* Only the keys are checked at load: at the (measure-zero) times a
           spline passes exactly through its target, or views exactly along
           up, the key before stands in rather than a NaN view. */
        if (scene_camera_basis_problem(out)) {
            memcpy(out->eye, p->keys[i].eye, sizeof out->eye);
            memcpy(out->target, p->keys[i].target, sizeof out->target);
        }
    }
}

bool scene_has_path(const scene *s)
{
    return s->path.kind != SCENE_PATH_NONE;
}

double scene_path_duration(const scene *s)
{
    return path_duration(&s->path);
}

void scene_camera_at(const scene *s, double t, scene_camera *out)
{
    path_camera_at(&s->path, &s->camera, t, out);
}

/* ---------------------------------------------------------------------- */
/* parsing and checks                                                     */
/* ---------------------------------------------------------------------- */

/* A camera of the path, held to what the still camera is. */
static bool check_camera(const sj_ctx *c, const char *path,
                         const scene_camera *cam, const char *where)
{
    float d[3] = {cam->target[0] - cam->eye[0], cam->target[1] - cam->eye[1],
                  cam->target[2] - cam->eye[2]};
    if (d[0] == 0 && d[1] == 0 && d[2] == 0)
        return sj_fail(c, path, "expected eye != target%s", where);
    float x[3] = {d[1] * cam->up[2] - d[2] * cam->up[1],
                  d[2] * cam->up[0] - d[0] * cam->up[2],
                  d[0] * cam->up[1] - d[1] * cam->up[0]};
    if (x[0] == 0 && x[1] == 0 && x[2] == 0)
        return sj_fail(c, path,
                       "expected camera.up not parallel to the view "
                       "direction target - eye%s",
                       where);
    const char *why = scene_camera_basis_problem(cam);
    return why ? sj_fail(c, path, "%s%s", why, where) : true;
}

static bool parse_key(const sj_ctx *c, const cJSON *obj, uint32_t i,
                      const scene_camera *still, scene_path *p)
{
    static const char *const keys[] = {"t", "eye", "target", NULL};
    char path[64];
    snprintf(path, sizeof path, "camera_path.keyframes[%u]", i);
    scene_path_key *k = &p->keys[i];
    if (!cJSON_IsObject(obj))
        return sj_fail_got(c, path, obj, "expected an object {t, eye, target}");
    if (!sj_only_keys(c, obj, path, keys) ||
        !sj_number(c, obj, "t", path, true, 0, 0, SCENE_PATH_MAX_SECONDS, false,
                   &k->t) ||
        !sj_vec(c, obj, "eye", path, true, 3, NULL, -SCENE_MAX_COORD,
                SCENE_MAX_COORD, k->eye) ||
        !sj_vec(c, obj, "target", path, true, 3, NULL, -SCENE_MAX_COORD,
                SCENE_MAX_COORD, k->target))
        return false;
    if (i > 0 && !(k->t > p->keys[i - 1].t)) {
        char tp[80];
        sj_join_path(tp, sizeof tp, path, "t");
        return sj_fail(c, tp,
                       "expected a number greater than keyframes[%u].t (%g), "
                       "got %g",
                       i - 1, (double)p->keys[i - 1].t, (double)k->t);
    }
    scene_camera cam = *still;
    memcpy(cam.eye, k->eye, sizeof cam.eye);
    memcpy(cam.target, k->target, sizeof cam.target);
    return check_camera(c, path, &cam, "");
}

static bool parse_keyframes(const sj_ctx *c, const cJSON *arr,
                            const scene_camera *still, scene_path *p)
{
    int n = cJSON_IsArray(arr) ? cJSON_GetArraySize(arr) : -1;
    if (n < 2 || n > SCENE_PATH_MAX_KEYS)
        return sj_fail_got(c, "camera_path.keyframes", arr,
                           "expected an array of 2 to %d keyframes {t, eye, "
                           "target}",
                           SCENE_PATH_MAX_KEYS);
    p->kind = SCENE_PATH_KEYFRAMES;
    p->keys = calloc((size_t)n, sizeof *p->keys);
    if (!p->keys)
        return sj_fail(c, "camera_path.keyframes", "out of memory");
    p->key_count = (uint32_t)n;
    uint32_t i = 0;
    for (const cJSON *e = arr->child; e; e = e->next, i++)
        if (!parse_key(c, e, i, still, p))
            return false;
    return true;
}

/* The view directions of an orbit sweep a cone about y; an up on that cone
 * (or its mirror) is parallel to the view somewhere on the circle, possibly
 * between the samples. Tolerance: the angle between up and the cone,
 * radians, far below any orbit a user would fly. */
#define SCENE_PATH_CONE_EPS 1e-6

static bool up_off_cone(const scene_path *p, const float up[3])
{
    double r = p->radius, h = p->height;
    double nu = sqrt((double)up[0] * up[0] + (double)up[1] * up[1] +
                     (double)up[2] * up[2]);
    double phi_u = acos(fmax(-1.0, fmin(1.0, (double)up[1] / nu)));
    double phi_f = atan2(r, -h); /* view direction's angle from +y */
    return fabs(phi_u - phi_f) > SCENE_PATH_CONE_EPS &&
           fabs(phi_u - (k_pi - phi_f)) > SCENE_PATH_CONE_EPS;
}

static bool check_orbit(const sj_ctx *c, const scene_path *p,
                        const scene_camera *still)
{
    const char *path = "camera_path.orbit";
    double ex = fabs((double)p->center[0]) + (double)p->radius;
    double ez = fabs((double)p->center[2]) + (double)p->radius;
    double ey = fabs((double)p->center[1] + (double)p->height);
    if (ex > SCENE_MAX_COORD || ey > SCENE_MAX_COORD || ez > SCENE_MAX_COORD)
        return sj_fail(c, path,
                       "expected eye positions within +-%g (|center| + "
                       "radius, center[1] + height)",
                       SCENE_MAX_COORD);
    if (!up_off_cone(p, still->up))
        return sj_fail(c, path,
                       "expected camera.up not parallel to the view "
                       "direction anywhere on the orbit (up lies on the cone "
                       "of view directions; change height or radius)");
    for (int j = 0; j <= SCENE_PATH_ORBIT_SAMPLES; j++) {
        double t = (double)p->seconds * j / SCENE_PATH_ORBIT_SAMPLES;
        scene_camera cam;
        path_camera_at(p, still, t, &cam);
        char where[64];
        snprintf(where, sizeof where, " (on the orbit at t = %g)", t);
        if (!check_camera(c, path, &cam, where))
            return false;
    }
    return true;
}

static bool parse_orbit(const sj_ctx *c, const cJSON *parent,
                        const scene_camera *still, scene_path *p)
{
    static const char *const keys[] = {
        "center", "radius", "height", "seconds", "start_deg", "turns", NULL};
    const char *path = "camera_path.orbit";
    const cJSON *o;
    if (!sj_object(c, parent, "orbit", "camera_path", true, &o) ||
        !sj_only_keys(c, o, path, keys) ||
        !sj_vec(c, o, "center", path, true, 3, NULL, -SCENE_MAX_COORD,
                SCENE_MAX_COORD, p->center) ||
        !sj_number(c, o, "radius", path, true, 0, 0, SCENE_MAX_COORD, true,
                   &p->radius) ||
        !sj_number(c, o, "height", path, true, 0, -SCENE_MAX_COORD,
                   SCENE_MAX_COORD, false, &p->height) ||
        !sj_number(c, o, "seconds", path, true, 0, 0, SCENE_PATH_MAX_SECONDS,
                   true, &p->seconds) ||
        !sj_number(c, o, "start_deg", path, false, 0, -SCENE_MAX_ROTATE_DEG,
                   SCENE_MAX_ROTATE_DEG, false, &p->start_deg) ||
        !sj_number(c, o, "turns", path, false, 1, -SCENE_PATH_MAX_TURNS,
                   SCENE_PATH_MAX_TURNS, false, &p->turns))
        return false;
    if (p->turns == 0)
        return sj_fail(c, "camera_path.orbit.turns",
                       "expected a non-zero number (negative: clockwise "
                       "seen from above)");
    p->kind = SCENE_PATH_ORBIT;
    return check_orbit(c, p, still);
}

bool scene_parse_path(const sj_ctx *c, const cJSON *root,
                      const scene_camera *still, scene_path *out)
{
    static const char *const keys[] = {"keyframes", "orbit", NULL};
    const cJSON *o;
    memset(out, 0, sizeof *out);
    if (!sj_object_hinted(c, root, "camera_path", "", false,
                          "the keyframes go in {\"keyframes\": [...]} or "
                          "{\"orbit\": {...}} for an orbit",
                          &o))
        return false;
    if (!o)
        return true;
    if (!sj_only_keys(c, o, "camera_path", keys))
        return false;
    const cJSON *kf = cJSON_GetObjectItemCaseSensitive(o, "keyframes");
    bool orbit = cJSON_GetObjectItemCaseSensitive(o, "orbit") != NULL;
    if (!kf == !orbit)
        return sj_fail(c, "camera_path",
                       "expected exactly one of keyframes, orbit");
    return kf ? parse_keyframes(c, kf, still, out)
              : parse_orbit(c, o, still, out);
}
