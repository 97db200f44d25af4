/* ref_embree.c - the reference's Embree 3 device and scene (see
 * ref_internal.h): one triangle geometry holding exactly the scene's
 * triangles, its errors recorded for the tracer to report.
 *
 * Choices, and why:
 * - Robust intersection (RTC_SCENE_FLAG_ROBUST): without it rays slipped
 *   out of a closed 256-segment sphere through its edges (8 of 4.2M rays;
 *   the ground truth must give exactly 0 there). It costs ~12 % of trace time.
 * - BVH quality by measurement on the full Stanford dragon (871k
 *   triangles, 768x768, 64 spp, 34 % of pixels covered, 2 threads, this
 *   2-core AVX-512 Xeon shared with other jobs; rays rtcOccluded16, one
 *   origin per packet; median of 5, build s / trace s / total s / Mrays/s
 *   (best)):
 *     LOW     0.08 / 1.94 / 2.11 / 6.95 (7.58)
 *     MEDIUM  0.26 / 1.61 / 1.87 / 8.41 (9.04)   <- kept
 *     HIGH    0.24 / 1.60 / 1.90 / 8.42 (8.76)
 *   (not robust, MEDIUM: trace 1.41 s, 9.59 Mrays/s). HIGH ties MEDIUM on
 *   trace time and never beat it on total; LOW's 0.18 s shorter build pays
 *   for its 20 % slower trace only below ~7 M rays (512x512 at 64 spp here;
 *   a 1080p reference is 5x that).
 */
#include "ref_internal.h"
#include "util.h"

#include <stdio.h>
#include <string.h>

/* Measured (see the top comment): MEDIUM won on total time. */
#define REF_BVH_QUALITY_DEFAULT RTC_BUILD_QUALITY_MEDIUM

static void on_embree_error(void *user, enum RTCError code, const char *str)
{
    ref_embree *e = user;
    if (e->msg[0] == '\0')
        snprintf(e->msg, sizeof e->msg, "embree error %d: %s", (int)code,
                 str ? str : "");
}

static enum RTCBuildQuality build_quality(int q)
{
    switch (q) {
    case REF_BVH_LOW: return RTC_BUILD_QUALITY_LOW;
    case REF_BVH_MEDIUM: return RTC_BUILD_QUALITY_MEDIUM;
    case REF_BVH_HIGH: return RTC_BUILD_QUALITY_HIGH;
    default: return REF_BVH_QUALITY_DEFAULT;
    }
}

bool ref_embree_open(ref_embree *e, int threads, char *err, size_t n)
{
    memset(e, 0, sizeof *e);
    char config[64] = "";
    if (threads > 0)
        snprintf(config, sizeof config, "threads=%d", threads);
    e->dev = rtcNewDevice(config);
    if (!e->dev) {
        util_set_error(err, n, "ref_render: rtcNewDevice failed (error %d)",
                       (int)rtcGetDeviceError(NULL));
        return false;
    }
    rtcSetDeviceErrorFunction(e->dev, on_embree_error, e);
    return true;
}

/* Copies (not shares) the buffers: Embree reads vertex buffers with 16-byte
 * loads, past the end of the scene's tightly packed float3 array. */
static RTCScene build_scene(RTCDevice dev, const scene_mesh *m,
                            enum RTCBuildQuality q)
{
    RTCScene rs = rtcNewScene(dev);
    if (!rs)
        return NULL;
    rtcSetSceneFlags(rs, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(rs, q);
    if (m->index_count == 0) { /* an empty scene: every pixel is background */
        rtcCommitScene(rs);
        return rs;
    }
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (!g)
        return rs;
    float *v =
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), m->vertex_count);
    uint32_t *ix =
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), m->index_count / 3);
    if (v && ix) {
        memcpy(v, m->positions, (size_t)m->vertex_count * 3 * sizeof(float));
        memcpy(ix, m->indices,
               (size_t)(m->index_count / 3) * 3 * sizeof(uint32_t));
    }
    rtcSetGeometryBuildQuality(g, q);
    rtcCommitGeometry(g);
    rtcAttachGeometry(rs, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(rs);
    return rs;
}

bool ref_embree_build(ref_embree *e, const scene_mesh *m, int bvh_quality)
{
    e->scene = build_scene(e->dev, m, build_quality(bvh_quality));
    if (e->scene && e->msg[0] == '\0')
        return true;
    if (e->msg[0] == '\0')
        util_set_error(e->msg, sizeof e->msg, "out of memory");
    return false;
}

void ref_embree_close(ref_embree *e)
{
    if (e->scene)
        rtcReleaseScene(e->scene);
    if (e->dev)
        rtcReleaseDevice(e->dev);
    memset(e, 0, sizeof *e);
}
