/* Check suite for nn_render: the ambient-occlusion preview renderer. */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_preview.h"
#include "nn_quads.h"
#include "nn_render.h"

#define STB_IMAGE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#define W 160
#define H 120
#define BG NN_RENDER_BG

/* A 4x4 floor at y = 0 with a 1x0.5x1 box standing on its middle. The floor's
 * own vertices come first, so that `floor_only` can reuse the array. */
static const float POS[] = {
    -2, 0, -2, 2, 0, -2, 2, 0, 2, -2, 0, 2,                                          /* floor */
    -0.5f, 0, -0.5f, 0.5f, 0, -0.5f, 0.5f, 0, 0.5f, -0.5f, 0, 0.5f,                  /* box bottom */
    -0.5f, 0.5f, -0.5f, 0.5f, 0.5f, -0.5f, 0.5f, 0.5f, 0.5f, -0.5f, 0.5f, 0.5f,      /* box top */
};
static const uint32_t TRI[] = {
    0, 2, 1, 0, 3, 2,                     /* floor */
    8, 10, 9, 8, 11, 10,                  /* top */
    4, 5, 9, 4, 9, 8, 5, 6, 10, 5, 10, 9, /* sides */
    6, 7, 11, 6, 11, 10, 7, 4, 8, 7, 8, 11,
};
#define NVERTS (sizeof POS / sizeof POS[0] / 3)
#define NTRIS (sizeof TRI / sizeof TRI[0] / 3)

static char dir[64];

static void make_dir(void)
{
    strcpy(dir, "/tmp/check_render.XXXXXX");
    ck_assert_ptr_nonnull(mkdtemp(dir));
}

static void remove_dir(void)
{
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    ck_assert_int_eq(system(cmd), 0);
}

static const char *in_dir(char *buf, const char *name)
{
    snprintf(buf, 256, "%s/%s", dir, name);
    return buf;
}

static unsigned char *load(const char *path, int *w, int *h)
{
    int comp;
    unsigned char *img = stbi_load(path, w, h, &comp, 3);
    ck_assert_msg(img != NULL, "%s: %s", path, stbi_failure_reason());
    return img;
}

static void render_box(const char *png, const char *view, int samples)
{
    nn_render_opts o = {.width = W, .height = H, .samples = samples, .view = view, .quiet = 1};
    nn_error err = {{0}};
    int rc = nn_render_mesh(POS, NVERTS, TRI, NULL, NTRIS, NULL, 0, png, &o, &err);
    ck_assert_msg(rc == 0, "%s", err.msg);
}

static int grey(const unsigned char *img, int x, int y)
{
    const unsigned char *p = img + 3 * (y * W + x);
    return p[0] + p[1] + p[2];
}

static int is_bg(const unsigned char *img, int x, int y) { return grey(img, x, y) == 3 * BG; }

START_TEST(size_and_background)
{
    make_dir();
    char png[256];
    render_box(in_dir(png, "box.png"), NULL, 32);
    int w, h;
    unsigned char *img = load(png, &w, &h);
    ck_assert_int_eq(w, W);
    ck_assert_int_eq(h, H);
    ck_assert(is_bg(img, 0, 0) && is_bg(img, W - 1, 0) && is_bg(img, 0, H - 1) && is_bg(img, W - 1, H - 1));
    ck_assert_msg(!is_bg(img, W / 2, H / 2), "the model is in the middle");
    stbi_image_free(img);
    remove_dir();
}
END_TEST

/* Seen from the top the floor maps linearly to pixels, so the test can find
 * world x on the row through z = 0: the floor's far corners are the extreme
 * points of the view, and the camera fits them to the image's height (it is
 * wider than tall) less a margin of 3% on each side. */
static int column_of(double x)
{
    double sx = x * 0.94 / (2.0 * W / H);
    return (int)floor((sx + 1) * W / 2);
}

static double mean_column(const unsigned char *img, int x)
{
    double s = 0;
    for (int y = H / 2 - 8; y < H / 2 + 8; y++) s += grey(img, x, y);
    return s / 16;
}

