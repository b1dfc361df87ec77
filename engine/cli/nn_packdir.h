/* nn_packdir: the pack search path as the command line sees it — its folders
 * in order (a style's own folder, --pack folders, $NURNIE_PATH, the built-in
 * rules/) and where each came from, the packs in them (subfolders holding
 * pack.lua, named after the subfolder; the first of a name wins, as `require`
 * finds it), and styles by name: built-in, "PACK.STYLE", or a style some pack
 * provides in its styles/ folder.
 *
 * Only folders and file names are looked at here; what a manifest says is read
 * in the sandbox (scripts/nurnie/packs.lua). */
#ifndef NN_PACKDIR_H
#define NN_PACKDIR_H

#include <stddef.h>

#include "nn_error.h"
#include "nn_strs.h"

#define NN_SEARCH_MAX 64

typedef enum nn_origin { NN_FROM_HERE, NN_FROM_FLAG, NN_FROM_ENV, NN_FROM_BUILTIN } nn_origin;

typedef struct nn_search {
    char *dirs[NN_SEARCH_MAX];
    nn_origin from[NN_SEARCH_MAX];
    int n;
} nn_search;

/* The --pack folders (each must exist: else -1 with err set), the folders of
 * $NURNIE_PATH (':'-separated; missing ones hold nothing), then
 * data_dir/rules. */
int nn_search_init(nn_search *s, const char *data_dir, const char *const *flags, int nflags, nn_error *err);
/* Puts dir first, e.g. the folder of a pack checked where it lies. */
int nn_search_prepend(nn_search *s, const char *dir, nn_origin from, nn_error *err);
void nn_search_free(nn_search *s);
/* "--pack", "NURNIE_PATH", "built-in", "given" (for NN_FROM_HERE). */
const char *nn_origin_name(nn_origin o);

typedef struct nn_pack_dir {
    char *name;    /* the subfolder's name, which is the pack's */
    char *folder;  /* <search folder>/<name> */
    int dir;       /* its search folder's index */
    int hidden_by; /* the index of the entry of the same name that wins, or -1 */
} nn_pack_dir;

typedef struct nn_pack_dirs {
    nn_pack_dir *v;
    int n;
} nn_pack_dirs;

/* Every pack on the path, in search order (by name within a folder). Folders
 * whose name cannot be a pack name are left out and named in `skipped` (may
 * be NULL). 0, or -1 out of memory. */
int nn_pack_dirs_scan(const nn_search *s, nn_pack_dirs *out, nn_strs *skipped, nn_error *err);
void nn_pack_dirs_free(nn_pack_dirs *l);

/* 1 when name is a pack name: 1-63 of A-Z a-z 0-9 _ -. */
int nn_pack_name_ok(const char *name);
/* The folder of pack `name`: the first of dirs holding name/pack.lua. */
int nn_pack_folder(const char *const *dirs, int ndirs, const char *name, char *out, size_t n);

/* The style file STYLE names: a path (it has a '/' or ends in .lua), a
 * built-in style, "PACK.STYLE" (PACK's styles/STYLE.lua), or a style in the
 * styles/ folder of a pack on the path (the first pack that has one). 0, or
 * -1 with err set to a message naming the closest known style. */
int nn_find_style(const char *data_dir, const char *const *dirs, int ndirs, const char *arg, char *out,
                  size_t n, nn_error *err);

/* The names of the *.lua files in folder (no suffix), sorted. -1 out of memory. */
int nn_lua_files(const char *folder, nn_strs *out);

/* Resolves module name "a.b" as the sandbox's require does: the first of dirs
 * with a/b.lua or a/b/init.lua. */
int nn_find_module(const char *const *dirs, int ndirs, const char *name, char *out, size_t n);

/* Every regular file under folder (depth-limited, at most max), appended. */
int nn_files_under(const char *folder, int max, nn_strs *out);

#endif
