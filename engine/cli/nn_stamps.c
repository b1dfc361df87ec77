#include "nn_stamps.h"

#include <string.h>
#include <sys/stat.h>

nn_stamp nn_stamp_of(const char *path)
{
    nn_stamp s;
    struct stat st;
    memset(&s, 0, sizeof s);
    if (stat(path, &st) != 0) return s;
    s.exists = 1;
    s.dev = st.st_dev;
    s.ino = st.st_ino;
    s.size = st.st_size;
    s.mtime = st.st_mtim;
    return s;
}

static int same(const nn_stamp *a, const nn_stamp *b)
{
    return a->exists == b->exists && a->dev == b->dev && a->ino == b->ino && a->size == b->size &&
           a->mtime.tv_sec == b->mtime.tv_sec && a->mtime.tv_nsec == b->mtime.tv_nsec;
}

void nn_stamps_take(const nn_strs *files, nn_stamp *out)
{
    for (int i = 0; i < files->n; i++) out[i] = nn_stamp_of(files->v[i]);
}

int nn_stamps_changed(const nn_strs *files, nn_stamp *was)
{
    int first = -1;
    for (int i = 0; i < files->n; i++) {
        nn_stamp now = nn_stamp_of(files->v[i]);
        if (!same(&now, &was[i])) {
            if (first < 0) first = i;
            was[i] = now;
        }
    }
    return first;
}
