/* nn_stamps: a file's identity and last change as stat(2) tells them (device,
 * inode, size, modification time), and lists of them: how --watch (nn_watch)
 * and the studio (nn_serve) see that a style, a pack or a frame was saved,
 * whether the editor wrote it in place or renamed a new file over it. */
#ifndef NN_STAMPS_H
#define NN_STAMPS_H

#include <sys/types.h>
#include <time.h>

#include "nn_strs.h"

typedef struct nn_stamp {
    int exists; /* 0: the file was not there (every other field 0) */
    dev_t dev;
    ino_t ino;
    off_t size;
    struct timespec mtime;
} nn_stamp;

nn_stamp nn_stamp_of(const char *path);

/* Every file's stamp, files->n of them, into out. */
void nn_stamps_take(const nn_strs *files, nn_stamp *out);

/* The first file whose stamp differs from was[i], or -1; was is brought up to
 * date for every file that changed. */
int nn_stamps_changed(const nn_strs *files, nn_stamp *was);

#endif
