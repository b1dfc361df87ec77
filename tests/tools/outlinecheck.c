/* nn_outlinecheck: reads an OBJ nurnie wrote back and checks it against its
 * frame's outlines (frame format version 2), without the engine's writers.
 *
 *   nn_outlinecheck inside FRAME OBJ EPS [TILE]
 *       (With TILE, the frame cut into tiles as `--tile TILE` cuts it.) Every vertex of the object named after an outlined node, seen along
 *       the node's normal, lies inside the node's outline grown by EPS (holes
 *       shrunk by it). Prints "vertices V outside 0 objects N"; the first few
 *       vertices outside, and exit 1, otherwise.
 *   nn_outlinecheck mirror OBJ AXIS AT TOL
 *       The set of vertices is its own mirror image across the plane
 *       AXIS = AT (x, y or z): every vertex has a vertex within TOL at its
 *       image. Prints "vertices V unmatched 0".
 *
 * Exit 0 with the line on stdout, or 1 with the reason on stderr. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_clip.h"
#include "nn_frame.h"
#include "nn_node_tiles.h"
#include "nn_outline.h"

static void die(const char *what, const char *detail)
{
    fprintf(stderr, "nn_outlinecheck: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    exit(1);
}

typedef struct verts {
    double *xyz;
    char **obj; /* per vertex, the object it was written under (shared strings) */
    size_t n, cap;
    char **names; /* every object name read, each once, to free */
    size_t nnames, cap_names;
} verts;

/* Frees what read_obj made: the sanitizer build runs this tool too, and a
 * leak report there fails the test that called it. */
static void verts_free(verts *v)
{
    for (size_t i = 0; i < v->nnames; i++) free(v->names[i]);
    free(v->names);
    free(v->xyz);
    free(v->obj);
}

static char *keep_name(verts *v, const char *name)
{
    if (v->nnames == v->cap_names) {
        v->cap_names = v->cap_names ? 2 * v->cap_names : 64;
        v->names = realloc(v->names, v->cap_names * sizeof *v->names);
        if (!v->names) die("out of memory", NULL);
    }
    char *s = strdup(name);
    if (!s) die("out of memory", NULL);
    return v->names[v->nnames++] = s;
}


static void read_obj(const char *path, verts *v)
{
    FILE *fp = fopen(path, "r");
    if (!fp) die("cannot open", path);
    char line[4096], *obj = keep_name(v, "");
    while (fgets(line, sizeof line, fp)) {
        if (line[0] == 'o' && line[1] == ' ') {
            line[strcspn(line, "\r\n")] = '\0';
            obj = keep_name(v, line + 2);
        } else if (line[0] == 'v' && line[1] == ' ') {
            if (v->n == v->cap) {
                v->cap = v->cap ? 2 * v->cap : 1024;
                v->xyz = realloc(v->xyz, 3 * v->cap * sizeof *v->xyz);
                v->obj = realloc(v->obj, v->cap * sizeof *v->obj);
                if (!v->xyz || !v->obj) die("out of memory", NULL);
            }
            double *p = v->xyz + 3 * v->n;
            if (sscanf(line + 2, "%lf %lf %lf", &p[0], &p[1], &p[2]) != 3) die("a bad vertex line", line);
            v->obj[v->n++] = obj;
        }
    }
    fclose(fp);
}

