/* nn_lpart: the kitbash library seen from Lua — nurnie.part(name),
 * nurnie.parts([tag]), the nurnie.Part userdata and mesh:part(...). */
#ifndef NN_LPART_H
#define NN_LPART_H

#include <lua.h>

#include "nn_part.h"

#define NN_PART_MT "nurnie.Part"

/* Stores kb for this state (it must outlive the state; NULL is an empty
 * library), registers the nurnie.Part metatable, sets nurnie.part and
 * nurnie.parts on the module table at module_index, and adds `part` to the
 * methods of nurnie.Mesh, which must be registered already (nn_open_mesh).
 *
 *   nurnie.part(name) -> Part, or nil, "no kitbash part named 'x' (closest: 'y')"
 *   nurnie.parts([tag]) -> the part names in name order (those with the tag)
 *   mesh:part(part, rect, height [, {base=, material=}])   material "kitbash"
 *   part.name, .tags, .aspect, .footprint, .height, .tops, .vertices, .faces
 *
 * Parts are read-only and shared by every state: the userdata only points. */
void nn_lpart_bind(lua_State *L, int module_index, const nn_kitbash *kb);

#endif
