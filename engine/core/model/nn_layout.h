/* nn_layout: a node's layout as data — grid cells and their sub-panels, with
 * pattern, edge and blocked marks — and its two renderings: the JSON dump
 * (`--dump-layout`) and the SVG drawing (`--layout`, after the paper's Figure
 * 1a/b). Coordinates are node-local. */
#ifndef NN_LAYOUT_H
#define NN_LAYOUT_H

#include <stddef.h>

#include "nn_clip.h"
#include "nn_error.h"
#include "nn_frame.h"
#include "nn_rect.h"

typedef struct nn_layout_panel {
    nn_rect r;
    int blocked;
} nn_layout_panel;

typedef struct nn_layout_cell {
    nn_rect r;
    int pattern, edge;
    int mask;            /* pattern cells: neighbour mask (nn_grid.h directions); else 0 */
    size_t first, count; /* its panels in nn_layout.panels */
} nn_layout_cell;

typedef struct nn_layout {
    int node;            /* index in nn_frame.nodes */
    nn_layout_cell *cells;
    size_t ncells, cap_cells;
    nn_layout_panel *panels;
    size_t npanels, cap_panels;
    double *pipe_pts;    /* the pipes' polylines, s and t per point, one after another */
    size_t npipe_pts, cap_pipe_pts;
    size_t *pipe_end;    /* per pipe: the index in pipe_pts past its last point */
    size_t npipes, cap_pipes;
    /* An outlined node's cells the outline crosses (frame format 2): each
     * one's rectangle, and its piece of the outline as rings of `pieces`
     * (hull_ring_end[k]: one past cell k's last ring). */
    nn_rect *hull_rects;
    int *hull_ring_end;
    size_t nhull, cap_hull;
    nn_poly pieces;
} nn_layout;

nn_layout *nn_layout_new(int node);
void nn_layout_free(nn_layout *l);
/* 0, or -1 when out of memory. A panel belongs to the cell added last. */
int nn_layout_add_cell(nn_layout *l, nn_rect r, int pattern, int edge, int mask);
int nn_layout_add_panel(nn_layout *l, nn_rect r, int blocked);
/* A routed pipe: n points (s, t pairs), drawn in the SVG. 0 or -1. */
int nn_layout_add_pipe(nn_layout *l, const double *pts, size_t n);
/* A cell an outline crosses, with its piece of the outline. 0 or -1. */
int nn_layout_add_hull_cell(nn_layout *l, nn_rect r, const nn_poly *piece);

/* The layout of node `partner`, from one made in the coordinates of its mirror
 * image (the primary): rectangles mapped through the primary's mirror_map into
 * the partner's own coordinates, masks turned with them. NULL when out of memory. */
nn_layout *nn_layout_mirror(const nn_layout *in_primary, const nn_frame *f, int partner);

/* Writes every layout (in frame node order) atomically, like the OBJ writer:
 * {"nurnie_layout": 1, "nodes": [{"name", "origin", "u", "v", "size",
 *  "partner": name-or-null, "cells": [{"rect": [u0, v0, u1, v1], "pattern",
 *  "edge", "class": null-or-{"type", "rotation"}, "panels": [{"rect", "blocked"}]}],
 *  "pipes": [[[s, t], ...], ...]}]}
 * ("pipes": the routed pipes as the SVG draws them, each a polyline of two or
 * more points; [] on a node without any), and for an outlined node also "outline": [ring, ...] (a ring a list of
 * [s, t]; the outer counter-clockwise, holes clockwise) and "hull_cells":
 * [{"rect", "piece": [ring, ...]}], the cells the outline crosses.
 * 0, or -1 with err set. */
int nn_layout_write_json(const char *path, const nn_frame *f, nn_layout *const *layouts, int n, nn_error *err);

/* The drawing: every node to scale, side by side in rows, labelled with its
 * name; cells outlined, pattern cells blue and edge cells red as in Figure 1a,
 * sub-panels outlined as in Figure 1b, blocked panels grey and hatched, and
 * the routed pipes as in Figure 1g; on an outlined node, the cells the
 * outline crosses filled with their piece (green) and the outline and its
 * holes drawn over all. */
int nn_layout_write_svg(const char *path, const nn_frame *f, nn_layout *const *layouts, int n, nn_error *err);

#endif
