/* nn_chunks: a file loaded through the cache is the chunk a text load gives
 * (same results, same file and lines in errors, same _ENV); every failure
 * gives nn_sandbox_loadfile's message and is not cached; a binary chunk in a
 * file is still refused; threads share one cache; the compile's memory is
 * capped. */
#include <check.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lualib.h>

#include "nn_chunks.h"
#include "nn_sandbox.h"
#include "scratch.h"

static void write_file(const char *path, const char *text, size_t n)
{
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    ck_assert_uint_eq(fwrite(text, 1, n, f), n);
    fclose(f);
}

static void write_text(const char *path, const char *text) { write_file(path, text, strlen(text)); }

static lua_State *state(nn_chunks *c, size_t max_memory)
{
    nn_sandbox_config cfg = {.max_memory = max_memory, .chunks = c};
    nn_error err;
    lua_State *L = nn_sandbox_new(&cfg, &err);
    ck_assert_ptr_nonnull(L);
    return L;
}

/* Loads path in a fresh state and runs it; the status and what it returned
 * (or the message) into out. */
static int load_run(nn_chunks *c, const char *path, char *out, size_t n)
{
    lua_State *L = state(c, 0);
    int status = nn_sandbox_loadfile(L, path);
    if (status == LUA_OK) status = lua_pcall(L, 0, 1, 0);
    snprintf(out, n, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "(not a string)");
    nn_sandbox_close(L);
    return status;
}

static const char *const MODULE = "local function f(n)\n"
                                  "  if n < 0 then error('negative') end\n"
                                  "  return n * 2\n"
                                  "end\n"
                                  "x = 1\n"
                                  "local ok, msg = pcall(f, -1)\n"
                                  "return string.format('%d %s %s %s', f(21), tostring(_ENV == _G), msg,\n"
                                  "  tostring(select(2, pcall(error, 'e', 1))))\n";

START_TEST(test_same_results)
{
    const char *path = in_tmp("m.lua");
    char p[512];
    snprintf(p, sizeof p, "%s", path);
    write_text(p, MODULE);
    char text[256], cached[256], again[256];
    ck_assert_int_eq(load_run(NULL, p, text, sizeof text), LUA_OK);
    nn_chunks *c = nn_chunks_new(0);
    ck_assert_int_eq(load_run(c, p, cached, sizeof cached), LUA_OK);
    ck_assert_int_eq(load_run(c, p, again, sizeof again), LUA_OK);
    ck_assert_str_eq(cached, text);
    ck_assert_str_eq(again, text);
    ck_assert_ptr_nonnull(strstr(text, "42 true "));
    ck_assert_ptr_nonnull(strstr(text, "m.lua:2: negative")); /* debug info kept */
    nn_chunks_free(c);
}
END_TEST

/* Within a run every job sees the code the first load compiled. */
START_TEST(test_compiled_once)
{
    char p[512], out[256];
    snprintf(p, sizeof p, "%s", in_tmp("v.lua"));
    write_text(p, "return 'one'\n");
    nn_chunks *c = nn_chunks_new(0);
    ck_assert_int_eq(load_run(c, p, out, sizeof out), LUA_OK);
    write_text(p, "return 'two'\n");
    ck_assert_int_eq(load_run(c, p, out, sizeof out), LUA_OK);
    ck_assert_str_eq(out, "one");
    nn_chunks_free(c);
    c = nn_chunks_new(0); /* a new run */
    ck_assert_int_eq(load_run(c, p, out, sizeof out), LUA_OK);
    ck_assert_str_eq(out, "two");
    nn_chunks_free(c);
}
END_TEST

/* A failure: the text path's status and message, and nothing cached. */
static void same_failure(const char *p)
{
    char text[512], cached[512];
    int want = load_run(NULL, p, text, sizeof text);
    ck_assert_int_ne(want, LUA_OK);
    nn_chunks *c = nn_chunks_new(0);
    ck_assert_int_eq(load_run(c, p, cached, sizeof cached), want);
    ck_assert_str_eq(cached, text);
    write_text(p, "return 'fixed'\n");
    ck_assert_int_eq(load_run(c, p, cached, sizeof cached), LUA_OK);
    ck_assert_str_eq(cached, "fixed");
    nn_chunks_free(c);
}