START_TEST(crease_is_darker)
{
    make_dir();
    char png[256];
    render_box(in_dir(png, "top.png"), "top", 32);
    int w, h;
    unsigned char *img = load(png, &w, &h);
    /* The box's top edge hides the floor up to about x = 0.53 from up here;
     * occlusion reaches 2% of the diagonal (0.11) out from the wall. */
    int crease = column_of(0.56) + 1, far = column_of(1.6), top = column_of(0.2);
    double c = mean_column(img, crease), f = mean_column(img, far), t = mean_column(img, top);
    ck_assert_msg(c < f - 15, "crease %.1f vs far floor %.1f", c, f);
    ck_assert_msg(fabs(t - f) < 6, "the box top (%.1f) and the open floor (%.1f) are both unoccluded", t, f);
    stbi_image_free(img);
    remove_dir();
}
END_TEST

static char *read_all(const char *path, long *n)
{
    FILE *f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    fseek(f, 0, SEEK_END);
    *n = ftell(f);
    rewind(f);
    char *b = malloc((size_t)*n);
    ck_assert_int_eq(fread(b, 1, (size_t)*n, f), (size_t)*n);
    fclose(f);
    return b;
}

/* Twice, and on 1, 2 and 5 threads: the same bytes. */
START_TEST(deterministic)
{
    make_dir();
    char a[256], b[256];
    render_box(in_dir(a, "a.png"), "iso", 8);
    long na, nb;
    char *da = read_all(a, &na);
    static const int threads[] = {0, 1, 2, 5};
    for (size_t k = 0; k < sizeof threads / sizeof *threads; k++) {
        nn_render_opts o = {.width = W, .height = H, .samples = 8, .view = "iso", .threads = threads[k], .quiet = 1};
        nn_error err = {{0}};
        ck_assert_msg(nn_render_mesh(POS, NVERTS, TRI, NULL, NTRIS, NULL, 0, in_dir(b, "b.png"), &o, &err) == 0, "%s",
                      err.msg);
        char *db = read_all(b, &nb);
        ck_assert_int_eq(na, nb);
        ck_assert(memcmp(da, db, (size_t)na) == 0);
        free(db);
    }
    free(da);
    remove_dir();
}
END_TEST

/* Fails with -1, a message containing `want`, and no file left behind. */
static void expect_fail(const float *pos, size_t nv, const uint32_t *tri, const uint16_t *mat, size_t nt,
                        const float (*rgb)[3], int nmat, const nn_render_opts *o, const char *want)
{
    char png[256];
    in_dir(png, "bad.png");
    nn_error err = {{0}};
    ck_assert_int_eq(nn_render_mesh(pos, nv, tri, mat, nt, rgb, nmat, png, o, &err), -1);
    ck_assert_msg(strstr(err.msg, want) != NULL, "'%s' lacks '%s'", err.msg, want);
    ck_assert_msg(strstr(err.msg, "bad.png") != NULL, "'%s' names no file", err.msg);
    ck_assert_ptr_null(strchr(err.msg, '\n'));
    ck_assert_int_ne(access(png, F_OK), 0);
}

