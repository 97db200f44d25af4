/* cao_constants.h - tuned constants shared by the C oracle (curvao_math.c)
 * and the AO shaders (shaders/ao/), read by both as written: common.glsl
 * includes this file (glh.c expands the include; the build's shader check
 * does the same), the C side includes it as a header. As XeGTAO.h is to its
 * C++ and HLSL: nothing here is mirrored by hand.
 *
 * Rules that keep it valid in both languages: #define lines and C comments
 * only, float literals with an `f` suffix (GLSL 4.50 accepts it), no casts,
 * no C-only or GLSL-only syntax.
 */
#ifndef CAO_CONSTANTS_H
#define CAO_CONSTANTS_H

#define CAO_PI_F 3.14159265358979f

/* ---- Curvature estimate (docs/DESIGN.md section 3) ---------------------- */

/* A neighbour whose depth differs from the centre's by more than this share
   of the centre depth lies on another surface (~5 % rejection removed the
   48-850 % errors within 2 px of occluding edges). */
#define CAO_EDGE_REL_DEPTH 0.05f
/* Tikhonov weight of the shape-operator fit, relative to trace(A^T A): small
   enough to bias a well-posed fit by < 0.05 %, large enough that one missing
   axis or grazing-angle skew never divides by a vanishing determinant. */
#define CAO_FIT_REG 1e-4f
/* Keeps the fit's lambda > 0 even if the trace were 0 (it is >= 2 when any
   axis is used, since the rows are unit directions). */
#define CAO_FIT_REG_FLOOR 1e-20f
/* Tangent-plane differences outside [MIN, MAX] world units are not used: they
   are degenerate (coincident points) or overflow float when squared. Within
   the range every intermediate of both estimators stays finite. */
#define CAO_TANGENT_MIN 1e-18f
#define CAO_TANGENT_MAX 1e18f
/* tap_step = CAO_TAP_STEP_AUTO: taps this share of R projected at the
   pixel's depth apart, at most CAO_AUTO_TAP_MAX px. Measured with curv-ball
   at 640x360 (R = 32-61 px): RMSE against the reference fell from 1-px taps
   to taps at R/8..R/4 on every built-in scene (dragon 0.169 -> 0.116,
   spheres 0.192 -> 0.175) and rose again past R/2 on some; R/4 is the
   middle of the good range. */
#define CAO_AUTO_TAP_FRACTION 0.25f
#define CAO_AUTO_TAP_MAX 32

/* ---- Occlusion models (docs/DESIGN.md section 2) ------------------------ */

/* Below this anisotropy d = s*(k1-k2)/2 every slice has the same x = m; the
   isotropic answer f(m) is then off by at most 2*d (f is 2-Lipschitz). */
#define CAO_SLICE_ISOTROPIC_EPS 1e-6f
/* |s*kappa| is clamped to this before the slice average: occlusion saturates
   long before, and m^2, d^2 and their sums stay below FLT_MAX. */
#define CAO_SLICE_LIMIT 1e18f

/* The two-curvature table (curvao_math.h, cao_quadric_table): texture
   coordinate s = 0.5 + atan((kR - CENTRE) / WIDTH) / pi per axis, which
   covers the real line and crowds texels about kR = 2, where the family's
   apex reaches R and the occlusion turns sharply; N x N texels. */
#define CAO_QUADRIC_TABLE_CENTRE 2.0f
#define CAO_QUADRIC_TABLE_WIDTH 0.75f
#define CAO_QUADRIC_TABLE_N 256

/* ---- Crease and contact term (curv, shaders/ao/crease.glsl) ----------- */

/* A tap whose normal is within acos(CAO_CREASE_COS) of the pixel's lies on
   the pixel's own (gently curved) surface, left to the curvature term;
   beyond it, on another plane. cos 20 degrees. */
#define CAO_CREASE_COS 0.9397f
/* sin 20 degrees: curv's fit takes a tap for another surface when it lies
   off the pixel's tangent plane by more than the crease angle seen from the
   pixel (shaders/ao/curv.frag). A relative depth jump (CAO_EDGE_REL_DEPTH)
   rejected curved walls seen obliquely at R / 4: inside a sphere (R = 0.8
   rho, 160 x 128) the interior read 0.87 where the exact answer is 0.84;
   with this test 0.8401 (0.8395 with today's default, tests/test_curv.c),
   and RMSE on the nine bench scenes moved by at most 0.0002. */
