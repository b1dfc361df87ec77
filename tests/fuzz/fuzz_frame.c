/* libFuzzer harness: the frame loader (nn_frame_parse, and with the tiling
 * of large nodes, nn_frame_parse_tiled) on arbitrary bytes. A frame it
 * accepts must hold what nn_frame.h promises; one it refuses must say why in
 * one clean line. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "fuzz_check.h"
#include "nn_frame.h"
#include "nn_node_tiles.h"

static void check_node(const nn_frame *f, int i)
{
    const nn_node *n = &f->nodes[i];
    FUZZ_REQUIRE(n->name && n->name[0], "node %d has no name", i);
    FUZZ_REQUIRE(isfinite(n->size[0]) && isfinite(n->size[1]) && n->size[0] > 0 && n->size[1] > 0,
                 "node %d: size %g x %g", i, n->size[0], n->size[1]);
    FUZZ_REQUIRE(fabs(nn_v3_len(n->u) - 1) < 1e-9 && fabs(nn_v3_len(n->v) - 1) < 1e-9, "node %d: u, v not unit", i);
    FUZZ_REQUIRE(fabs(nn_v3_dot(n->u, n->v)) <= 1e-6, "node %d: u, v not perpendicular", i);
    FUZZ_REQUIRE(isfinite(n->origin.x) && isfinite(n->origin.y) && isfinite(n->origin.z), "node %d: origin", i);
    if (n->partner >= 0) {
        FUZZ_REQUIRE(n->partner < f->nnodes && n->partner != i, "node %d: partner %d", i, n->partner);
        FUZZ_REQUIRE(f->nodes[n->partner].partner == i, "node %d: partner %d is not paired back", i, n->partner);
        FUZZ_REQUIRE(n->primary == (i < n->partner), "node %d: primary flag", i);
    } else {
        FUZZ_REQUIRE(n->primary, "node %d: unpaired but not primary", i);
    }
    FUZZ_REQUIRE(nn_frame_find(f, n->name) == i, "node %d: name '%s' not unique", i, n->name);
}

static void check_frame(const nn_frame *f)
{
    FUZZ_REQUIRE(f->nnodes > 0 && f->name, "an empty frame");
    for (int i = 0; i < f->nnodes; i++) check_node(f, i);
    for (int k = 0; k < f->nseams; k++) {
        const nn_seam *s = &f->seams[k];
        FUZZ_REQUIRE(s->a >= 0 && s->a < s->b && s->b < f->nnodes, "seam %d: nodes %d, %d", k, s->a, s->b);
        FUZZ_REQUIRE(isfinite(s->angle) && s->angle >= 0 && s->angle <= 360, "seam %d: angle %g", k, s->angle);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    nn_error err = {{0}};
    nn_frame *f = nn_frame_parse((const char *)data, size, "fuzz.json", &err);
    if (f) check_frame(f);
    else fuzz_check_message(err.msg, "fuzz.json", 0);
    nn_frame_free(f);
    /* small tiles, so that small inputs are cut too */
    f = nn_frame_parse_tiled((const char *)data, size, "fuzz.json", 16, &err);
    if (f) check_frame(f);
    else fuzz_check_message(err.msg, "fuzz.json", 0);
    nn_frame_free(f);
    return 0;
}
