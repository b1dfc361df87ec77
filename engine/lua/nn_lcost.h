/* nn_lcost: the work of the standard library that the step hook cannot see.
 *
 * The hook counts Lua instructions, but one call of a C function can loop for
 * as long as its arguments say: a pattern that backtracks exponentially,
 * string.rep of an empty string 10^15 times, table.move over 10^12 slots, a
 * full collection of a big heap. Here those functions are replaced by ones
 * that charge their work to the step budget first (nn_sandbox_charge), so a
 * script that leans on them still meets --max-steps; a pattern whose bound
 * on its work is beyond any budget is refused outright, with a message.
 *
 * What remains unseen is the VM's own work on long strings (comparing two
 * equal long strings is a memcmp per instruction): bounded by the memory cap
 * per instruction, not by a budget. */
#ifndef NN_LCOST_H
#define NN_LCOST_H

#include <lua.h>

/* The most work (in steps of the pattern matcher) one call of string.find,
 * match, gmatch or gsub may be bounded by; beyond it the call is refused. */
#define NN_PATTERN_BUDGET 1e9

/* Replaces the costly functions of the string, table and utf8 libraries and
 * tonumber in the state's globals (before the string metatable is locked). */
void nn_lcost_install(lua_State *L);

/* An upper bound on the matcher's work for pattern p on subject s, from every
 * start position it may try (one when the pattern is anchored); 0 for a
 * pattern this reader finds malformed (Lua then raises its own error).
 * `literal_caret`: a leading '^' is not an anchor (gmatch). */
double nn_pattern_cost(const char *s, size_t n, const char *p, size_t lp, int literal_caret);

#endif
