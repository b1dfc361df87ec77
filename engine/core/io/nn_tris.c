#include "nn_tris.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_file.h"

int nn_tris_alloc(nn_tris *t, size_t nverts, size_t ntris, int nmaterials)
{
    memset(t, 0, sizeof *t);
    if (nverts > SIZE_MAX / 12 || ntris > SIZE_MAX / 12) return -1;
    t->pos = malloc(nverts ? 12 * nverts : 1);
    t->tri = malloc(ntris ? 12 * ntris : 1);
    t->mat = malloc(ntris ? 2 * ntris : 1);
    t->rgb = malloc(nmaterials > 0 ? sizeof *t->rgb * (size_t)nmaterials : 1);
    if (!t->pos || !t->tri || !t->mat || !t->rgb) {
        nn_tris_free(t);
        return -1;
    }
    t->nverts = nverts;
    t->ntris = ntris;
    t->nmaterials = nmaterials;
    return 0;
}

void nn_tris_free(nn_tris *t)
{
    for (int i = 0; i < t->nshapes; i++) {
        free(t->shapes[i].pos);
        free(t->shapes[i].tri);
    }
    free(t->shapes);
    free(t->places);
    free(t->pos);
    free(t->tri);
    free(t->mat);
    free(t->rgb);
    memset(t, 0, sizeof *t);
}

static int grow(void *p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap) return 0;
    size_t c = *cap ? *cap : 1024;
    while (c < need) c *= 2;
    void *q = realloc(*(void **)p, c * elem);
    if (!q) return -1;
    *(void **)p = q;
    *cap = c;
    return 0;
}

float *nn_tris_acc_verts(nn_tris_acc *a, size_t n, uint32_t *first)
{
    if (n > UINT32_MAX - a->t.nverts || grow(&a->t.pos, &a->cap_verts, a->t.nverts + n, 12)) return NULL;
    *first = (uint32_t)a->t.nverts;
    a->t.nverts += n;
    return a->t.pos + 3 * (size_t)*first;
}

uint32_t *nn_tris_acc_tris(nn_tris_acc *a, size_t n, uint16_t **mat)
{
    size_t cap = a->cap_tris;
    if (n > UINT32_MAX - a->t.ntris || grow(&a->t.tri, &a->cap_tris, a->t.ntris + n, 12) ||
        grow(&a->t.mat, &cap, a->t.ntris + n, 2))
        return NULL;
    *mat = a->t.mat + a->t.ntris;
    uint32_t *t = a->t.tri + 3 * a->t.ntris;
    a->t.ntris += n;
    return t;
}

int nn_tris_acc_material(nn_tris_acc *a, const char *name, const float rgb[3])
{
    for (int i = 0; i < a->t.nmaterials; i++)
        if (strcmp(a->names[i], name) == 0) return i;
    if (a->t.nmaterials >= UINT16_MAX) return -1;
    if (a->t.nmaterials == a->cap_materials) {
        int cap = a->cap_materials ? 2 * a->cap_materials : 16;
        char **names = realloc(a->names, sizeof *names * (size_t)cap);
        if (names) a->names = names;
        float(*c)[3] = names ? realloc(a->t.rgb, sizeof *c * (size_t)cap) : NULL;
        if (!c) return -1;
        a->t.rgb = c;
        a->cap_materials = cap;
    }
    if (!(a->names[a->t.nmaterials] = strdup(name))) return -1;
    memcpy(a->t.rgb[a->t.nmaterials], rgb, sizeof(float[3]));
    return a->t.nmaterials++;
}

int nn_tris_acc_find_shape(const nn_tris_acc *a, nn_tris_key key)
{
    for (int i = 0; i < a->t.nshapes; i++)
        if (a->keys[i].ptr == key.ptr && a->keys[i].n == key.n) return i;
    return -1;
}

int nn_tris_acc_add_shape(nn_tris_acc *a, nn_tris_key key, nn_tris_shape *sh)
{
    if (a->t.nshapes == a->cap_shapes) {
        int cap = a->cap_shapes ? 2 * a->cap_shapes : 16;
        nn_tris_key *keys = cap < (1 << 24) ? realloc(a->keys, sizeof *keys * (size_t)cap) : NULL;
        if (keys) a->keys = keys;
        nn_tris_shape *s = keys ? realloc(a->t.shapes, sizeof *s * (size_t)cap) : NULL;
        if (!s) {
            free(sh->pos);
            free(sh->tri);
            return -1;
        }
        a->t.shapes = s;
        a->cap_shapes = cap;
    }
    a->keys[a->t.nshapes] = key;
    a->t.shapes[a->t.nshapes] = *sh;
    return a->t.nshapes++;
}

nn_tris_place *nn_tris_acc_place(nn_tris_acc *a)
{
    if (grow(&a->t.places, &a->cap_places, a->t.nplaces + 1, sizeof(nn_tris_place))) return NULL;
    return &a->t.places[a->t.nplaces++];
}

void nn_tris_acc_free(nn_tris_acc *a)
{
    for (int i = 0; i < a->t.nmaterials; i++) free(a->names[i]);
    free(a->names);
    free(a->keys);
    nn_tris_free(&a->t);
    memset(a, 0, sizeof *a);
}

const unsigned char *nn_tris_map(const char *path, size_t *len, nn_error *err)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return nn_file_error(err, path, errno), NULL;
    struct stat st;
    void *p = MAP_FAILED;
    int e = 0;
    if (fstat(fd, &st) != 0) e = errno;
    else if (!S_ISREG(st.st_mode)) e = EISDIR;
    else if (st.st_size == 0) {
        close(fd);
        return nn_error_set(err, "%s: the file is empty", path), NULL;
    } else if ((p = mmap(NULL, (size_t)st.st_size, PROT_READ, MAP_PRIVATE, fd, 0)) == MAP_FAILED) e = errno;
    close(fd);
    if (e) return nn_file_error(err, path, e), NULL;
    *len = (size_t)st.st_size;
    return p;
}

void nn_tris_unmap(const unsigned char *p, size_t len)
{
    if (p) munmap((void *)p, len);
}
