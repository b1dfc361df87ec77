/* nn_frame_geom: the geometry of a frame once its nodes are read (the steps
 * nn_frame_parse takes after validation; not for other callers).
 *
 * Owns: the length tolerance scaled to the frame, the bisection of nodes the
 * symmetry plane cuts (halves named NODE+x / NODE-x), mirror pairing (each
 * node's partner and the map between their (u, v)), and the seams where
 * nodes meet, with their dihedral angles (paper §3, concave seams). Each
 * returns 0, or -1 with err set naming `path`. */
#ifndef NN_FRAME_GEOM_H
#define NN_FRAME_GEOM_H

#include "nn_error.h"
#include "nn_frame.h"

/* The longest node name, in bytes (a half's name adds two). */
#define NN_FRAME_NAME_MAX 63

double nn_frame_tolerance(const nn_frame *f);
int nn_frame_bisect(nn_frame *f, double tol, const char *path, nn_error *err);
int nn_frame_pair(nn_frame *f, double tol, const char *path, nn_error *err);
int nn_frame_find_seams(nn_frame *f, double tol, const char *path, nn_error *err);

/* Frees what a node owns (nn_frame.c), for a node the bisection drops. */
void nn_frame_node_clear(nn_node *n);

#endif
