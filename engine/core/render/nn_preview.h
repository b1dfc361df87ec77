/* nn_preview: a mesh file rendered as nurnie render and --preview show it.
 *
 * Owns: reading the file back through the row of its extension in the format
 * table (an OBJ when it has none), its instances as placements where the row
 * can (a glb), and handing them to the renderer, with the options checked
 * before a big file is read. */
#ifndef NN_PREVIEW_H
#define NN_PREVIEW_H

#include "nn_error.h"
#include "nn_render.h"

/* Renders the mesh file `path` into the PNG `png`. 0, or -1 with err set. */
int nn_preview_file(const char *path, const char *png, const nn_render_opts *o, nn_error *err);

#endif
