/* scratch.h: a scratch directory per test, and small file helpers, for the
 * Check suites of the writers. Header only (static inline functions): include it in
 * one suite file; make_tmpdir and remove_tmpdir are a checked fixture. A suite
 * that uses temps_way defines _GNU_SOURCE first, for O_TMPFILE. */
#ifndef NN_TEST_SCRATCH_H
#define NN_TEST_SCRATCH_H

#include <check.h>
#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char tmpdir[64];

static inline void make_tmpdir(void)
{
    strcpy(tmpdir, "/tmp/nn_check.XXXXXX");
    ck_assert_ptr_nonnull(mkdtemp(tmpdir));
}

static inline void remove_tmpdir(void)
{
    DIR *d = opendir(tmpdir);
    if (!d) return;
    struct dirent *e;
    char p[512];
    while ((e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        snprintf(p, sizeof p, "%s/%s", tmpdir, e->d_name);
        if (remove(p) != 0) rmdir(p);
    }
    closedir(d);
    rmdir(tmpdir);
}

static inline const char *in_tmp(const char *name)
{
    static char p[512]; /* tests only: one path at a time */
    snprintf(p, sizeof p, "%s/%s", tmpdir, name);
    return p;
}

/* Entries whose names start with '.': what the writers' temporaries look like. */
static inline int count_hidden(void)
{
    DIR *d = opendir(tmpdir);
    ck_assert_ptr_nonnull(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (e->d_name[0] == '.' && strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) n++;
    closedir(d);
    return n;
}

/* For a loop test over nn_file's two ways of writing: way 0 named
 * temporaries (NURNIE_NAMED_TEMPS, as on a file system without O_TMPFILE),
 * way 1 the default. Returns the hidden names an output being written shows
 * beside its target: 1 for a named temporary, 0 for an O_TMPFILE (where the
 * scratch directory takes one). */
static inline int temps_way(int way)
{
    if (way == 0) {
        setenv("NURNIE_NAMED_TEMPS", "1", 1);
        return 1;
    }
    unsetenv("NURNIE_NAMED_TEMPS");
#ifdef O_TMPFILE
    int fd = open(tmpdir, O_TMPFILE | O_WRONLY, 0600);
    if (fd >= 0) {
        close(fd);
        return 0;
    }
#endif
    return 1;
}

static inline char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *s = malloc((size_t)n + 1);
    ck_assert_ptr_nonnull(s);
    ck_assert_uint_eq(fread(s, 1, (size_t)n, f), (size_t)n);
    s[n] = '\0';
    fclose(f);
    if (len) *len = (size_t)n;
    return s;
}

static inline void spit(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    ck_assert_int_eq(fclose(f), 0);
}

static inline void assert_file(const char *path, const char *want)
{
    char *got = slurp(path, NULL);
    ck_assert_msg(got != NULL, "%s is gone", path);
    ck_assert_str_eq(got, want);
    free(got);
}

#endif