START_TEST(test_syntax_error)
{
    char p[512];
    snprintf(p, sizeof p, "%s", in_tmp("bad.lua"));
    write_text(p, "local t = {\n  1,\nend\n");
    same_failure(p);
}
END_TEST

START_TEST(test_missing_file)
{
    char p[512], text[512], cached[512];
    snprintf(p, sizeof p, "%s", in_tmp("nothere.lua"));
    int want = load_run(NULL, p, text, sizeof text);
    ck_assert_int_eq(want, LUA_ERRFILE);
    nn_chunks *c = nn_chunks_new(0);
    ck_assert_int_eq(load_run(c, p, cached, sizeof cached), want);
    ck_assert_str_eq(cached, text);
    nn_chunks_free(c);
}
END_TEST

static int dump_writer(lua_State *L, const void *p, size_t sz, void *ud)
{
    (void)L;
    return fwrite(p, 1, sz, ud) != sz;
}

START_TEST(test_binary_refused)
{
    char p[512];
    snprintf(p, sizeof p, "%s", in_tmp("bin.lua"));
    lua_State *L = luaL_newstate();
    ck_assert_int_eq(luaL_loadstring(L, "return 'pwned'"), LUA_OK);
    FILE *f = fopen(p, "wb");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(lua_dump(L, dump_writer, f, 0), 0);
    fclose(f);
    lua_close(L);
    char text[512];
    ck_assert_int_eq(load_run(NULL, p, text, sizeof text), LUA_ERRSYNTAX);
    ck_assert_ptr_nonnull(strstr(text, "attempt to load a binary chunk"));
    same_failure(p);
}
END_TEST

enum { THREADS = 4, LOADS = 25 };

typedef struct shared {
    nn_chunks *c;
    const char *path;
    int bad;
} shared;

static void *loader(void *arg)
{
    shared *s = arg;
    for (int i = 0; i < LOADS; i++) {
        char out[256];
        if (load_run(s->c, s->path, out, sizeof out) != LUA_OK || !strstr(out, "42 true ")) s->bad = 1;
    }
    return NULL;
}

START_TEST(test_threads)
{
    char p[512];
    snprintf(p, sizeof p, "%s", in_tmp("t.lua"));
    write_text(p, MODULE);
    nn_chunks *c = nn_chunks_new(0);
    pthread_t t[THREADS];
    shared s[THREADS];
    for (int i = 0; i < THREADS; i++) {
        s[i] = (shared){c, p, 0};
        ck_assert_int_eq(pthread_create(&t[i], NULL, loader, &s[i]), 0);
    }
    for (int i = 0; i < THREADS; i++) {
        pthread_join(t[i], NULL);
        ck_assert_int_eq(s[i].bad, 0);
    }
    nn_chunks_free(c);
}
END_TEST

/* A source too big for the cap does not compile in the cache's state: it is
 * left to L (here allowed more), so it is not cached and an edit shows. */
START_TEST(test_max_memory)
{
    char p[512], out[256];
    snprintf(p, sizeof p, "%s", in_tmp("huge.lua"));
    size_t n = 4u << 20;
    char *src = malloc(n + 64);
    ck_assert_ptr_nonnull(src);
    size_t k = (size_t)sprintf(src, "local s = '");
    memset(src + k, 'a', n);
    k += n;
    k += (size_t)sprintf(src + k, "'\nreturn 'big'\n");
    write_file(p, src, k);
    free(src);
    nn_chunks *c = nn_chunks_new(1u << 20);
    ck_assert_int_eq(load_run(c, p, out, sizeof out), LUA_OK);
    ck_assert_str_eq(out, "big");
    write_text(p, "return 'small'\n");
    ck_assert_int_eq(load_run(c, p, out, sizeof out), LUA_OK);
    ck_assert_str_eq(out, "small");
    nn_chunks_free(c);
}
END_TEST

static Suite *chunks_suite(void)
{
    Suite *s = suite_create("chunks");
    TCase *tc = tcase_create("chunks");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_same_results);
    tcase_add_test(tc, test_compiled_once);
    tcase_add_test(tc, test_syntax_error);
    tcase_add_test(tc, test_missing_file);
    tcase_add_test(tc, test_binary_refused);
    tcase_add_test(tc, test_threads);
    tcase_add_test(tc, test_max_memory);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(chunks_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
