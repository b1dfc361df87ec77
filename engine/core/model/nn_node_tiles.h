/* nn_node_tiles: nodes too large for one job, cut into tiles.
 *
 * Owns: the rule that a node with a side longer than `tile` is cut into a
 * grid of equal tiles, as few along each side as keep each tile at most
 * `tile` on a side (a 400 x 40 node at 100: 4 x 1), named "<name>.<i>.<j>"
 * (i along u, j along v, from 0), keeping the node's params and tags. Each
 * tile is a node of its own, so a job of its own: one huge node no longer
 * serialises a run nor holds its whole mesh in memory at once. Equal tiles
 * keep mirror pairs paired. The tiled frame is parsed like any other, so
 * pairing, bisection and seams (flat between tiles) come from nn_frame. */
#ifndef NN_NODE_TILES_H
#define NN_NODE_TILES_H

#include "nn_frame.h"

#define NN_DEFAULT_TILE 128.0
#define NN_MAX_TILES 100000

/* Loads the frame at path, tiled; tile <= 0 never cuts. NULL with err set. */
nn_frame *nn_frame_load_tiled(const char *path, double tile, nn_error *err);

/* The same from memory. */
nn_frame *nn_frame_parse_tiled(const char *text, size_t len, const char *path, double tile, nn_error *err);

#endif
