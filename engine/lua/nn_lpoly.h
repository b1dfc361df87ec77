/* nn_lpoly: nurnie.Poly, a polygon with holes (nn_clip.h) seen from Lua —
 * what a crossing cell of an outlined node holds of the outline — and the
 * functions on node outlines: nurnie.clip_rect. */
#ifndef NN_LPOLY_H
#define NN_LPOLY_H

#include <lua.h>

#include "nn_clip.h"

#define NN_POLY_MT "nurnie.Poly"

/* Pushes a Poly owning a copy of p; raises when out of memory. */
void nn_push_poly(lua_State *L, const nn_poly *p);
/* The polygon of the Poly at idx, raising when it is not one. */
const nn_poly *nn_check_poly(lua_State *L, int idx);
/* Pushes p's rings as { {s1, t1, s2, t2, ...}, ... } (outer rings
 * counter-clockwise, each followed by its holes): poly:rings() and
 * node:outline() alike. */
void nn_push_poly_rings(lua_State *L, const nn_poly *p);
/* The metatable, and nurnie.clip_rect on the module table at module_index. */
void nn_lpoly_register(lua_State *L, int module_index);

#endif
