/* viewer_path.c - playback of the scene's "camera_path" (scene.h:
 * scene_has_path, scene_path_duration, scene_camera_at; README's scene
 * files): play / pause (the panel's button, the P key), a time slider, and
 * playback at real time (wall-clock seconds, looping at the end). The
 * camera at t is the one `curvao render --time t` draws. A drag or the
 * wheel pauses it and the orbit controls go on from that camera. */
#include "viewer_internal.h"

#include "util.h"

#include <math.h>

/* The path's camera at ui.path.t: the path is about the scene file's still
 * camera, not the one the user may have orbited to. */
static void apply_time(viewer *vw)
{
    scene still = vw->s; /* shallow: scene_camera_at reads the camera */
    still.camera = vw->still_camera;
    scene_camera_at(&still, (double)vw->ui.path.t, &vw->s.camera);
    viewer_camera_to_orbit(vw);
    vw->gbuf_dirty = true;
}

void viewer_path_init(viewer *vw)
{
    ui_path *p = &vw->ui.path;
    vw->still_camera = vw->s.camera;
    p->has = scene_has_path(&vw->s);
    p->duration = (float)scene_path_duration(&vw->s);
    p->playing = p->has && vw->o.play;
    p->t = 0;
    if (p->has && !isnan(vw->o.time))
        p->t = (float)fmin(fmax(vw->o.time, 0.0), (double)p->duration);
    if (p->has && (p->playing || !isnan(vw->o.time)))
        apply_time(vw);
    vw->path_clock = util_now_s();
}

void viewer_path_step(viewer *vw, unsigned changed)
{
    ui_path *p = &vw->ui.path;
    double now = util_now_s(), dt = now - vw->path_clock;
    vw->path_clock = now;
    if (!p->has)
        return;
    if (vw->want_play_toggle) {
        p->playing = !p->playing;
        vw->want_play_toggle = false;
    }
    if (p->playing) {
        double t = (double)p->t + dt, d = (double)p->duration;
        p->t = (float)(d > 0 ? fmod(t, d) : 0.0);
    }
    if (p->playing || (changed & UI_CHANGED_PATH))
        apply_time(vw);
}

void viewer_path_pause(viewer *vw)
{
    vw->ui.path.playing = false;
}
