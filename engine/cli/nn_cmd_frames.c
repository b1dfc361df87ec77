#include "nn_cmd_frames.h"

#include <limits.h>
#include <stdio.h>
#include <string.h>

#include "nn_packdir.h"
#include "nn_paths.h"

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

static const char FRAMES_USAGE[] =
    "usage: nurnie frames\n"
    "Lists the built-in frame generators (scripts/frames/NAME.lua), each with what it\n"
    "makes. Run one by name: nurnie run imperial destroyer --seed 3.\n";

/* The text after "-- KEY: " on the first such line of a generator's header
 * (its comment lines at the top), into out; 0 when it has none. */
static int header_field(const char *path, const char *key, char *out, size_t n)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    char line[512], want[64];
    snprintf(want, sizeof want, "-- %s: ", key);
    int found = 0;
    while (!found && fgets(line, sizeof line, f) && !strncmp(line, "--", 2)) {
        if (strncmp(line, want, strlen(want))) continue;
        snprintf(out, n, "%s", line + strlen(want));
        out[strcspn(out, "\r\n")] = '\0';
        found = 1;
    }
    fclose(f);
    return found;
}

int nn_cmd_frames(int argc, char **argv)
{
    if (argc > 2 && (!strcmp(argv[2], "-h") || !strcmp(argv[2], "--help"))) return fputs(FRAMES_USAGE, stdout), 0;
    if (argc > 2) return fprintf(stderr, "nurnie: frames takes no arguments (see nurnie frames --help)\n"), 2;
    char data[PATH_MAX], folder[PATH_MAX + 16];
    if (nn_find_data_dir(data, sizeof data) != 0)
        return fprintf(stderr, "nurnie: cannot find the engine's scripts (set NURNIE_HOME)\n"), EXIT_INTERNAL;
    snprintf(folder, sizeof folder, "%s/scripts/frames", data);
    nn_strs names = {0};
    if (nn_lua_files(folder, &names) != 0) return fprintf(stderr, "nurnie: out of memory\n"), EXIT_INTERNAL;
    int width = 0;
    for (int i = 0; i < names.n; i++)
        if ((int)strlen(names.v[i]) > width) width = (int)strlen(names.v[i]);
    for (int i = 0; i < names.n; i++) {
        char path[PATH_MAX + 300], what[512];
        snprintf(path, sizeof path, "%s/%s.lua", folder, names.v[i]);
        if (!header_field(path, "description", what, sizeof what)) snprintf(what, sizeof what, "(no description)");
        printf("%-*s  %s\n", width, names.v[i], what);
    }
    nn_strs_free(&names);
    return 0;
}