#define CAO_CREASE_SIN 0.3420f
/* How far a near tap's normal may turn before the surface counts as
   bending smoothly there, so that its far tap's turn is no crease
   (cao_crease_straightness, shaders/ao/crease.glsl): a crease up to
   acos(CAO_CREASE_STRAIGHT_COS) (2 degrees), a bend from
   acos(CAO_CREASE_BENT_COS) (8 degrees), linear in the cosine between.
   A hard switch at 5 degrees flickered on smooth low-poly models. Swept on
   the path suite's motion frames (Suzanne, flicker in excess of the
   reference's): the switch 0.0127 (contact cut at R), 0.0084 with 2-8
   degrees; then with the contact falloff below, 3-7 degrees 0.0087, 2-8
   0.0081, 1-10 0.0101. RMSE on the nine bench scenes moved by at most
   0.0005 between them. */
#define CAO_CREASE_STRAIGHT_COS 0.99939f
#define CAO_CREASE_BENT_COS 0.99027f
/* The crease tap's distance along the pixel's tangent plane, as a share of
   R: a crease nearer than this is found exactly (a tap on its far face gives
   the edge's distance), and one beyond cannot occlude rays of length R.
   Swept over the seven built-in and real scenes (mean RMSE of curv): 0.55 R
   0.103, 0.7 R 0.096, 0.85 R 0.093, 1.0 R 0.092, 1.2 R 0.093. */
#define CAO_CREASE_FAR 1.0f
#define CAO_CREASE_MAX_PX 128
/* Taps farther than this many R from the pixel cannot reveal an occluder
   within reach. */
#define CAO_CREASE_REACH_R 2.0f
/* A contact tap's horizon counts fully within R and fades linearly to 0
   at this many R (shaders/ao/crease.glsl, cao_contact_from_tap). Swept
   over the nine bench scenes at 640 x 360 (mean RMSE of curv; edge-band
   RMSE on the spheres, where halos show first): a cut at 1 R 0.0877,
   1.5 R 0.0857, 2 R 0.0848, 3 R 0.0841 / 0.170, 5 R 0.0836 / 0.168, no
   falloff 0.0847 / 0.225 (halos around the spheres). 3 R, not 5: the
   last 0.0005 is not worth letting objects five radii in front darken
   what is behind them. (Swept before raised parallel faces and taps out of
   the crease's reach were read as contacts too; with both, 0.0831.) */
#define CAO_CONTACT_FALLOFF_R 3.0f
/* Two more horizon taps per direction, between the pixel and the crease's
   far tap, from depth alone (shaders/ao/crease.glsl, cao_crease_tap), at
   these fractions of the far tap's pixel distance (R along the tangent
   plane; the close one at least 1 px). The maximum of too few samples
   reads a horizon too low: a 1-2 px dark ring where Suzanne's eyes meet
   their sockets lies between the pixel and its R / 4 tap. Swept on the
   nine bench scenes at 640 x 360 with the close tap at 0.08 (RMSE of
   curv, Suzanne / engine / room): without both 0.0903 / 0.1214 / 0.1169;
   mid 0.5 alone 0.0894 / 0.1195 / 0.1130; with close: mid 0.4 0.0861 /
   0.1186 / 0.1134, 0.5 0.0860 / 0.1180 / 0.1126, 0.65 0.0860 / 0.1180 /
   0.1129 (lower than 0.5 on six of nine); close at 0.04, 0.08, 0.15 (mid
   0.5): Suzanne 0.0862, 0.0860, 0.0869, the rest within 0.0003. */
#define CAO_CONTACT_CLOSE_FAR 0.08f
#define CAO_CONTACT_MID_FAR 0.65f
/* curv's slice horizon (horizon=slice, shaders/ao/curv_horizon.glsl), four
   slices (the default): four taps on each side of each slice, at these times R
   projected at the nearest depth a point within R can have (as gtao.frag's
   radius), in steps of the slice, at least 1 (not rounded: a tap between
   two pixels mixes them, docs/DESIGN.md 10.8). Swept before that with four
   slices at full size (640 x 360, RMSE on the nine bench scenes; mean |e| of
   the wedge test in its band, 90 / 45 degrees): 0.08, 0.25, 0.65, 1 (the taps
   with two slices): mean 0.0412, wedge 0.026 / 0.049; 0.1, 0.3, 0.6, 1: wedge
   0.034 / 0.026; 0.08, 0.2, 0.45, 0.8: 0.006 / 0.028; 0.08, 0.2, 0.4, 0.7:
   0.026 / 0.028; 0.1, 0.22, 0.45, 0.9: 0.022 / 0.051; 0.12, 0.28, 0.55, 0.8:
   0.005 / 0.013, mean 0.0401; these: 0.005 / 0.015, mean 0.0398 (lower than the
   first on six of nine scenes, higher on Suzanne, objects and the truck by at
   most 0.0023). A last tap at R reaches past R where the surface turns toward
   the camera, and the falloff then lowers its horizon: the wedge read too light
   near its edge. */
