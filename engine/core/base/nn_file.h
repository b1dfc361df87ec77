/* nn_file: atomic output, shared by every writer (OBJ/MTL, layout JSON, SVG).
 *
 * Owns: a temporary file beside the target, so that it is on the same file
 * system and the rename into place is atomic: an O_TMPFILE where the file
 * system has them, which has no name until it is linked in whole, else a
 * random hidden name (O_CREAT|O_EXCL) that nn_signal removes on Ctrl-C; buffered
 * write(2) that keeps the first error and drops the rest, and the rename into
 * place. A failed or abandoned output leaves nothing behind and never touches
 * an existing file. A target that exists and is not a regular file (a device
 * such as /dev/stdout or /dev/null, a FIFO) is written in place instead: there
 * is no file to replace, and a rename would replace the device itself. Errors
 * read "<path>: <strerror>", naming the target.
 *
 * One nn_file per thread; there is no shared state between them. */
#ifndef NN_FILE_H
#define NN_FILE_H

#include <stddef.h>

#include "nn_error.h"

typedef struct nn_file nn_file;

/* Creates the temporary beside `path` (mode 0666 & ~umask, like any output).
 * NULL with err set on failure (an empty path, one ending with '/', a missing
 * directory, ...). */
nn_file *nn_file_open(const char *path, nn_error *err);

/* Buffered output. After a failed write(2) everything is dropped until the
 * error is reported, so callers check once per chunk, not once per line. */
void nn_file_put(nn_file *f, const char *s, size_t n);
void nn_file_puts(nn_file *f, const char *s);
/* Room for n bytes (at most 1 MiB) in the buffer, for a caller formatting in
 * place, followed by nn_file_wrote with what it used. NULL after an error. */
char *nn_file_room(nn_file *f, size_t n);
void nn_file_wrote(nn_file *f, size_t n);
void nn_file_putc(nn_file *f, char c);
/* x with up to `prec` decimals (nn_fmt_fixed). */
void nn_file_fixed(nn_file *f, double x, int prec);

/* 0 while every write so far succeeded, else -1 with err set. */
int nn_file_check(const nn_file *f, nn_error *err);

/* Flushes and closes the temporary, which stays (for writers that install
 * several files together). 0, or -1 with err set; nn_file_abort still needed. */
int nn_file_close(nn_file *f, nn_error *err);

/* Renames the closed temporary onto the target. 0, or -1 with err set. */
int nn_file_install(nn_file *f, nn_error *err);

/* Close + install + free: the usual end. Frees f whatever happens; on failure
 * the temporary is removed. */
int nn_file_commit(nn_file *f, nn_error *err);

/* Closes, removes the temporary unless installed, and frees. NULL is allowed. */
void nn_file_abort(nn_file *f);

const char *nn_file_path(const nn_file *f);

/* A hard link to the existing file `path` under a fresh hidden name beside it,
 * so that a writer replacing several files can put it back. NULL when there is
 * none: *none tells whether `path` did not exist (rather than a link that could
 * not be made, say on a file system without hard links). Free the name. */
char *nn_file_backup(const char *path, int *none);

/* An exclusive lock on the folder `path` is in (flock(2) on the folder
 * itself, so that no lock file is left anywhere), for a writer installing
 * several files that belong together: two runs writing the same outputs then
 * install theirs one after the other, never a mix. The descriptor, or -1 when
 * the folder cannot be locked (the install then goes on without). */
int nn_file_lock_dir(const char *path);
void nn_file_unlock_dir(int fd);

/* write(2) until all n bytes are out, through EINTR: 0, or the errno. */
int nn_file_write_all(int fd, const void *data, size_t n);

/* Sets err to "<path>: <strerror(e)>"; returns -1. */
int nn_file_error(nn_error *err, const char *path, int e);

#endif