static int inside(const char *frame_path, const char *obj_path, double eps, double tile)
{
    nn_error err = {{0}};
    nn_frame *f = nn_frame_load_tiled(frame_path, tile, &err);
    if (!f) die(err.msg, NULL);
    verts v = {0};
    read_obj(obj_path, &v);
    nn_poly *grown = calloc((size_t)f->nnodes, sizeof *grown);
    size_t outside = 0, checked = 0;
    int objects = 0;
    const char *last = NULL;
    for (int i = 0; i < f->nnodes; i++)
        if (f->nodes[i].outline && nn_clip_offset(f->nodes[i].outline, eps, 0, &grown[i])) die("offset failed", NULL);
    for (size_t k = 0; k < v.n; k++) {
        int i = nn_frame_find(f, v.obj[k]);
        if (i < 0 || !f->nodes[i].outline) continue;
        if (v.obj[k] != last) objects++, last = v.obj[k];
        const nn_node *n = &f->nodes[i];
        nn_vec3 d = nn_v3_sub(nn_v3(v.xyz[3 * k], v.xyz[3 * k + 1], v.xyz[3 * k + 2]), n->origin);
        double s = nn_v3_dot(d, n->u), t = nn_v3_dot(d, n->v);
        checked++;
        if (nn_outline_contains(&grown[i], s, t)) continue;
        if (outside++ < 5)
            fprintf(stderr, "nn_outlinecheck: %s: vertex %zu (%g, %g, %g) is at (s, t) = (%g, %g), outside the outline\n",
                    v.obj[k], k + 1, v.xyz[3 * k], v.xyz[3 * k + 1], v.xyz[3 * k + 2], s, t);
    }
    printf("vertices %zu outside %zu objects %d\n", checked, outside, objects);
    for (int i = 0; i < f->nnodes; i++) nn_poly_free(&grown[i]);
    free(grown);
    verts_free(&v);
    nn_frame_free(f);
    return outside ? 1 : 0;
}

typedef struct keyed {
    double key;
    size_t index;
} keyed;

static int keyed_cmp(const void *pa, const void *pb)
{
    const keyed *a = pa, *b = pb;
    return (a->key > b->key) - (a->key < b->key);
}

static double sort_key(const double *p) { return 0.4472135955 * p[0] + 0.5477225575 * p[1] + 0.7071067812 * p[2]; }

static int mirror(const char *obj_path, int axis, double at, double tol)
{
    verts v = {0};
    read_obj(obj_path, &v);
    keyed *k = malloc((v.n + 1) * sizeof *k);
    for (size_t i = 0; i < v.n; i++) k[i] = (keyed){sort_key(v.xyz + 3 * i), i};
    qsort(k, v.n, sizeof *k, keyed_cmp);
    size_t unmatched = 0;
    for (size_t i = 0; i < v.n; i++) {
        double m[3] = {v.xyz[3 * i], v.xyz[3 * i + 1], v.xyz[3 * i + 2]};
        m[axis] = 2 * at - m[axis];
        double key = sort_key(m);
        size_t lo = 0, hi = v.n;
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (k[mid].key < key - 2 * tol) lo = mid + 1;
            else hi = mid;
        }
        int found = 0;
        for (size_t j = lo; j < v.n && k[j].key <= key + 2 * tol && !found; j++) {
            const double *q = v.xyz + 3 * k[j].index;
            found = fabs(q[0] - m[0]) <= tol && fabs(q[1] - m[1]) <= tol && fabs(q[2] - m[2]) <= tol;
        }
        if (!found && unmatched++ < 5)
            fprintf(stderr, "nn_outlinecheck: vertex %zu (%g, %g, %g) of %s has no mirror image\n", i + 1, v.xyz[3 * i],
                    v.xyz[3 * i + 1], v.xyz[3 * i + 2], v.obj[i]);
    }
    printf("vertices %zu unmatched %zu\n", v.n, unmatched);
    free(k);
    verts_free(&v);
    return unmatched ? 1 : 0;
}

int main(int argc, char **argv)
{
    if ((argc == 5 || argc == 6) && !strcmp(argv[1], "inside"))
        return inside(argv[2], argv[3], atof(argv[4]), argc == 6 ? atof(argv[5]) : 0);
    if (argc == 6 && !strcmp(argv[1], "mirror")) {
        int axis = argv[3][0] - 'x';
        if (axis < 0 || axis > 2 || argv[3][1]) die("the axis is x, y or z", argv[3]);
        return mirror(argv[2], axis, atof(argv[4]), atof(argv[5]));
    }
    fprintf(stderr, "usage: nn_outlinecheck inside FRAME OBJ EPS [TILE] | mirror OBJ AXIS AT TOL\n");
    return 1;
}