#define CAO_SLICE_TAP_CLOSE 0.1f
#define CAO_SLICE_TAP_NEAR 0.25f
#define CAO_SLICE_TAP_MID 0.5f
#define CAO_SLICE_TAP_FAR 0.8f
/* The same with the two axes alone (slices=2), as swept for them (10.6:
   0.08, 0.25, 0.65, 1). With the taps above the two slices read the wedge
   too dark (mean |e| 0.026 at 90 degrees, signed -0.022): the two-point
   quadrature's darkening, which the farther taps' lighter reading had
   balanced. */
#define CAO_SLICE2_TAP_CLOSE CAO_CONTACT_CLOSE_FAR
#define CAO_SLICE2_TAP_NEAR 0.25f
#define CAO_SLICE2_TAP_MID CAO_CONTACT_MID_FAR
#define CAO_SLICE2_TAP_FAR 1.0f
/* The nearest a slice tap comes at half size, in pixels of the working
   image (one at full size, curv_horizon.glsl). A tap one pixel away reads
   the next texel of the downsampled depth: a full-size sample carried to
   that texel's centre along its normal's plane (docs/DESIGN.md 10.8),
   whose small error changes as the camera moves and is of the order of
   the rise one pixel shows (the reading the measurements below point to).
   At the motion frames' radii (a few pixels, where the first two taps
   were both clamped to one pixel) that was about half the flicker excess
   on the duck and objects (docs/DESIGN.md 13.10).
   Flicker excess along the paths at 1 / 1.5 / 2 px: the duck +0.0066 /
   +0.0035 / +0.0036, objects +0.0056 / +0.0023 / +0.0022, the dragon
   +0.0018 / +0.0004 / +0.0003, the other six within 0.0004 or lower; still
   RMSE at 1280 x 720 within 0.0006 at 1.5, 0.0004 at 2. Half a pixel (the
   pixel itself mixed in): the duck +0.040. On a sphere on a floor, with 24
   segments or 256 alike (so not the facets), and at full size not at all
   (tests/test_curv_motion.c: two pixels there read 9 % more flicker). */
#define CAO_SLICE_TAP_MIN_PX_HALF 2.0f
/* A slice tap's horizon counts fully within R and falls to the open
   horizon at this many R. Swept on the nine bench scenes at 640 x 360
   (curv at full size, RMSE): a cut at R: higher on seven of nine (spheres
   0.0974, room 0.1247, duck 0.0712); 2 R: spheres 0.0645, room 0.1069,
   duck 0.0534, objects 0.0541, truck 0.0411; 3 R: 0.0639, 0.1028, 0.0384,
   0.0607, 0.0472; 4 R: 0.0684, 0.1010, 0.0319, 0.0703, 0.0516. 2 R: the
   lowest on five of nine and the only one below GTAO 2 x 3 on all nine
   (objects and truck, where a far object's halo shows first). */
#define CAO_HORIZON_FALLOFF_R 2.0f
/* curv_horizon.glsl: how much of its horizon a thin detached occluder (a
   tap with a gap on the side before it and after it) keeps, between the
   open horizon (0) and its own (1). Measured at 1280 x 720 on the nine
   bench scenes (docs/DESIGN.md 13.9): 0.5 takes objects' edge band 0.1141 ->
   0.1051 (HBAO's 0.1098) and leaves every other scene's RMSE within 0.0002
   and its contact capture within 0.002; 0 (such a tap ignored) 0.1031, but
   the dragon's edge band 0.0697 -> 0.0787 and its RMSE 0.0304 -> 0.0314,
   where parts of its coils seen past a gap are thick. */
#define CAO_THIN_OCCLUDER_SHARE 0.5f
/* curv_horizon.glsl (cao_on_own_plane): how far above the open horizon, in
   cosine, a tap within reach may lie and still count as on the pixel's own
   tangent plane, for a tap floating in front of the surface (the plane on
   both sides of it: a thin thing, whose horizon keeps
   CAO_THIN_OCCLUDER_SHARE). At 1280 x 720 on the ten bench scenes
   (docs/DESIGN.md 13.14): 0.05 takes objects' RMSE 0.0449 -> 0.0420 and the
   truck's 0.0436 -> 0.0433, the room's contact capture 0.704 -> 0.702 and
   the engine's RMSE 0.0547 -> 0.0549; 0.1: the room 0.699 (under the
   real-models issue's 0.7). */
