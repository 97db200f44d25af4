/* cao_crease_mask.c - curv's crease and contact term runs only on the tiles
 * where the G-buffer shows a jump within reach (docs/DESIGN.md 10.1). Three
 * passes at tile resolution, then curv.frag twice, on complementary tiles:
 *   classify (crease_classify.frag, one fragment per tile): a jump in the
 *     tile (a crease or another surface) and the reach of its pixels' taps;
 *   dilate (crease_dilate.frag, per tile): the tiles within that reach of a
 *     jump, along their row and column;
 *   runs (crease_runs.frag, per tile): the mask as runs along each row, so
 *     that the two passes below draw one quad per run (tiles.vert);
 *   curv (tiles.vert, the unmarked tiles): the curvature term alone;
 *   crease (tiles.vert, the marked tiles): curv.frag with the crease and
 *     contact term too (CAO_CREASE_TERM), on the taps the fit has read.
 * Each tile is shaded once, by one of the two; a collapsed tile costs no
 * shading. The tile targets are at the working size's tile resolution, so
 * half resolution (cao_halfres.c) runs the mask on the half-size
 * G-buffer. */
#include "cao_internal.h"

#include <stdlib.h>

/* A grid's targets at its size: the classes in classes_format (one or two
   texels per tile along the row), the runs (R16F), and a mask of its own
   (R8) or, where the classes are the mask, none. */
bool cao__grid_make(cao_context *ctx, cao__grid grid, GLenum classes_format,
                    bool own_mask, int classes_per_tile)
{
    cao__tile_grid *g = &ctx->grids[grid];
    g->classes_w = g->w * classes_per_tile;
    g->classes_tex =
        cao__owned_texture(ctx, classes_format, g->classes_w, g->h);
    g->mask_tex =
        own_mask ? cao__owned_texture(ctx, GL_R8, g->w, g->h) : g->classes_tex;
    g->runs_tex = cao__owned_texture(ctx, GL_R16F, g->w, g->h);
    return g->classes_tex && g->mask_tex && g->runs_tex;
}

void cao__grid_delete(cao_context *ctx, cao__grid grid)
{
    cao__tile_grid *g = &ctx->grids[grid];
    GLuint tex[3] = {g->classes_tex,
                     g->mask_tex != g->classes_tex ? g->mask_tex : 0,
                     g->runs_tex};
    glDeleteTextures(3, tex);
    g->classes_tex = g->mask_tex = g->runs_tex = 0;
}

/* The crease grid: CAO_CREASE_TILE_PX pixels of the working size. */
static bool make_crease_grid(cao_context *ctx)
{
    cao__tile_grid *g = &ctx->grids[CAO__GRID_CREASE];
    g->tile_px = CAO_CREASE_TILE_PX;
    g->full_size =
        ctx->work_w == ctx->desc.width && ctx->work_h == ctx->desc.height;
    g->w = (ctx->work_w + CAO_CREASE_TILE_PX - 1) / CAO_CREASE_TILE_PX;
    g->h = (ctx->work_h + CAO_CREASE_TILE_PX - 1) / CAO_CREASE_TILE_PX;
    return cao__grid_make(ctx, CAO__GRID_CREASE, GL_RG16F, true, 1);
}

bool cao__add_grid_pass(cao_context *ctx, const char *name, cao_pass_kind kind,
                        GLuint program, cao__source unit2, cao__source unit3,
                        cao__target target, cao__grid grid, cao__tiles tiles)
{
    if (!program ||
        !cao__add_pass(ctx, name, kind, program, unit2, unit3, target))
        return false;
    cao__pass *pass = &ctx->passes[ctx->pass_count - 1];
    pass->grid = grid;
    pass->tiles = tiles;
    pass->keeps_target = tiles == CAO__TILES_MARKED;
    return true;
}

static bool add_mask_pass(cao_context *ctx, const char *name, GLuint program,
                          cao__source unit2, cao__source unit3,
                          cao__target target)
{
    return cao__add_grid_pass(ctx, name, CAO_PASS_AO, program, unit2, unit3,
                              target, CAO__GRID_CREASE, CAO__TILES_NONE);
}

/* A program drawn per tile of a grid (tiles.vert): on the tiles its mask
   marks, or on the others. */
GLuint cao__tiled_program(cao_context *ctx, const char *frag_file,
                          const char *defines, cao__grid grid, cao__tiles tiles)
{
    GLuint p = cao__program_vs(ctx, "tiles.vert", frag_file, defines);
    if (p) {
        cao__uniform1i(p, "u_tiles_wanted", tiles == CAO__TILES_MARKED);
        cao__uniform1i(p, "u_tile_px", ctx->grids[grid].tile_px);
    }
    return p;
}

