#include "nn_sheet.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_keep.h"
#include "nn_mesh.h"
#include "nn_pool.h"
#include "nn_progress.h"
#include "nn_render.h"

/* ---- seeds --------------------------------------------------------------- */

static int parse_seed(const char **s, uint64_t *out)
{
    char *end;
    errno = 0;
    if (**s < '0' || **s > '9') return -1;
    unsigned long long v = strtoull(*s, &end, 10);
    if (errno) return -1;
    *out = v;
    *s = end;
    return 0;
}

int nn_sheet_parse_seeds(const char *text, uint64_t *seeds, nn_error *err)
{
    int n = 0;
    for (const char *s = text;;) {
        uint64_t a, b;
        if (parse_seed(&s, &a) != 0) break;
        b = a;
        if (*s == '-' && (s++, parse_seed(&s, &b) != 0)) break;
        if (b < a) break;
        if (b - a >= NN_SHEET_MAX_SEEDS || n + (int)(b - a) >= NN_SHEET_MAX_SEEDS)
            return nn_error_set(err, "--seeds: '%s' gives more than %d seeds", text, NN_SHEET_MAX_SEEDS);
        for (uint64_t k = a;; k++) {
            seeds[n++] = k;
            if (k == b) break;
        }
        if (*s == '\0') return n;
        if (*s++ != ',') break;
    }
    return nn_error_set(err, "--seeds: '%s' is not a list of seeds such as 1-16 or 3,7,9", text);
}

/* ---- one seed's triangles and placements --------------------------------- */

/* Chunk m into the seed's list, its solids as placements of their unit shapes
 * (nn_keep.h) so that a seed costs memory and BVH for its distinct shapes and
 * its solids, not for their triangles; the other faces as they are. Each of
 * the chunk's materials is noted first, used or not, as the MTL's list notes
 * them: a name takes the colour of the first chunk that has it. */
static int keep_chunk(nn_tris_acc *a, const nn_mesh *m)
{
    for (int i = 0; i < m->nmaterials; i++) {
        float rgb[3];
        nn_mesh_color(m, i, rgb);
        if (nn_tris_acc_material(a, m->materials[i], rgb) < 0) return -1;
    }
    return nn_keep_chunk(a, m, nn_keep_faces, 0, 1);
}

/* ---- the seeds, in parallel ---------------------------------------------- */

typedef struct sheet {
    const nn_run_config *cfg;
    const nn_frame *f;
    const uint64_t *seeds;
    const nn_sheet_opts *o;
    int n, cols, rows, cell_w, cell_h, w, h;
    unsigned char *img;
    nn_progress progress;
} sheet;

typedef struct seed_out {
    unsigned char *thumb;
    int rc;
    nn_error err;
    char *trace;
} seed_out;

static int run_nodes(const nn_frame *f, const nn_run_config *cfg, nn_tris_acc *a, seed_out *out)
{
    for (int i = 0; i < f->nnodes; i++) {
        if (!f->nodes[i].primary) continue;
        nn_job_result r;
        out->rc = nn_job_run(cfg, f, i, &r, &out->err, &out->trace);
        for (int k = 0; out->rc == 0 && k < 2; k++)
            if (r.mesh[k] && keep_chunk(a, r.mesh[k]) != 0) out->rc = 1, nn_error_set(&out->err, "out of memory");
        nn_job_result_free(&r);
        if (out->rc) return -1;
    }
    return 0;
}

static int work_seed(void *ctx, int job, void *result)
{
    const sheet *s = ctx;
    seed_out *out = result;
    nn_run_config cfg = *s->cfg;
    nn_run_tally tally = {0}; /* each seed is a run of its own */
    cfg.seed = s->seeds[job];
    cfg.tally = &tally;
    nn_tris_acc a = {0};
    nn_frame *own = s->o->frame_for ? s->o->frame_for(s->o->frame_ctx, cfg.seed, &out->err) : NULL;
    if (s->o->frame_for && !own) out->rc = 2;
    else if (run_nodes(own ? own : s->f, &cfg, &a, out) == 0) {
        nn_render_opts ro = {.width = s->o->thumb_w, .height = s->o->thumb_h, .samples = s->o->samples, .view = "iso",
                             .threads = 1, .quiet = 1};
        out->thumb = malloc((size_t)s->o->thumb_w * (size_t)s->o->thumb_h * 3);
        if (!out->thumb) out->rc = 1, nn_error_set(&out->err, "out of memory");
        else if (nn_render_tris_rgb(&a.t, out->thumb, &ro, &out->err) != 0)
            out->rc = 2;
    }
    nn_tris_acc_free(&a);
    nn_frame_free(own);
    return 0;
}

/* ---- the sheet ----------------------------------------------------------- */