#define CAO_FLOATING_PLANE_COS 0.05f
/* curv_horizon.glsl, overhang=on (docs/DESIGN.md 13.11): a tap seen edge-on
   whose surface faces the pixel's is a silhouette with an underside over the
   pixel (a rock's or a duck's overhang above the floor), taken to go on
   behind what the camera sees, along the tap's view ray, for this many R;
   the point of that segment nearest the pixel is a horizon candidate like
   a tap (with the falloff). Measured at 1280 x 720 (curv, the nine bench
   scenes and five models in no scene file): 0.5 R took the rock's (at R
   0.06) contact capture 0.72 -> 0.45 and its RMSE 0.0231 -> 0.0332. */
#define CAO_OVERHANG_LENGTH_R 1.0f
/* ... weighted by how far the tap's normal faces the pixel's, -dot(n_t, n),
   from nothing at LO to fully at HI (a wall beside the pixel, dot 0, has no
   underside over it: counted, the spheres' sides darkened), and by how
   edge-on the camera sees the tap, |dot(n_t, view ray)|, fully below LO,
   nothing above HI (a face turned to the camera is no silhouette: counted,
   a teapot's lid rim read its lid as solid beneath; objects' edge band
   0.1146 against 0.1094). */
#define CAO_OVERHANG_FACING_LO 0.3f
#define CAO_OVERHANG_FACING_HI 0.7f
#define CAO_OVERHANG_EDGE_ON_LO 0.2f
#define CAO_OVERHANG_EDGE_ON_HI 0.5f
/* horizon.glsl: a slice's horizon cosine within this much of its
   hemisphere's boundary is read at the boundary. The expanded form of eq.
   (10) there carries acos's rounding linearly (about 1e-4 rad with llvmpipe:
   5e-5 of AO on an open floor), where the direct form was stationary; an
   open plane's taps lie on the boundary to the positions' rounding, well
   within this, and what the snap leaves out is of the order of its square. */
#define CAO_HORIZON_OPEN_SNAP 1e-4f
/* A tap this far (in R) below the pixel's tangent plane cannot occlude it:
   background seen past a silhouette, the source of halos. */
#define CAO_CREASE_BELOW_R 0.05f
/* Tolerance (in R) of "the edge lies between the pixel and the tap": taps
   and normals are quantised, an edge at the pixel itself is s = 0. */
#define CAO_CREASE_SLACK_R 0.05f
/* Two taps reveal the same plane when their normals are within acos(0.98)
   (11 degrees) and their offsets within 0.1 R. */
#define CAO_CREASE_SAME_PLANE_COS 0.98f
#define CAO_CREASE_SAME_PLANE_R 0.1f

/* The crease and contact term runs only on tiles where the G-buffer shows a
   jump within reach (docs/DESIGN.md 10.1): tiles of CAO_CREASE_TILE_PX
   pixels, classified from samples CAO_CREASE_MASK_STEP px apart; a jump is
   a normal turning by more than acos(CAO_CREASE_MASK_COS) between two
   samples, or a sample off the other's tangent plane by more than
   asin(CAO_CREASE_MASK_SIN) seen from it (10 degrees both). A tile looks
   CAO_CREASE_MASK_TILES tiles along its row and column at most:
   CAO_CREASE_MAX_PX / CAO_CREASE_TILE_PX + 2. */
#define CAO_CREASE_TILE_PX 16
#define CAO_CREASE_MASK_STEP 4
#define CAO_CREASE_MASK_COS 0.9848f
#define CAO_CREASE_MASK_SIN 0.1736f
#define CAO_CREASE_MASK_TILES 10

/* ---- Screen-space baselines -------------------------------------------- */

/* Side of the noise tile (rotations, jitters): 4x4, the period the 4 px
   blur averages (shaders/ao/ssao_common.glsl). */
#define CAO_NOISE_SIZE 4
/* noise=frame: frame f offsets every pixel's rotation and jitter by the
   (f mod PERIOD)-th point of a low-discrepancy sequence (src/lib/
   cao_frame_noise.c), so a TAA history of up to PERIOD frames sees that many
   well-spread patterns; 64 as XeGTAO (its NoiseIndex = frame % 64). */