START_TEST(bad_inputs)
{
    make_dir();
    nn_render_opts ok = {.width = W, .height = H, .samples = 4, .quiet = 1};
    expect_fail(NULL, 0, NULL, NULL, 0, NULL, 0, &ok, "no triangles");
    expect_fail(POS, NVERTS, TRI, NULL, 0, NULL, 0, &ok, "no triangles");
    uint32_t bad_tri[] = {0, 1, 99};
    expect_fail(POS, NVERTS, bad_tri, NULL, 1, NULL, 0, &ok, "out of range");
    float nan_pos[9] = {0, 0, 0, 1, 0, 0, 0, NAN, 0};
    expect_fail(nan_pos, 3, TRI, NULL, 1, NULL, 0, &ok, "not finite");
    uint16_t mat[1] = {3};
    const float rgb[1][3] = {{1, 0, 0}};
    expect_fail(POS, NVERTS, TRI, mat, 1, rgb, 1, &ok, "material out of range");
    nn_render_opts view = {.width = W, .height = H, .samples = 4, .view = "fisheye", .quiet = 1};
    expect_fail(POS, NVERTS, TRI, NULL, NTRIS, NULL, 0, &view, "iso, top, front, side, closeup");
    nn_render_opts size = {.width = -3, .height = H, .samples = 4, .quiet = 1};
    expect_fail(POS, NVERTS, TRI, NULL, NTRIS, NULL, 0, &size, "size");
    nn_render_opts samples = {.width = W, .height = H, .samples = 100000, .quiet = 1};
    expect_fail(POS, NVERTS, TRI, NULL, NTRIS, NULL, 0, &samples, "samples");
    nn_error err = {{0}};
    ck_assert_int_eq(nn_render_mesh(POS, NVERTS, TRI, NULL, NTRIS, NULL, 0, "/nonexistent/dir/x.png", &ok, &err), -1);
    ck_assert_msg(strstr(err.msg, "/nonexistent/dir/x.png") != NULL, "%s", err.msg);
    remove_dir();
}
END_TEST

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    ck_assert_int_eq(fclose(f), 0);
}

/* A red quad (a polygon, negative and v/vt/vn indices, CRLF) beside a blue one. */
static const char OBJ[] =
    "# test\r\nmtllib t.mtl\r\n"
    "v -2 0 -1\nv 0 0 -1\nv 0 0 1\nv -2 0 1\n"
    "v 0 0 -1\nv 2 0 -1\nv 2 0 1\nv 0 0 1\n"
    "vn 0 1 0\nvt 0 0\n"
    "usemtl red\nf -8/1/1 -5/1/1 -6/1/1 -7/1/1\r\n"
    "usemtl blue\nf 5//1 8//1 7//1\nf 5 7 6 # comment\n";
static const char MTL[] = "newmtl red\nKd 1 0 0\n\nnewmtl blue\n  Kd 0 0 1\n";

START_TEST(obj_from_disk)
{
    make_dir();
    char obj[256], mtl[256], png[256];
    write_text(in_dir(obj, "t.obj"), OBJ);
    write_text(in_dir(mtl, "t.mtl"), MTL);
    nn_render_opts o = {.width = W, .height = H, .samples = 8, .view = "top", .quiet = 1};
    nn_error err = {{0}};
    ck_assert_msg(nn_preview_file(obj, in_dir(png, "t.png"), &o, &err) == 0, "%s", err.msg);
    int w, h;
    unsigned char *img = load(png, &w, &h);
    ck_assert_int_eq(w, W);
    ck_assert_int_eq(h, H);
    const unsigned char *left = img + 3 * (H / 2 * W + W / 4), *right = img + 3 * (H / 2 * W + 3 * W / 4);
    ck_assert_msg(left[0] > left[2] + 20, "the left quad is tinted red (%d %d %d)", left[0], left[1], left[2]);
    ck_assert_msg(right[2] > right[0] + 20, "the right quad is tinted blue (%d %d %d)", right[0], right[1], right[2]);
    stbi_image_free(img);
    remove_dir();
}
END_TEST

static void expect_obj_fail(const char *obj_text, const char *want)
{
    char obj[256], png[256];
    in_dir(obj, "e.obj");
    if (obj_text) write_text(obj, obj_text);
    nn_error err = {{0}};
    ck_assert_int_eq(nn_preview_file(obj, in_dir(png, "e.png"), NULL, &err), -1);
    ck_assert_msg(strstr(err.msg, obj) != NULL, "'%s' names no OBJ", err.msg);
    ck_assert_msg(strstr(err.msg, want) != NULL, "'%s' lacks '%s'", err.msg, want);
    ck_assert_int_ne(access(png, F_OK), 0);
}

