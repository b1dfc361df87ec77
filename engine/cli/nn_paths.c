#include "nn_paths.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef NN_SOURCE_DIR
#define NN_SOURCE_DIR ""
#endif
#ifndef NN_DATA_DIR
#define NN_DATA_DIR "/usr/local/share/nurnie"
#endif

static int is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static int holds_scripts(const char *dir)
{
    char probe[PATH_MAX];
    snprintf(probe, sizeof probe, "%s/scripts/nurnie/job.lua", dir);
    return *dir && is_file(probe);
}

static int take(const char *dir, char *out, size_t n)
{
    char real[PATH_MAX];
    if (!dir || !holds_scripts(dir) || !realpath(dir, real)) return 0;
    snprintf(out, n, "%s", real);
    return 1;
}

static int beside_exe(char *out, size_t n)
{
    char exe[PATH_MAX], dir[PATH_MAX + 32];
    ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (len <= 0) return 0;
    exe[len] = '\0';
    char *slash = strrchr(exe, '/');
    if (!slash) return 0;
    *slash = '\0';
    snprintf(dir, sizeof dir, "%s/../share/nurnie", exe);
    return take(dir, out, n);
}

int nn_find_data_dir(char *out, size_t n)
{
    if (take(getenv("NURNIE_HOME"), out, n) || beside_exe(out, n) || take(NN_SOURCE_DIR, out, n) ||
        take(NN_DATA_DIR, out, n))
        return 0;
    return -1;
}

int nn_builtin_style(const char *data_dir, const char *name, char *out, size_t n)
{
    for (const char *p = name; *p; p++)
        if (*p == '/' || *p == '.') return 0;
    snprintf(out, n, "%s/scripts/styles/%s.lua", data_dir, name);
    return is_file(out);
}

int nn_builtin_frame(const char *data_dir, const char *name, char *out, size_t n)
{
    for (const char *p = name; *p; p++)
        if (*p == '/' || *p == '.') return 0;
    snprintf(out, n, "%s/scripts/frames/%s.lua", data_dir, name);
    return *name && is_file(out);
}

int nn_same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}