#define CAO_NOISE_FRAME_PERIOD 64

/* gtao:denoise=N: XeGTAO's edge-aware 3x3 filter (shaders/ao/denoise.frag).
   Its DenoiseBlurBeta (the centre's weight in the last pass; earlier passes
   use a fifth of it, blurring harder) and its diagonal weight, both
   XeGTAO's defaults; the edge test's relative depth tolerance (an edge
   weight is 1.25 - |slope-corrected depth step| / (0.011 d), clamped) and
   the leak that lets a pixel with 3-4 edges borrow a little from its
   neighbours (threshold 2.5 edges, strength 0.5), XeGTAO's constants. */
#define CAO_DENOISE_BETA 1.2f
#define CAO_DENOISE_DIAGONAL 0.425f
#define CAO_DENOISE_EDGE_REL_DEPTH 0.011f
#define CAO_DENOISE_LEAK_THRESHOLD 2.5f
#define CAO_DENOISE_LEAK_STRENGTH 0.5f

/* The depth MIP chain hbao and gtao read far samples from (shaders/ao/
   depth_mip.frag, src/lib/cao_depth_mip.c; docs/DESIGN.md 15): levels 1 to
   CAO_DEPTH_MIP_LEVELS of the working depth (level k: 2^k px texels), and a
   sample d px from the pixel reads level floor(log2 d) - LOG2_OFFSET
   (clamped to 0..LEVELS), i.e. texels 1/8 to 1/16 of its distance wide:
   McGuire et al.'s SAO (HPG 2012), whose log_max_offset is 3. Five levels
   reach 500 px radii at level 5 (texels 32 px wide). */
#define CAO_DEPTH_MIP_LEVELS 5
#define CAO_DEPTH_MIP_LOG2_OFFSET 3

/* The half-size downsample (shaders/ao/downsample_depth.frag, docs/DESIGN.md
   13.2). */
/* Depths within this relative difference of the nearest so far are a tie,
   which the earlier sample of the block wins. Where two surfaces meet in a
   block at near-equal depth (a face resting 2 cm above the floor), the
   plain minimum turned on the last bits of depth: one float rounding of
   the linear depth flipped half-size pixels from one surface to the other,
   230 px of the perspective scene's curv beyond the convention bar with
   normals from depth, 8 px with the tie (tests/test_depth_kinds.c, its
   "rounding alone" line at half size). 1e-4 is far above float and 24-bit depth
   rounding (about 1e-6 relative at the depths the tests use) and far below the
   5 % of a silhouette (docs/DESIGN.md 3). */
#define CAO_DOWNSAMPLE_TIE 1e-4f
/* The half-size normal is the mean of the block's normals whose depth is
   within this (relative) of the nearest one: the samples on the nearest
   surface, not the one behind a silhouette (5 %, docs/DESIGN.md 3). On
   the motion frames, curv's flicker excess with the nearest sample's
   normal against this mean: dragon 0.0052 / 0.0022, objects 0.0066 /
   0.0062, engine 0.0059 / -0.0117 (docs/DESIGN.md 13.2); a 5 % window
   read the objects scene's edges worse (edge RMSE 0.119 against 0.117). */
#define CAO_DOWNSAMPLE_NORMAL_REL 0.01f

/* The upsample runs on tiles of CAO_UPSAMPLE_TILE_PX full-size pixels
   (docs/DESIGN.md 13.5): bilinear where the half-size depth the tile's
   pixels read is one smooth surface, the joint bilateral upsample
   elsewhere. One surface: no background, and every second difference of
   1/w (the clip w; z for an orthographic projection: either is affine in
   screen position along any plane) along the rows and columns within
   CAO_UPSAMPLE_PLANAR_TOL of the middle sample's value. A step of that
   relative size would move the bilateral weight of a sample across it by
   1 - exp2(-(0.003 / 0.01)^2) = 6 % (upsample_ao.frag). 0.001 gave the
   same RMSE, edge RMSE and flicker to four digits on the nine scenes and
   sent more tiles to the bilateral pass: 19-35 % of the tiles with
   geometry against 15-29 %, the faceted rock of docs/DESIGN.md 13.5 64 %
   against 37 %. 16 px tiles: 8 px cost more (the runs and the quads'
   set-up), 32 px too (the classify's longer loops). */
#define CAO_UPSAMPLE_TILE_PX 16
#define CAO_UPSAMPLE_PLANAR_TOL 0.003f

#endif