START_TEST(bad_obj)
{
    make_dir();
    expect_obj_fail(NULL, "No such file");
    expect_obj_fail("", "no faces");
    expect_obj_fail("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces");
    expect_obj_fail("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", ":4: malformed f");
    expect_obj_fail("v 0 0\nv 1 0 0\n", ":1: malformed v");
    expect_obj_fail("v 0 0 0\nv 1 0 0\nf 1 2\n", ":3: malformed f");
    /* A missing MTL is not an error: the model stays grey. */
    char obj[256], png[256];
    write_text(in_dir(obj, "g.obj"), "mtllib none.mtl\nusemtl x\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    nn_error err = {{0}};
    ck_assert_msg(nn_preview_file(obj, in_dir(png, "g.png"), &(nn_render_opts){.width = 64, .height = 48, .samples = 2, .quiet = 1}, &err) == 0, "%s",
                  err.msg);
    remove_dir();
}
END_TEST

/* The box of the pixels that are not background, in *w x *h. */
static void drawn_box(const unsigned char *img, int w, int h, int *bw, int *bh)
{
    int x0 = w, x1 = -1, y0 = h, y1 = -1;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const unsigned char *p = img + 3 * ((size_t)y * (size_t)w + (size_t)x);
            if (p[0] == BG && p[1] == BG && p[2] == BG) continue;
            x0 = x < x0 ? x : x0, x1 = x > x1 ? x : x1, y0 = y < y0 ? y : y0, y1 = y > y1 ? y : y1;
        }
    *bw = x1 < 0 ? 0 : x1 - x0 + 1;
    *bh = y1 < 0 ? 0 : y1 - y0 + 1;
}

/* A box of size sx x sy x sz with its corner at the origin, as 12 triangles. */
static void box_mesh(float sx, float sy, float sz, float pos[24], uint32_t tri[36])
{
    for (int i = 0; i < 8; i++)
        pos[3 * i] = (i & 1) ? sx : 0, pos[3 * i + 1] = (i & 2) ? sy : 0, pos[3 * i + 2] = (i & 4) ? sz : 0;
    static const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (int f = 0; f < 6; f++) {
        const uint32_t *q = faces[f];
        uint32_t *t = tri + 6 * f;
        t[0] = q[0], t[1] = q[1], t[2] = q[2], t[3] = q[0], t[4] = q[2], t[5] = q[3];
    }
}

/* Every view of every shape (a flat floor with a box, a long ship, a tall
 * tower, a wide slab) fills 85% of the image's width or height: the camera
 * used to fit the bounding sphere, which left an iso view more than half
 * empty. */
START_TEST(views_fill_the_image)
{
    static const char *const views[] = {"iso", "top", "front", "side", "closeup"};
    static const float shapes[][3] = {{8, 1, 2}, {1, 6, 1}, {5, 0.3f, 4}, {2, 2, 9}};
    enum { FW = 120, FH = 80 };
    static unsigned char img[FW * FH * 3];
    for (int k = 0; k <= (int)(sizeof shapes / sizeof *shapes); k++) {
        float bpos[24];
        uint32_t btri[36];
        if (k > 0) box_mesh(shapes[k - 1][0], shapes[k - 1][1], shapes[k - 1][2], bpos, btri);
        for (size_t v = 0; v < sizeof views / sizeof *views; v++) {
            nn_render_opts o = {.width = FW, .height = FH, .samples = 2, .view = views[v], .quiet = 1};
            nn_error err = {{0}};
            int rc = k == 0 ? nn_render_rgb(POS, NVERTS, TRI, NULL, NTRIS, NULL, 0, img, &o, &err)
                            : nn_render_rgb(bpos, 8, btri, NULL, 12, NULL, 0, img, &o, &err);
            ck_assert_msg(rc == 0, "%s", err.msg);
            int bw, bh;
            drawn_box(img, FW, FH, &bw, &bh);
            ck_assert_msg(bw >= 0.85 * FW || bh >= 0.85 * FH, "shape %d, view %s: drawn %dx%d of %dx%d", k, views[v],
                          bw, bh, FW, FH);
        }
    }
}
END_TEST

