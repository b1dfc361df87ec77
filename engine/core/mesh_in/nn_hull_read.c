/* nn_hull_read: see nn_hull_read.h. */
#include "nn_hull_read.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "nn_file.h"
#include "nn_hull.h"

int nn_hull_kind_of(const char *path)
{
    const char *dot = path ? strrchr(path, '.') : NULL;
    if (!dot || strchr(dot, '/')) return NN_HULL_NOT_MESH;
    if (!strcasecmp(dot, ".obj")) return NN_HULL_OBJ;
    if (!strcasecmp(dot, ".glb")) return NN_HULL_GLB;
    if (!strcasecmp(dot, ".ply")) return NN_HULL_PLY;
    return NN_HULL_NOT_MESH;
}

int nn_hull_is_mesh(const char *path) { return nn_hull_kind_of(path) != NN_HULL_NOT_MESH; }

static int read_whole(const char *path, unsigned char **data, size_t *len, nn_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) return nn_file_error(err, path, errno);
    struct stat st;
    if (fstat(fileno(f), &st) || !S_ISREG(st.st_mode)) {
        fclose(f);
        return nn_error_at(err, path, "", "not a regular file");
    }
    if ((unsigned long long)st.st_size > NN_HULL_MAX_FILE) {
        fclose(f);
        return nn_error_at(err, path, "", "%lld bytes: a mesh file may be at most %zu", (long long)st.st_size,
                           NN_HULL_MAX_FILE);
    }
    size_t n = (size_t)st.st_size;
    unsigned char *buf = malloc(n + 1);
    if (!buf) {
        fclose(f);
        return nn_error_at(err, path, "", "out of memory");
    }
    size_t got = fread(buf, 1, n, f);
    int bad = ferror(f);
    fclose(f);
    if (bad || got != n) {
        free(buf);
        return nn_error_at(err, path, "", "read error");
    }
    buf[n] = 0;
    *data = buf;
    *len = n;
    return 0;
}

int nn_hull_read(const char *path, nn_hull_mesh *m, nn_error *err)
{
    int kind = nn_hull_kind_of(path);
    if (kind == NN_HULL_NOT_MESH) return nn_error_at(err, path, "", "not a mesh file (.obj, .glb or .ply)");
    unsigned char *data = NULL;
    size_t len = 0;
    if (read_whole(path, &data, &len, err)) return -1;
    m->path = path;
    int rc = kind == NN_HULL_OBJ   ? nn_hull_read_obj((const char *)data, len, m, err)
             : kind == NN_HULL_GLB ? nn_hull_read_glb(data, len, m, err)
                                   : nn_hull_read_ply(data, len, m, err);
    free(data);
    if (rc) nn_hull_mesh_free(m);
    return rc;
}
