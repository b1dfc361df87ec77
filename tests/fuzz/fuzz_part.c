/* libFuzzer harness: the kitbash part loader (nn_part_load, through the
 * tinyobjloader adapter) on arbitrary bytes written to a temporary file, and
 * the part placed in a mesh. A part it accepts must be normalised as nn_part.h
 * promises; one it refuses must say why in one clean line naming the file. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "fuzz_check.h"
#include "nn_mesh.h"
#include "nn_part.h"

static char path[256];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(path, sizeof path, "%s/nurnie-fuzz-part-%ld.obj", dir, (long)getpid());
    return 0;
}

static void check_part(const nn_part *p)
{
    FUZZ_REQUIRE(p->nverts > 0 && p->nfaces > 0, "%zu vertices, %zu faces", p->nverts, p->nfaces);
    for (size_t i = 0; i < 3 * p->nverts; i++)
        FUZZ_REQUIRE(p->pos[i] >= 0 && p->pos[i] <= 1, "coordinate %zu is %g", i, (double)p->pos[i]);
    size_t k = 0;
    for (size_t f = 0; f < p->nfaces; f++) {
        FUZZ_REQUIRE(p->counts[f] == 3 || p->counts[f] == 4, "face %zu has %d corners", f, p->counts[f]);
        for (int c = 0; c < p->counts[f]; c++, k++)
            FUZZ_REQUIRE(p->index[k] < p->nverts, "face %zu: index %u of %zu", f, p->index[k], p->nverts);
    }
    FUZZ_REQUIRE(isfinite(p->aspect) && p->aspect > 0, "aspect %g", p->aspect);
}

/* An instance of it, stretched onto a footprint: every vertex finite. */
static void place_part(const nn_part *p)
{
    nn_mesh *m = nn_mesh_new("fuzz");
    FUZZ_REQUIRE(m != NULL, "out of memory");
    nn_error err = {{0}};
    int mat = nn_mesh_material(m, "kitbash");
    int rc = nn_mesh_part(m, p, (nn_rect){0, 0, 3, 2}, 0.5, 1.5, mat, &err);
    FUZZ_REQUIRE(rc == 0, "placing a loaded part failed: %s", err.msg);
    for (size_t i = 0; i < 3 * m->nverts; i++) FUZZ_REQUIRE(isfinite(m->pos[i]), "vertex coordinate %zu", i);
    nn_mesh_free(m);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *fp = fopen(path, "wb");
    FUZZ_REQUIRE(fp != NULL, "cannot write %s", path);
    FUZZ_REQUIRE(fwrite(data, 1, size, fp) == size && fclose(fp) == 0, "cannot write %s", path);
    nn_error err = {{0}};
    nn_part *p = nn_part_load(path, "fuzz", &err);
    if (p) {
        check_part(p);
        place_part(p);
    } else {
        fuzz_check_message(err.msg, path, 0);
    }
    nn_part_free(p);
    unlink(path);
    return 0;
}