/* Hue in degrees and saturation (HSV) of an 8-bit colour. */
static void hue_sat(const unsigned char *p, double *hue, double *sat)
{
    double r = p[0] / 255.0, g = p[1] / 255.0, b = p[2] / 255.0;
    double mx = fmax(r, fmax(g, b)), mn = fmin(r, fmin(g, b)), d = mx - mn;
    *sat = mx > 0 ? d / mx : 0;
    if (d <= 0) *hue = 0;
    else if (mx == r) *hue = 60 * fmod((g - b) / d + 6, 6);
    else if (mx == g) *hue = 60 * ((b - r) / d + 2);
    else *hue = 60 * ((r - g) / d + 4);
}

/* A plate of an orange material reads orange: every pixel inside it (its
 * 3x3 neighbourhood drawn, so no silhouette blended with the background)
 * within 15 degrees of the material's hue, with a saturation of 0.4 or more.
 * Materials were a fifth of a grey, a pale peach of saturation 0.2. A grey
 * material and an untinted model stay grey. */
START_TEST(material_colours_read_true)
{
    static const float plate[] = {-2, 0, -1, 2, 0, -1, 2, 0, 1, -2, 0, 1};
    static const uint32_t tri[] = {0, 2, 1, 0, 3, 2};
    static const uint16_t mat[] = {1, 1};
    static const float rgb[2][3] = {{0.8f, 0.8f, 0.8f}, {0.9f, 0.45f, 0.1f}};
    static const float greys[2][3] = {{0.8f, 0.8f, 0.8f}, {0.5f, 0.5f, 0.5f}};
    double want, unused;
    hue_sat((const unsigned char[]){230, 115, 26}, &want, &unused); /* (0.9, 0.45, 0.1) */
    static unsigned char img[W * H * 3], grey[W * H * 3], plain[W * H * 3];
    nn_render_opts o = {.width = W, .height = H, .samples = 8, .quiet = 1};
    nn_error err = {{0}};
    ck_assert_msg(nn_render_rgb(plate, 4, tri, mat, 2, rgb, 2, img, &o, &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_render_rgb(plate, 4, tri, mat, 2, greys, 2, grey, &o, &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_render_rgb(plate, 4, tri, NULL, 2, NULL, 0, plain, &o, &err) == 0, "%s", err.msg);
    int inside = 0;
    for (int y = 1; y < H - 1; y++)
        for (int x = 1; x < W - 1; x++) {
            int drawn = 1;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) drawn &= !is_bg(img, x + dx, y + dy);
            if (!drawn) continue;
            inside++;
            const unsigned char *p = img + 3 * (y * W + x);
            double hue, sat;
            hue_sat(p, &hue, &sat);
            ck_assert_msg(fabs(hue - want) <= 15 && sat >= 0.4, "pixel (%d, %d) is %d %d %d: hue %.1f (want %.1f), "
                          "saturation %.2f", x, y, p[0], p[1], p[2], hue, want, sat);
            const unsigned char *g = grey + 3 * (y * W + x), *q = plain + 3 * (y * W + x);
            ck_assert_msg(g[0] == g[1] && g[1] == g[2], "a grey material stays grey (%d %d %d)", g[0], g[1], g[2]);
            ck_assert_msg(q[0] == q[1] && q[1] == q[2], "an untinted model is grey (%d %d %d)", q[0], q[1], q[2]);
        }
    ck_assert_msg(inside > W * H / 4, "the plate covers %d pixels", inside);
}
END_TEST

/* Placed shapes draw as the same shapes expanded into triangles: the floor as
 * a mesh, and a unit box placed three times (stretched and turned, mirrored,
 * sheared: the normal must go by the inverse transpose, not by the map) in
 * two colours. The instanced picture is the expanded one but for rounding;
 * dropping a placement or shading with the shape's own normal is far off. */
/* Mean and worst-pixel difference of two images of n pixels. */
static void image_diff(const unsigned char *a, const unsigned char *b, int n, double *mean, int *off)
{
    double sum = 0;
    *off = 0;
    for (int i = 0; i < n; i++) {
        int worst = 0;
        for (int c = 0; c < 3; c++) {
            int d = abs(a[3 * i + c] - b[3 * i + c]);
            sum += d;
            worst = d > worst ? d : worst;
        }
        *off += worst > 32;
    }
    *mean = sum / (3.0 * n);
}

/* a and b render alike at 200x150 and 8 samples: a mean difference under
 * half a level and at most 0.2% of the pixels off by more than 32. */
static void expect_alike(const nn_tris *a, const nn_tris *b, const char *what)
{
    enum { IW = 200, IH = 150 };
    static unsigned char ia[IW * IH * 3], ib[IW * IH * 3];
    nn_render_opts o = {.width = IW, .height = IH, .samples = 8, .quiet = 1};
    nn_error err = {{0}};
    ck_assert_msg(nn_render_tris_rgb(a, ia, &o, &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_render_tris_rgb(b, ib, &o, &err) == 0, "%s", err.msg);
    double mean;
    int off;
    image_diff(ia, ib, IW * IH, &mean, &off);
    ck_assert_msg(mean < 0.5 && off <= IW * IH / 500, "%s: mean difference %.3f, %d pixels off by > 32", what, mean,
                  off);
}

START_TEST(instances_draw_as_expanded)
{
    enum { IW = 200, IH = 150 };
    static const float xfs[3][12] = {
        {1.2f, 0, 0, 0, 0, -1.0f, 0, 0.6f, 0, -1.8f, 0, 0.2f},  /* stretched, laid down: z up, y along -z */
        {-1.0f, 0, 0, 0, 1.2f, 0, 0, 0, 1.0f, 1.8f, 0, -1.8f}, /* mirrored in x */
        {1.0f, 0, 0, 0.6f, 0.8f, 0, 0, 0, 1.0f, -0.4f, 0, 0.6f}, /* sheared: x grows with height */
    };
    float upos[24];
    uint32_t utri[36];
    box_mesh(1, 1, 1, upos, utri);
    float rgb[3][3] = {{0.8f, 0.8f, 0.8f}, {0.9f, 0.2f, 0.1f}, {0.1f, 0.3f, 0.9f}};
    nn_tris_shape shape = {upos, utri, 8, 12};
    nn_tris_place places[3];
    for (int i = 0; i < 3; i++) {
        memcpy(places[i].xf, xfs[i], sizeof places[i].xf);
        places[i].shape = 0;
        places[i].mat = (uint16_t)(1 + i % 2);
    }
    uint16_t floor_mat[2] = {0, 0};
    nn_tris inst = {.pos = (float *)POS, .nverts = 4, .tri = (uint32_t *)TRI, .mat = floor_mat, .ntris = 2,
                    .rgb = rgb, .nmaterials = 3, .shapes = &shape, .nshapes = 1, .places = places, .nplaces = 3};
    /* The same expanded: the floor, then each placement's copy of the box. */
    float pos[3 * (4 + 3 * 8)];
    uint32_t tri[3 * (2 + 3 * 12)];
    uint16_t mat[2 + 3 * 12];
    memcpy(pos, POS, 12 * sizeof *pos);
    memcpy(tri, TRI, 6 * sizeof *tri);
    mat[0] = mat[1] = 0;
    for (int i = 0; i < 3; i++) {
        const float *x = xfs[i];
        for (int v = 0; v < 8; v++) {
            const float *q = upos + 3 * v;
            for (int r = 0; r < 3; r++)
                pos[3 * (4 + 8 * i + v) + r] = x[r] * q[0] + x[3 + r] * q[1] + x[6 + r] * q[2] + x[9 + r];
        }
        for (int t = 0; t < 36; t++) tri[6 + 36 * i + t] = 4 + 8 * (uint32_t)i + utri[t];
        for (int t = 0; t < 12; t++) mat[2 + 12 * i + t] = (uint16_t)(1 + i % 2);
    }
    nn_tris flat = {.pos = pos, .nverts = 4 + 24, .tri = tri, .mat = mat, .ntris = 2 + 36, .rgb = rgb, .nmaterials = 3};
    expect_alike(&flat, &inst, "instanced vs expanded");
    static unsigned char b[IW * IH * 3];
    nn_render_opts o = {.width = IW, .height = IH, .samples = 8, .quiet = 1};
    nn_error err = {{0}};
    /* A placement that flattens its shape, or names no shape, is refused. */
    nn_tris_place bad = places[0];
    bad.xf[4] = 0, bad.xf[1] = 0, bad.xf[7] = 0; /* no height at all */
    nn_tris one = inst;
    one.places = &bad, one.nplaces = 1;
    ck_assert_int_eq(nn_render_tris_rgb(&one, b, &o, &err), -1);
    ck_assert_msg(strstr(err.msg, "placement 0"), "%s", err.msg);
    bad = places[0], bad.shape = 1;
    ck_assert_int_eq(nn_render_tris_rgb(&one, b, &o, &err), -1);
    ck_assert_msg(strstr(err.msg, "out of range"), "%s", err.msg);
}
END_TEST

/* The renderer hands consecutive triangle pairs to Embree as quads: the floor
 * and the box, every face its own colour, drawn with the pairs kept and with
 * the triangles reordered so that none pair, look the same. */
START_TEST(quads_draw_as_triangles)
{
    uint16_t mat[NTRIS], mat2[NTRIS];
    uint32_t tri2[3 * NTRIS];
    float rgb[6][3] = {{0.8f, 0.8f, 0.8f}, {0.9f, 0.2f, 0.1f}, {0.1f, 0.3f, 0.9f},
                       {0.2f, 0.8f, 0.2f}, {0.9f, 0.8f, 0.1f}, {0.6f, 0.1f, 0.7f}};
    for (size_t i = 0; i < NTRIS; i++) mat[i] = (uint16_t)(i / 2 % 6);
    /* The first of each pair, then the second of each. */
    for (size_t i = 0; i < NTRIS; i++) {
        size_t from = i < NTRIS / 2 ? 2 * i : 2 * (i - NTRIS / 2) + 1;
        memcpy(tri2 + 3 * i, TRI + 3 * from, 12);
        mat2[i] = mat[from];
    }
    ck_assert_uint_eq(nn_quads_count(TRI, mat, NTRIS).nquads, NTRIS / 2);
    ck_assert_uint_eq(nn_quads_count(tri2, mat2, NTRIS).nquads, 0);
    nn_tris paired = {.pos = (float *)POS, .nverts = NVERTS, .tri = (uint32_t *)TRI, .mat = mat, .ntris = NTRIS,
                      .rgb = rgb, .nmaterials = 6};
    nn_tris single = paired;
    single.tri = tri2, single.mat = mat2;
    expect_alike(&paired, &single, "as quads vs as triangles");
}
END_TEST

/* Shapes equal byte for byte share one scene; a shape that differs in one
 * vertex keeps its own: three placements of an equal copy, the box and a
 * taller box draw as the same boxes expanded. */
START_TEST(equal_shapes_share_a_scene)
{
    float upos[24], tall[24], rgb[2][3] = {{0.8f, 0.8f, 0.8f}, {0.9f, 0.2f, 0.1f}};
    uint32_t utri[36];
    box_mesh(1, 1, 1, upos, utri);
    memcpy(tall, upos, sizeof tall);
    tall[3 * 7 + 1] = 3; /* one corner raised: a wedge of a different shape */
    nn_tris_shape shapes[3] = {{upos, utri, 8, 12}, {upos, utri, 8, 12}, {tall, utri, 8, 12}};
    float copy[24];
    memcpy(copy, upos, sizeof copy);
    shapes[1].pos = copy; /* equal, in another array */
    nn_tris_place places[3];
    float pos[3 * 24];
    uint32_t tri[3 * 36];
    uint16_t mat[36];
    for (int i = 0; i < 3; i++) {
        float xf[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, -2.5f + 2.0f * (float)i, 0, 0};
        memcpy(places[i].xf, xf, sizeof xf);
        places[i].shape = (uint32_t)i, places[i].mat = 1;
        for (int v = 0; v < 8; v++)
            for (int r = 0; r < 3; r++) pos[3 * (8 * i + v) + r] = shapes[i].pos[3 * v + r] + xf[9 + r];
        for (int t = 0; t < 36; t++) tri[36 * i + t] = 8 * (uint32_t)i + utri[t];
        for (int t = 0; t < 12; t++) mat[12 * i + t] = 1;
    }
    nn_tris inst = {.rgb = rgb, .nmaterials = 2, .shapes = shapes, .nshapes = 3, .places = places, .nplaces = 3};
    nn_tris flat = {.pos = pos, .nverts = 24, .tri = tri, .mat = mat, .ntris = 36, .rgb = rgb, .nmaterials = 2};
    expect_alike(&flat, &inst, "shared shapes vs expanded");
}
END_TEST

/* Pixels outside the image of the mesh's bounding box are background without
 * a ray: the same bytes as tracing them, in every view, for the floor with
 * its box and for a long thin slab seen at an angle. */
START_TEST(untraced_background_is_exact)
{
    enum { IW = 180, IH = 120 };
    static const char *views[] = {"iso", "top", "front", "side", "closeup"};
    float slab[24];
    uint32_t stri[36];
    box_mesh(6, 0.2f, 0.5f, slab, stri);
    static unsigned char a[IW * IH * 3], b[IW * IH * 3];
    nn_error err = {{0}};
    for (int m = 0; m < 2; m++)
        for (int v = 0; v < 5; v++) {
            nn_render_opts o = {.width = IW, .height = IH, .samples = 4, .quiet = 1, .view = views[v]};
            const float *pos = m ? slab : POS;
            const uint32_t *tri = m ? stri : TRI;
            size_t nv = m ? 8 : NVERTS, nt = m ? 12 : NTRIS;
            ck_assert_msg(nn_render_rgb(pos, nv, tri, NULL, nt, NULL, 0, a, &o, &err) == 0, "%s", err.msg);
            o.every_pixel = 1;
            ck_assert_msg(nn_render_rgb(pos, nv, tri, NULL, nt, NULL, 0, b, &o, &err) == 0, "%s", err.msg);
            int bg = 0;
            for (int i = 0; i < IW * IH; i++) bg += a[3 * i] == BG && a[3 * i + 1] == BG && a[3 * i + 2] == BG;
            ck_assert_msg(bg > IW * IH / 20, "%s %s: too little background to test (%d pixels)", m ? "slab" : "box",
                          views[v], bg);
            ck_assert_msg(!memcmp(a, b, sizeof a), "%s, %s view: untraced pixels differ from traced ones",
                          m ? "slab" : "box", views[v]);
        }
}
END_TEST

static Suite *render_suite(void)
{
    Suite *s = suite_create("render");
    TCase *tc = tcase_create("render");
    tcase_add_test(tc, size_and_background);
    tcase_add_test(tc, crease_is_darker);
    tcase_add_test(tc, deterministic);
    tcase_add_test(tc, bad_inputs);
    tcase_add_test(tc, obj_from_disk);
    tcase_add_test(tc, bad_obj);
    tcase_add_test(tc, views_fill_the_image);
    tcase_add_test(tc, material_colours_read_true);
    tcase_add_test(tc, instances_draw_as_expanded);
    tcase_add_test(tc, quads_draw_as_triangles);
    tcase_add_test(tc, equal_shapes_share_a_scene);
    tcase_add_test(tc, untraced_background_is_exact);
    tcase_set_timeout(tc, 120);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(render_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
