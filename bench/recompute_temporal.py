#!/usr/bin/python3
"""recompute_temporal.py - recomputes the path suite's figures from its files
alone, independently of the C code (numpy, float64), and compares them with
results.csv: frame time median/p95/p99/1 % low from path_frames.csv, motion
flicker of every method and of the reference (raw and less its own noise)
from OUT/path/<scene>/, and still-camera noise from the still frames.

The definitions are README's ("Camera paths and temporal stability"):
  - a current pixel with depth > 0 is unprojected with its camera (the
    projection's x, y, w rows solved at view z = -depth), moved to world
    space, projected into the previous camera; the previous frame is sampled
    bilinearly at that position (pixel centres at integers, top row first);
    the pixel counts only when all four taps lie inside the image, hold
    geometry and have a depth within 5 % of the point's depth in the
    previous camera;
  - flicker = sqrt(mean over counted pixels and pairs of (cur - prev)^2);
    the reference's own noise is the mean of stderr_cur^2 + sum(w^2
    stderr_prev^2), subtracted from the mean square before the root;
  - still-camera noise = per-pixel population standard deviation over the
    16 still frames, mean and p95 (type-7 quantile) over geometry pixels.

usage: recompute_temporal.py RESULTS_DIR   (exit 1 when a figure disagrees)
"""
import csv
import json
import os
import sys

import numpy as np
import OpenImageIO as oiio

DEPTH_TOL = 0.05
REL_TOL = 0.01  # float32 (C) against float64 (here): pixels at the thresholds
ABS_TOL = 2e-4


def read(path):
    img = oiio.ImageInput.open(path)
    if img is None:
        sys.exit(f"{path}: cannot read: {oiio.geterror()}")
    px = img.read_image("float")
    img.close()
    return np.asarray(px, dtype=np.float64)[:, :, 0]


def mat(values):
    return np.array(values, dtype=np.float64).reshape(4, 4).T  # column-major


def reproject(prev, prev_var, prev_depth, cam_prev, cur_depth, cam_cur):
    h, w = cur_depth.shape
    ys, xs = np.mgrid[0:h, 0:w]
    nx = (2 * xs + 1) / w - 1
    ny = 1 - (2 * ys + 1) / h
    p = cam_cur["proj"]
    z = -cur_depth
    wc = p[3, 2] * z + p[3, 3]
    vx = (nx * wc - p[0, 2] * z - p[0, 3]) / p[0, 0]
    vy = (ny * wc - p[1, 2] * z - p[1, 3]) / p[1, 1]
    view = np.stack([vx, vy, z, np.ones_like(z)], axis=-1)
    world = view @ np.linalg.inv(cam_cur["view"]).T
    pv = world @ cam_prev["view"].T
    clip = pv @ cam_prev["proj"].T
    with np.errstate(divide="ignore", invalid="ignore"):
        px = (clip[..., 0] / clip[..., 3] + 1) * 0.5 * w - 0.5
        py = (1 - clip[..., 1] / clip[..., 3]) * 0.5 * h - 0.5
    expected = -pv[..., 2]
    ok = (cur_depth > 0) & (clip[..., 3] > 0) & (expected > 0)
    ok &= np.isfinite(px) & np.isfinite(py)
    fx, fy = np.floor(np.where(ok, px, 0)), np.floor(np.where(ok, py, 0))
    ok &= (fx >= 0) & (fy >= 0) & (fx + 1 <= w - 1) & (fy + 1 <= h - 1)
    x0 = np.clip(fx, 0, w - 2).astype(int)
    y0 = np.clip(fy, 0, h - 2).astype(int)
    tx, ty = px - fx, py - fy
    taps = [(y0, x0, (1 - tx) * (1 - ty)), (y0, x0 + 1, tx * (1 - ty)),
            (y0 + 1, x0, (1 - tx) * ty), (y0 + 1, x0 + 1, tx * ty)]
    val = np.zeros_like(cur_depth)
    var = np.zeros_like(cur_depth)
    for ty_, tx_, wt in taps:
        d = prev_depth[ty_, tx_]
        ok &= (d > 0) & (np.abs(d - expected) <= DEPTH_TOL * expected)
        val += wt * prev[ty_, tx_]
        if prev_var is not None:
            var += wt * wt * prev_var[ty_, tx_]
    return val, var, ok


