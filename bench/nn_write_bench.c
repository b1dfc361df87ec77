/* nn_write_bench: the bare write limit of an output, for bench/node.sh: the
 * bytes of FILE (read into memory first, so none of it is timed) written to
 * OUT through nn_file, in pieces of 64 KiB, as nurnie's writers put their
 * text: the same file layer, with its temporary, buffer, writeback hints and
 * rename, on the same file system, but nothing to generate or format. Prints
 * "BYTES SECONDS"; OUT is removed.
 *
 * usage: nn_write_bench FILE OUT */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "nn_file.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: nn_write_bench FILE OUT\n");
        return 2;
    }
    FILE *in = fopen(argv[1], "rb");
    if (!in) return perror(argv[1]), 1;
    fseek(in, 0, SEEK_END);
    long len = ftell(in);
    rewind(in);
    char *buf = len > 0 ? malloc((size_t)len) : NULL;
    if (!buf || fread(buf, 1, (size_t)len, in) != (size_t)len) return fprintf(stderr, "%s: cannot read\n", argv[1]), 1;
    fclose(in);
    nn_error err = {{0}};
    double t0 = now();
    nn_file *f = nn_file_open(argv[2], &err);
    for (long at = 0; f && at < len; at += 65536) nn_file_put(f, buf + at, (size_t)(len - at < 65536 ? len - at : 65536));
    if (!f || nn_file_commit(f, &err)) return fprintf(stderr, "%s\n", err.msg), 1;
    double s = now() - t0;
    unlink(argv[2]);
    free(buf);
    printf("%ld %.3f\n", len, s);
    return 0;
}
