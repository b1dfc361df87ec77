/* The bindings that make a userdata owning a C object (a Mesh, a Layout) at
 * the memory cap: whichever allocation the cap refuses — the userdata or the
 * object — nothing is left that only the C frame could free. Every site that
 * makes one (a job's results, nurnie.mesh and nurnie.layout, a baked part)
 * goes through nn_push_new_mesh / nn_push_new_layout, which nurnie.mesh and
 * nurnie.layout drive here. The cap is swept in steps of 8 bytes across one
 * round of the loop, so that it falls on every allocation of a round; under
 * ASan, LeakSanitizer then finds any leak at exit. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_lua.h"
#include "nn_sandbox.h"

static const char SCRIPT[] = "local nurnie, keep = require 'nurnie', {}\n"
                             "for i = 1, 4000 do\n"
                             "  keep[#keep + 1] = nurnie.mesh('m')\n"
                             "  keep[#keep + 1] = nurnie.layout()\n"
                             "end\n";

static int open_nurnie(lua_State *L)
{
    nn_open_nurnie(L);
    return 0;
}

/* A sandbox of `cap` bytes with the nurnie module open, or NULL when the cap
 * does not even hold that. */
static lua_State *state(size_t cap)
{
    nn_sandbox_config cfg = {.max_memory = cap};
    nn_error err;
    lua_State *L = nn_sandbox_new(&cfg, &err);
    if (!L) return NULL;
    lua_pushcfunction(L, open_nurnie);
    if (lua_pcall(L, 0, 0, 0) != LUA_OK) {
        nn_sandbox_close(L);
        return NULL;
    }
    return L;
}

static size_t bytes_used(lua_State *L) { return (size_t)lua_gc(L, LUA_GCCOUNT) * 1024 + (size_t)lua_gc(L, LUA_GCCOUNTB); }

START_TEST(userdata_at_the_cap)
{
    /* How much one round takes, measured under no cap to speak of. */
    lua_State *L = state(64u << 20);
    ck_assert_ptr_nonnull(L);
    size_t before = bytes_used(L);
    ck_assert_int_eq(luaL_loadstring(L, SCRIPT), LUA_OK);
    ck_assert_msg(lua_pcall(L, 0, 0, 0) == LUA_OK, "%s", lua_tostring(L, -1));
    size_t round = (bytes_used(L) - before) / 4000;
    nn_sandbox_close(L);
    ck_assert_uint_gt(round, 16);

    /* Caps from well inside the loop, across two rounds. */
    size_t from = before + 1000 * round;
    int runs = 0;
    for (size_t cap = from; cap < from + 2 * round + 64; cap += 8, runs++) {
        L = state(cap);
        ck_assert_ptr_nonnull(L);
        ck_assert_int_eq(luaL_loadstring(L, SCRIPT), LUA_OK);
        nn_error err = {{0}};
        ck_assert_msg(nn_sandbox_pcall(L, 0, 0, &err, NULL) != LUA_OK, "cap %zu: the loop ran to its end", cap);
        ck_assert_msg(nn_sandbox_limit_hit(L), "cap %zu: '%s' is not the memory cap", cap, err.msg);
        nn_sandbox_close(L);
    }
    ck_assert_int_gt(runs, 8);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sandbox_memory");
    TCase *tc = tcase_create("bindings");
    tcase_add_test(tc, userdata_at_the_cap);
    tcase_set_timeout(tc, 300);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
