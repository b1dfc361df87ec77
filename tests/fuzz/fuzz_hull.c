/* libFuzzer harness: a hull mesh made into a frame (nn_hull_frame, the path of
 * `nurnie frame HULL` and `nurnie run STYLE HULL`), on arbitrary bytes written
 * to a temporary file. The file's extension follows its first bytes, as a
 * user's file would be named: "glTF" is a .glb, "ply" a .ply, anything else
 * an .obj. A mesh it accepts must give a frame the frame parser accepts too
 * (what mesh-to-frame writes is a valid frame, always); one it refuses must
 * say why in one clean line naming the file.
 *
 * An .obj is also read as `nurnie render` reads it (nn_obj_read): on one
 * thread in one range and on two in ranges of 64 bytes, the same triangles or
 * the same one-line message naming the file. A .glb is also read as `nurnie
 * render` reads one (nn_glb_read: quantized and meshopt-compressed views, node
 * transforms, instances expanded or kept as placements, levels of detail):
 * sound triangles and placements, or one line naming the file. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz_check.h"
#include "nn_frame.h"
#include "nn_glb.h"
#include "nn_hull.h"
#include "nn_obj.h"

static char paths[3][256];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    static const char *ext[3] = {"obj", "glb", "ply"};
    const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    for (int i = 0; i < 3; i++)
        snprintf(paths[i], sizeof paths[i], "%s/nurnie-fuzz-hull-%ld.%s", dir, (long)getpid(), ext[i]);
    return 0;
}

static const char *path_for(const uint8_t *data, size_t size)
{
    if (size >= 4 && memcmp(data, "glTF", 4) == 0) return paths[1];
    if (size >= 3 && memcmp(data, "ply", 3) == 0) return paths[2];
    return paths[0];
}

static void read_back(const char *path)
{
    nn_tris a, b;
    nn_error ea = {{0}}, eb = {{0}};
    int ra = nn_obj_read_split(path, 1, (size_t)1 << 30, &a, &ea);
    int rb = nn_obj_read_split(path, 2, 64, &b, &eb);
    FUZZ_REQUIRE(ra == rb, "read-back: one range %d (%s), ranges of 64 bytes %d (%s)", ra, ea.msg, rb, eb.msg);
    if (ra) {
        fuzz_check_message(ea.msg, path, 1);
        FUZZ_REQUIRE(strcmp(ea.msg, eb.msg) == 0, "read-back: '%s' in one range, '%s' in many", ea.msg, eb.msg);
        return;
    }
    FUZZ_REQUIRE(a.nverts == b.nverts && a.ntris == b.ntris && a.nmaterials == b.nmaterials &&
                     !memcmp(a.pos, b.pos, 12 * a.nverts) && !memcmp(a.tri, b.tri, 12 * a.ntris) &&
                     !memcmp(a.mat, b.mat, 2 * a.ntris),
                 "read-back: other triangles in ranges of 64 bytes");
    for (size_t i = 0; i < 3 * a.ntris; i++) FUZZ_REQUIRE(a.tri[i] < a.nverts, "read-back: a corner past the vertices");
    for (size_t i = 0; i < a.ntris; i++) FUZZ_REQUIRE(a.mat[i] < a.nmaterials, "read-back: a material past the list");
    nn_tris_free(&a);
    nn_tris_free(&b);
}

/* What a glb reader gave: sound indices, or a clean message. */
static void check_tris(const char *path, const char *how, int rc, nn_tris *t, const nn_error *err)
{
    if (rc) {
        fuzz_check_message(err->msg, path, 1);
        return;
    }
    for (size_t i = 0; i < 3 * t->ntris; i++) FUZZ_REQUIRE(t->tri[i] < t->nverts, "%s: a corner past the vertices", how);
    for (size_t i = 0; i < t->ntris; i++) FUZZ_REQUIRE(t->mat[i] < t->nmaterials, "%s: a material past the list", how);
    for (int k = 0; k < t->nshapes; k++)
        for (size_t i = 0; i < 3 * (size_t)t->shapes[k].ntris; i++)
            FUZZ_REQUIRE(t->shapes[k].tri[i] < t->shapes[k].nverts, "%s: a shape's corner past its vertices", how);
    for (size_t i = 0; i < t->nplaces; i++)
        FUZZ_REQUIRE((int)t->places[i].shape < t->nshapes && t->places[i].mat < t->nmaterials,
                     "%s: a placement past the shapes or materials", how);
    nn_tris_free(t);
}

static void read_glb_back(const char *path)
{
    nn_tris t;
    nn_error err = {{0}};
    int rc = nn_glb_read(path, &t, &err);
    check_tris(path, "glb read", rc, &t, &err);
    rc = nn_glb_read_placed(path, &t, &err);
    check_tris(path, "glb read with placements", rc, &t, &err);
    rc = nn_glb_read_level(path, 1, &t, &err);
    check_tris(path, "glb read at level 1", rc, &t, &err);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = path_for(data, size);
    FILE *fp = fopen(path, "wb");
    FUZZ_REQUIRE(fp != NULL, "cannot write %s", path);
    FUZZ_REQUIRE(fwrite(data, 1, size, fp) == size && fclose(fp) == 0, "cannot write %s", path);
    nn_error err = {{0}};
    char *json = NULL;
    size_t len = 0;
    if (nn_hull_frame(path, &(nn_hull_opts){0}, &json, &len, &err) != 0) {
        FUZZ_REQUIRE(json == NULL, "a refused mesh left its text allocated");
        fuzz_check_message(err.msg, path, 1);
    } else {
        FUZZ_REQUIRE(json != NULL && len == strlen(json), "the frame's text and its length disagree");
        nn_frame *f = nn_frame_parse(json, len, path, &err);
        FUZZ_REQUIRE(f != NULL, "the frame made of an accepted mesh is refused: %s", err.msg);
        FUZZ_REQUIRE(f->nnodes > 0, "a frame of no nodes");
        nn_frame_free(f);
        free(json);
    }
    if (path == paths[0]) read_back(path);
    if (path == paths[1]) read_glb_back(path);
    unlink(path);
    return 0;
}