#define MARGIN 8
#define LABEL_H 24
#define SHEET_BG 232
#define INK 70

/* 5x7 glyphs, one row per byte, the low five bits left to right. */
static const unsigned char GLYPHS[][7] = {
    {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}, {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},
    {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}, {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},
    {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}, {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},
    {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}, {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},
    {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}, {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C},
    {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}, {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F},
    {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C},
};

static const unsigned char *glyph(char c)
{
    if (c >= '0' && c <= '9') return GLYPHS[c - '0'];
    return c == 'S' ? GLYPHS[10] : c == 'E' ? GLYPHS[11] : c == 'D' ? GLYPHS[12] : NULL;
}

/* Text at (x, y), each font pixel a 2x2 block; unknown characters are blank. */
static void draw_text(sheet *s, int x, int y, const char *text)
{
    for (; *text; text++, x += 12) {
        const unsigned char *g = glyph(*text);
        for (int r = 0; g && r < 14; r++)
            for (int c = 0; c < 10; c++) {
                if (!(g[r / 2] & (0x10 >> (c / 2)))) continue;
                int px = x + c, py = y + r;
                if (px >= s->w || py >= s->h) continue;
                memset(s->img + 3 * ((size_t)py * (size_t)s->w + (size_t)px), INK, 3);
            }
    }
}

static void place_thumb(sheet *s, int k, const unsigned char *thumb)
{
    int x0 = MARGIN + (k % s->cols) * s->cell_w, y0 = MARGIN + (k / s->cols) * s->cell_h;
    size_t row = 3 * (size_t)s->o->thumb_w;
    for (int y = 0; y < s->o->thumb_h; y++)
        memcpy(s->img + 3 * ((size_t)(y0 + y) * (size_t)s->w + (size_t)x0), thumb + (size_t)y * row, row);
    char label[40];
    snprintf(label, sizeof label, "SEED %llu", (unsigned long long)s->seeds[k]);
    draw_text(s, x0 + 2, y0 + s->o->thumb_h + 5, label);
}

static int deliver_seed(void *ctx, int job, void *result)
{
    sheet *s = ctx;
    seed_out *out = result;
    int rc = out->rc;
    if (rc) {
        nn_progress_end(&s->progress);
        size_t n = strlen(out->err.msg);
        snprintf(out->err.msg + n, sizeof out->err.msg - n, " (seed %llu)", (unsigned long long)s->seeds[job]);
        s->o->report(&out->err, out->trace);
    } else {
        place_thumb(s, job, out->thumb);
        char detail[48];
        snprintf(detail, sizeof detail, "seed %d of %d", job + 1, s->n);
        nn_progress_update(&s->progress, (double)(job + 1) / s->n, detail);
    }
    free(out->thumb);
    free(out->trace);
    return rc;
}

static void discard_seed(void *ctx, int job, void *result)
{
    seed_out *out = result;
    (void)ctx, (void)job;
    free(out->thumb);
    free(out->trace);
}

static int layout_sheet(sheet *s, int n)
{
    s->cols = 1;
    while (s->cols * s->cols < n) s->cols++;
    s->rows = (n + s->cols - 1) / s->cols;
    s->cell_w = s->o->thumb_w + MARGIN;
    s->cell_h = s->o->thumb_h + LABEL_H + MARGIN;
    s->w = MARGIN + s->cols * s->cell_w;
    s->h = MARGIN + s->rows * s->cell_h;
    s->img = malloc((size_t)s->w * (size_t)s->h * 3);
    if (!s->img) return -1;
    memset(s->img, SHEET_BG, (size_t)s->w * (size_t)s->h * 3);
    return 0;
}

int nn_sheet_run(const nn_run_config *cfg, const nn_frame *f, const uint64_t *seeds, int nseeds, const char *png,
                 const nn_sheet_opts *o)
{
    sheet s = {cfg, f, seeds, o, nseeds, 0, 0, 0, 0, 0, 0, NULL, {0}};
    if (layout_sheet(&s, nseeds) != 0) return fprintf(stderr, "nurnie: out of memory\n"), 1;
    nn_progress_start(&s.progress, "sheet", o->quiet);
    nn_pool_spec spec = {.njobs = nseeds, .threads = o->threads, .result_size = sizeof(seed_out), .work = work_seed,
                         .deliver = deliver_seed, .discard = discard_seed, .ctx = &s};
    int rc = nn_pool_run(&spec);
    nn_progress_end(&s.progress);
    nn_error err = {{0}};
    if (rc < 0) fprintf(stderr, "nurnie: cannot start %d threads\n", o->threads), rc = 1;
    else if (rc == 0 && nn_png_write(png, s.img, s.w, s.h, &err) != 0) fprintf(stderr, "nurnie: %s\n", err.msg), rc = 1;
    free(s.img);
    return rc;
}