/* The grid's mask as runs along each row (crease_runs.frag). */
bool cao__add_runs_pass(cao_context *ctx, cao__grid grid, const char *defines,
                        cao__source classes, cao__source mask)
{
    cao__tile_grid *g = &ctx->grids[grid];
    GLuint runs = cao__program(ctx, "crease_runs.frag", defines);
    g->runs_program = runs;
    g->runs_skip_location =
        runs ? glGetUniformLocation(runs, "u_skip_empty") : -1;
    return cao__add_grid_pass(
        ctx, grid == CAO__GRID_CREASE ? "crease-runs" : "upsample-runs",
        CAO_PASS_AO, runs, classes, mask, CAO__DST_TILE_RUNS, grid,
        CAO__TILES_NONE);
}

cao_result cao__crease_mask_setup(cao_context *ctx, const char *defines)
{
    const cao_desc *d = &ctx->desc;
    if (!make_crease_grid(ctx))
        return cao__fail(ctx, CAO_ERROR_GL,
                         "crease mask: could not allocate the %dx%d tile "
                         "targets",
                         ctx->grids[CAO__GRID_CREASE].w,
                         ctx->grids[CAO__GRID_CREASE].h);
    GLuint classify = cao__program(ctx, "crease_classify.frag", defines);
    if (classify)
        cao__uniform1f(classify, "u_radius", d->radius);
    if (add_mask_pass(ctx, "crease-classify", classify, CAO__SRC_NONE,
                      CAO__SRC_NONE, CAO__DST_TILE_CLASSES) &&
        add_mask_pass(ctx, "crease-dilate",
                      cao__program(ctx, "crease_dilate.frag", defines),
                      CAO__SRC_TILE_CLASSES, CAO__SRC_NONE, CAO__DST_TILE_MASK))
        cao__add_runs_pass(ctx, CAO__GRID_CREASE, defines,
                           CAO__SRC_TILE_CLASSES, CAO__SRC_TILE_MASK);
    return ctx->status;
}

/* Per frame: whether the grid's tiled passes are depth-tested against a
   depth buffer (the caller's, or at half size the library's). Then the
   tiles whose samples saw no geometry are left out: the passes' clear has
   written 1 there, and a feature thinner than the sample spacing keeps it.
   Without one nothing else writes those pixels, so they are drawn. */
void cao__grid_runs_frame(const cao_context *ctx, cao__grid grid,
                          bool depth_tested)
{
    const cao__tile_grid *g = &ctx->grids[grid];
    if (g->runs_skip_location >= 0)
        glProgramUniform1i(g->runs_program, g->runs_skip_location,
                           depth_tested ? 1 : 0);
}

void cao__crease_resize(cao_context *ctx)
{
    if (ctx->grids[CAO__GRID_CREASE].w)
        make_crease_grid(ctx);
}

cao_result cao_tile_share(cao_context *ctx, double *share)
{
    if (!ctx || !share)
        return CAO_ERROR_INVALID_ARGUMENT;
    *share = -1.0;
    if (ctx->status != CAO_OK)
        return ctx->status;
    const cao__tile_grid *g = &ctx->grids[CAO__GRID_CREASE];
    if (!g->mask_tex)
        return CAO_OK;
    size_t n = (size_t)g->w * (size_t)g->h;
    float *classes = malloc(sizeof *classes * 2 * n);
    unsigned char *mask = malloc(n);
    if (!classes || !mask) {
        free(classes);
        free(mask);
        return cao__refuse(ctx, "cao_tile_share: out of memory");
    }
    /* rows of R8 texels are not 4-byte multiples: packed tightly */
    cao__pack_state pack = cao__pack_state_take();
    glGetTextureImage(g->classes_tex, 0, GL_RG, GL_FLOAT,
                      (GLsizei)(sizeof *classes * 2 * n), classes);
    glGetTextureImage(g->mask_tex, 0, GL_RED, GL_UNSIGNED_BYTE, (GLsizei)n,
                      mask);
    cao__pack_state_give_back(&pack);
    size_t geometry = 0, marked = 0;
    for (size_t i = 0; i < n; i++) {
        geometry += classes[2 * i] > 0.5f;
        marked += mask[i] > 127;
    }
    free(classes);
    free(mask);
    *share = geometry ? (double)marked / (double)geometry : 0.0;
    return CAO_OK;
}
