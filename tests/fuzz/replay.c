/* Replays a libFuzzer harness's corpus without libFuzzer, so that `make test`
 * runs every harness on every committed input in both of its builds (gcc,
 * plain and ASan + UBSan) and `make fuzz` (clang) is needed only to find new
 * inputs. Linked with one harness (tests/fuzz/fuzz_*.c), it calls the
 * harness's LLVMFuzzerInitialize, if it has one, then LLVMFuzzerTestOneInput
 * once per file, as libFuzzer replays a corpus: the bytes in a buffer of
 * exactly their size, so that a read past the end is one the sanitizers see.
 * A broken rule aborts in the harness (FUZZ_REQUIRE), which fails the test
 * like any crash; the input is named on stderr before it runs.
 *
 *   replay [--min N] FILE|DIR...
 *
 * A DIR's regular files are read in name order (names starting with '.'
 * skipped). Exit 0 when every input ran; 1 when a file cannot be read or
 * fewer than N inputs were found (an emptied or misplaced corpus must not pass
 * as a clean one); 2 on bad usage. */
#include <dirent.h>
#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
/* Weak: not every harness has one. */
int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

static long ran;

/* One input: 0, or -1 when it cannot be read. */
static int run_file(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        fprintf(stderr, "replay: %s: %s\n", path, strerror(errno));
        return -1;
    }
    size_t cap = 4096, n = 0;
    uint8_t *buf = malloc(cap);
    for (size_t got; buf && (got = fread(buf + n, 1, cap - n, fp)) > 0;) {
        n += got;
        if (n == cap) {
            uint8_t *grown = realloc(buf, cap *= 2);
            if (!grown) free(buf);
            buf = grown;
        }
    }
    int bad = !buf || ferror(fp);
    fclose(fp);
    if (bad) {
        fprintf(stderr, "replay: %s: cannot read\n", path);
        free(buf);
        return -1;
    }
    /* exactly n bytes (one for an empty file, which the harness never reads) */
    uint8_t *data = malloc(n ? n : 1);
    if (!data) {
        fprintf(stderr, "replay: %s: out of memory\n", path);
        free(buf);
        return -1;
    }
    memcpy(data, buf, n);
    free(buf);
    fprintf(stderr, "replay: %s (%zu bytes)\n", path, n);
    LLVMFuzzerTestOneInput(data, n);
    free(data);
    ran++;
    return 0;
}

static int by_name(const struct dirent **a, const struct dirent **b)
{
    return strcmp((*a)->d_name, (*b)->d_name);
}

static int run_path(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        fprintf(stderr, "replay: %s: %s\n", path, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) return run_file(path);
    struct dirent **names;
    int n = scandir(path, &names, NULL, by_name);
    if (n < 0) {
        fprintf(stderr, "replay: %s: %s\n", path, strerror(errno));
        return -1;
    }
    int rc = 0;
    for (int i = 0; i < n; i++) {
        char file[4096];
        if (names[i]->d_name[0] != '.' &&
            snprintf(file, sizeof file, "%s/%s", path, names[i]->d_name) < (int)sizeof file &&
            stat(file, &st) == 0 && S_ISREG(st.st_mode) && run_file(file) != 0)
            rc = -1;
        free(names[i]);
    }
    free(names);
    return rc;
}

int main(int argc, char **argv)
{
    long min = 1;
    int first = 1;
    if (argc > 2 && strcmp(argv[1], "--min") == 0) {
        char *end;
        min = strtol(argv[2], &end, 10);
        if (*argv[2] == '\0' || *end != '\0' || min < 0) {
            fprintf(stderr, "replay: --min takes a count, not '%s'\n", argv[2]);
            return 2;
        }
        first = 3;
    }
    if (first >= argc) {
        fprintf(stderr, "usage: %s [--min N] FILE|DIR...\n", argv[0]);
        return 2;
    }
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    int rc = 0;
    for (int i = first; i < argc; i++)
        if (run_path(argv[i]) != 0) rc = 1;
    if (ran < min) {
        fprintf(stderr, "replay: %ld inputs, fewer than the %ld expected\n", ran, min);
        rc = 1;
    }
    printf("replay: %ld inputs ran%s\n", ran, rc ? ", but see above" : ", none broke a rule");
    return rc;
}