def flicker(frames, variances, depths, cams):
    sq = noise = count = 0.0
    for k in range(1, len(frames)):
        re, re_var, ok = reproject(frames[k - 1], variances[k - 1] if variances else None,
                                   depths[k - 1], cams[k - 1], depths[k], cams[k])
        d = frames[k] - re
        sq += float(np.sum(d[ok] ** 2))
        if variances:
            noise += float(np.sum((variances[k] + re_var)[ok]))
        count += float(np.sum(ok))
    if count == 0:
        return -1.0, -1.0
    raw = np.sqrt(sq / count)
    corrected = np.sqrt(max(0.0, (sq - noise) / count))
    return raw, corrected


def stem(setting):
    return "".join(c if c.isalnum() or c in "._-" else "_" for c in setting)


def quantile(v, p):
    return float(np.quantile(np.asarray(v), p))  # numpy's default is type 7


def close(a, b):
    return abs(a - b) <= ABS_TOL + REL_TOL * abs(b)


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip().splitlines()[-1])
    out = sys.argv[1]
    if not os.path.isfile(os.path.join(out, "results.csv")):
        sys.exit(f"recompute_temporal.py: {out}: no results.csv here "
                 "(expected the directory a `curvao bench --path` run wrote)")
    with open(os.path.join(out, "results.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["kind"] == "path"]
    traces = {}
    with open(os.path.join(out, "path_frames.csv"), newline="") as f:
        for r in csv.DictReader(f):
            traces.setdefault((r["scene"], r["setting"]), []).append(float(r["frame_ms"]))
    checks, bad = 0, []

    def check(what, mine, theirs):
        nonlocal checks
        checks += 1
        if theirs == "" or not close(mine, float(theirs)):
            bad.append(f"{what}: recomputed {mine:.6g}, results.csv {theirs or 'empty'}")

    for r in rows:
        scene, setting = r["scene"], r["setting"]
        base = os.path.join(out, "path", scene)
        with open(os.path.join(base, "cameras.json")) as f:
            meta = json.load(f)
        cams = [{"view": mat(c["view"]), "proj": mat(c["proj"])} for c in meta["frames"]]
        n = len(cams)
        if r["method"] == "raytrace":
            ref = os.path.join(base, "reference")
            frames = [read(os.path.join(ref, f"ao_{k:02d}.exr")) for k in range(n)]
            var = [read(os.path.join(ref, f"stderr_{k:02d}.exr")) ** 2 for k in range(n)]
            depths = [read(os.path.join(ref, f"depth_{k:02d}.exr")) for k in range(n)]
            raw, corrected = flicker(frames, var, depths, cams)
            check(f"{scene} reference flicker", raw, r["flicker_rms"])
            check(f"{scene} reference flicker less noise", corrected, r["flicker_ref_rms"])
            print(f"{scene:10s} {'reference':26s} flicker {raw:.4f} (less noise {corrected:.4f})")
            continue
        d = os.path.join(base, stem(setting))
        frames = [read(os.path.join(d, f"ao_{k:02d}.exr")) for k in range(n)]
        depths = [read(os.path.join(base, f"depth_{k:02d}.exr")) for k in range(n)]
        raw, _ = flicker(frames, None, depths, cams)
        check(f"{scene} {setting} flicker", raw, r["flicker_rms"])
        still = [read(os.path.join(d, f"still_{k:02d}.exr")) for k in range(16)]
        stack = np.stack(still)
        mask = read(os.path.join(base, "still_depth.exr")) > 0
        sd = (stack - stack[0]).std(axis=0)[mask]
        check(f"{scene} {setting} still noise mean", float(sd.mean()), r["still_noise_mean"])
        check(f"{scene} {setting} still noise p95", quantile(sd, 0.95), r["still_noise_p95"])
        ms = np.sort(np.array(traces[(scene, setting)]))
        k = max(1, len(ms) // 100)
        low = 1000.0 * k / float(np.sum(ms[-k:]))
        check(f"{scene} {setting} frame median", quantile(ms, 0.5), r["frame_ms_median"])
        check(f"{scene} {setting} frame p99", quantile(ms, 0.99), r["frame_ms_p99"])
        check(f"{scene} {setting} 1% low fps", low, r["fps_1pct_low"])
        print(f"{scene:10s} {setting:26s} flicker {raw:.4f}  still noise {sd.mean():.5f}  "
              f"frame {quantile(ms, 0.5):.2f} ms (p99 {quantile(ms, 0.99):.2f}, 1% low {low:.1f} fps)")
    if not rows:
        sys.exit(f"{out}: no path rows in results.csv")
    for b in bad:
        print("MISMATCH", b)
    print(f"{checks - len(bad)} passed, {len(bad)} failed")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
