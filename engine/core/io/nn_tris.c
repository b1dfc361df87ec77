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
    free(t->pos);
    free(t->tri);
    free(t->mat);
    free(t->rgb);
    memset(t, 0, sizeof *t);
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
