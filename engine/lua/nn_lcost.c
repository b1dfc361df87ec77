#include "nn_lcost.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_sandbox.h"

/* ---- a reader of Lua patterns (the syntax of the manual, §6.4.1) ---------- */

typedef unsigned char uchar;

enum { ITEM_SINGLE, ITEM_LINEAR, ITEM_FIXED, ITEM_CAPTURE, ITEM_BAD };

/* One pattern item: a single-character class [cls, cls_end) with its
 * quantifier, an item of fixed cost that may fail (%f, '$'), a capture's
 * bracket (which never fails), or one that scans the subject once (%b, a
 * back-reference). */
typedef struct item {
    int kind;
    const char *cls, *cls_end;
    char quant; /* '*', '+', '-', '?' or 0 */
} item;

static int class_match(int c, int cl)
{
    int r;
    switch (tolower(cl)) {
    case 'a': r = isalpha(c); break;
    case 'c': r = iscntrl(c); break;
    case 'd': r = isdigit(c); break;
    case 'g': r = isgraph(c); break;
    case 'l': r = islower(c); break;
    case 'p': r = ispunct(c); break;
    case 's': r = isspace(c); break;
    case 'u': r = isupper(c); break;
    case 'w': r = isalnum(c); break;
    case 'x': r = isxdigit(c); break;
    default: return cl == c;
    }
    return isupper(cl) ? !r : r != 0;
}

/* [set]: p at '[', close at its ']'. */
static int set_match(int c, const char *p, const char *close)
{
    int neg = 0;
    if (*++p == '^') neg = 1, p++;
    for (; p < close; p++) {
        if (*p == '%' && p + 1 < close) {
            if (class_match(c, (uchar)*++p)) return !neg;
        } else if (p + 2 < close && p[1] == '-') {
            if ((uchar)p[0] <= c && c <= (uchar)p[2]) return !neg;
            p += 2;
        } else if ((uchar)*p == c) {
            return !neg;
        }
    }
    return neg;
}

static int single_match(int c, const item *it)
{
    switch (*it->cls) {
    case '.': return 1;
    case '%': return class_match(c, (uchar)it->cls[1]);
    case '[': return set_match(c, it->cls, it->cls_end - 1);
    default: return (uchar)*it->cls == c;
    }
}

/* The end of the single-character class at p, or NULL when it is malformed. */
static const char *class_end(const char *p, const char *end)
{
    if (*p == '%') return p + 1 < end ? p + 2 : NULL;
    if (*p != '[') return p + 1;
    if (++p < end && *p == '^') p++;
    do {
        if (p >= end) return NULL;
        if (*p++ == '%') {
            if (p >= end) return NULL;
            p++;
        }
    } while (p < end && *p != ']');
    return p < end ? p + 1 : NULL;
}

/* The item at *p, which it moves past. */
static item next_item(const char **p, const char *end)
{
    item it = {ITEM_FIXED, NULL, NULL, 0};
    const char *q = *p;
    if (*q == '(' || *q == ')') {
        it.kind = ITEM_CAPTURE;
        *p = q + (*q == '(' && q + 1 < end && q[1] == ')' ? 2 : 1);
        return it;
    }
    if (*q == '$' && q + 1 == end) {
        *p = end;
        return it;
    }
    if (*q == '%' && q + 1 < end && (q[1] == 'b' || q[1] == 'f' || isdigit((uchar)q[1]))) {
        if (q[1] == 'b') {
            it.kind = q + 3 < end ? ITEM_LINEAR : ITEM_BAD;
            *p = q + 4;
        } else if (q[1] == 'f') {
            const char *e = q + 2 < end && q[2] == '[' ? class_end(q + 2, end) : NULL;
            it.kind = e ? ITEM_FIXED : ITEM_BAD;
            *p = e ? e : end;
        } else {
            it.kind = ITEM_LINEAR;
            *p = q + 2;
        }
        return it;
    }
    const char *e = class_end(q, end);
    if (!e) {
        it.kind = ITEM_BAD;
        *p = end;
        return it;
    }
    it.kind = ITEM_SINGLE;
    it.cls = q;
    it.cls_end = e;
    if (e < end && strchr("*+-?", *e) && *e) it.quant = *e++;
    *p = e;
    return it;
}

/* An item that may fail; the others (x*, x-, x?, a capture's brackets)
 * always match, possibly the empty string. */
static int may_fail(const item *it)
{
    return it->kind != ITEM_CAPTURE && !(it->kind == ITEM_SINGLE && it->quant && it->quant != '+');
}

static double longest_run(const char *s, size_t n, const item *it)
{
    size_t best = 0, run = 0;
    for (size_t i = 0; i < n; i++) {
        run = single_match((uchar)s[i], it) ? run + 1 : 0;
        if (run > best) best = run;
    }
    return (double)best;
}

/* The work of matching from one start is C(first item), where C(rest) is 1
 * at the end and each item adds to it as the matcher recurses: a plain item
 * C = 1 + C'; x* tries each of up to r + 1 counts after counting r,
 * C = r + (r + 1) C'; x- extends one at a time, C = (r + 1)(1 + C'); x?
 * C = 1 + 2 C'. When nothing after an item can fail, its first try succeeds
 * and it adds only its own scan. Each item is an affine map of C', composed
 * front to back: total = A + B * 1. */
double nn_pattern_cost(const char *s, size_t n, const char *p, size_t lp, int literal_caret)
{
    const char *end = p + lp;
    int anchored = !literal_caret && lp > 0 && *p == '^';
    if (anchored) p++;
    double starts = anchored ? 1 : (double)n + 1;
    long nitems = 0, last_fail = -1;
    for (const char *q = p; q < end; nitems++) {
        item it = next_item(&q, end);
        if (it.kind == ITEM_BAD) return 0;
        if (may_fail(&it)) last_fail = nitems;
    }
    if (starts * (double)(nitems + 1) > NN_PATTERN_BUDGET) return starts * (double)(nitems + 1);
    double a_sum = 0, b_prod = 1;
    long k = 0;
    for (const char *q = p; q < end && b_prod * starts <= NN_PATTERN_BUDGET; k++) {
        item it = next_item(&q, end);
        int tail_free = k >= last_fail;
        double a = 1, b = 1;
        if (it.kind == ITEM_LINEAR) {
            a = (double)n + 1;
        } else if (it.kind == ITEM_SINGLE && it.quant) {
            double r = it.quant == '?' ? 1 : longest_run(s, n, &it);
            a_sum += b_prod * r; /* the scan that counts the run */
            if (it.quant == '?') a = 1, b = tail_free ? 1 : 2;
            else if (it.quant == '-') a = tail_free ? 1 : r + 1, b = tail_free ? 1 : r + 1;
            else a = 0, b = tail_free ? 1 : r + 1;
        }
        a_sum += b_prod * a;
        b_prod *= b;
    }
    return starts * (a_sum + b_prod);
}

/* ---- the replacements ---------------------------------------------------- */

/* Calls the original function (upvalue 1) with the arguments as they are. */
static int call_original(lua_State *L)
{
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
    return lua_gettop(L);
}

static void charge(lua_State *L, double steps)
{
    nn_sandbox_charge(L, steps >= 1e18 ? (uint64_t)1e18 : steps > 0 ? (uint64_t)steps : 0);
}

/* What string.find does without the matcher: a plain search. */
static int no_specials(const char *p, size_t lp)
{
    for (size_t i = 0; i < lp; i++)
        if (strchr("^$*+?.([%-", p[i]) && p[i]) return 0;
    return 1;
}

static int guard_pattern(lua_State *L, const char *name, int literal_caret, int plain_ok)
{
    size_t n, lp;
    const char *s = luaL_checklstring(L, 1, &n);
    const char *p = luaL_checklstring(L, 2, &lp);
    double cost;
    if (plain_ok && (lua_toboolean(L, 4) || no_specials(p, lp)))
        cost = ((double)n + 1) * ((double)lp + 1) / NN_SANDBOX_BYTES_PER_STEP;
    else
        cost = nn_pattern_cost(s, n, p, lp, literal_caret);
    if (cost > NN_PATTERN_BUDGET) {
        char msg[256]; /* lua_pushfstring knows no %g */
        snprintf(msg, sizeof msg, "string.%s: on a string of %zu bytes this pattern could take more than %.3g "
                 "steps (its repeated items can backtrack; simplify the pattern, or match a shorter string)",
                 name, n, NN_PATTERN_BUDGET);
        return luaL_error(L, "%s", msg);
    }
    /* the bound is pessimistic; a share of it pays for the typical case */
    charge(L, cost / 8);
    return call_original(L);
}

static int cost_find(lua_State *L) { return guard_pattern(L, "find", 0, 1); }
static int cost_match(lua_State *L) { return guard_pattern(L, "match", 0, 0); }
static int cost_gmatch(lua_State *L) { return guard_pattern(L, "gmatch", 1, 0); }
/* ---- calls from C into the script ---------------------------------------- */

/* A call of a Lua function from C (a comparator, a gsub callback), a
 * coroutine switch, a protected call or a raised error takes tens to hundreds
 * of instructions' time that the count hook never sees: each is charged a
 * number of steps, set so that a loop of nothing else meets the step limit
 * about as soon as `while true do end` does (bench/hostile.sh).
 * Deterministic, unlike a charge by the clock. */
#define STEPS_PER_CALLBACK 32
#define STEPS_PER_SWITCH 64
#define STEPS_PER_PCALL 96
#define STEPS_PER_ERROR 128

/* The callback (upvalue 1), charged per call. */
static int charged_callback(lua_State *L)
{
    charge(L, STEPS_PER_CALLBACK);
    return call_original(L);
}

/* Argument i, when it is a function, replaced by charged_callback over it. */
static void charge_callback(lua_State *L, int i)
{
    if (lua_type(L, i) != LUA_TFUNCTION) return;
    lua_pushvalue(L, i);
    lua_pushcclosure(L, charged_callback, 1);
    lua_replace(L, i);
}

static int cost_gsub(lua_State *L)
{
    charge_callback(L, 3);
    return guard_pattern(L, "gsub", 0, 0);
}

static int cost_resume(lua_State *L)
{
    charge(L, STEPS_PER_SWITCH);
    return call_original(L);
}

/* coroutine.wrap's function, charged per switch like resume. */
static int cost_wrapped(lua_State *L)
{
    charge(L, STEPS_PER_SWITCH);
    return call_original(L);
}

static int cost_wrap(lua_State *L)
{
    call_original(L);
    lua_pushcclosure(L, cost_wrapped, 1);
    return 1;
}

/* The original error sees this function as its caller: a level above 0 is
 * one more, so that the position it adds is still the script's. */
static int cost_error(lua_State *L)
{
    charge(L, STEPS_PER_ERROR);
    lua_Integer level = luaL_optinteger(L, 2, 1);
    lua_settop(L, 1);
    lua_pushinteger(L, level > 0 ? level + 1 : level);
    return call_original(L);
}

/* pcall and xpcall are written anew rather than wrapped, so that a coroutine
 * may still yield inside them (a continuation, as the originals have). */
static int finish_pcall(lua_State *L, int status, lua_KContext extra)
{
    if (status != LUA_OK && status != LUA_YIELD) {
        lua_pushboolean(L, 0);
        lua_pushvalue(L, -2);
        return 2;
    }
    return lua_gettop(L) - (int)extra;
}

static int cost_pcall(lua_State *L)
{
    charge(L, STEPS_PER_PCALL);
    luaL_checkany(L, 1);
    lua_pushboolean(L, 1); /* the first result, when all goes well */
    lua_insert(L, 1);
    return finish_pcall(L, lua_pcallk(L, lua_gettop(L) - 2, LUA_MULTRET, 0, 0, finish_pcall), 0);
}

/* xpcall(f, handler, ...): the handler goes below the call, at index 2 once
 * the leading true is in place. */
static int cost_xpcall(lua_State *L)
{
    charge(L, STEPS_PER_PCALL);
    int n = lua_gettop(L);
    luaL_checktype(L, 2, LUA_TFUNCTION);
    lua_pushboolean(L, 1);
    lua_pushvalue(L, 1);
    lua_rotate(L, 3, 2); /* true, f after the handler: handler, true, f, args */
    return finish_pcall(L, lua_pcallk(L, n - 2, LUA_MULTRET, 2, 2, finish_pcall), 2);
}

/* rep of an empty string loops n times without allocating anything. */
static int cost_rep(lua_State *L)
{
    size_t l, lsep = 0;
    luaL_checklstring(L, 1, &l);
    lua_Integer n = luaL_checkinteger(L, 2);
    luaL_optlstring(L, 3, "", &lsep);
    if (n > 0 && l + lsep == 0) charge(L, (double)n / 16);
    return call_original(L);
}

/* Functions whose work follows the length of their string arguments. */
static int cost_by_bytes(lua_State *L)
{
    double bytes = 0;
    for (int i = 1; i <= lua_gettop(L); i++)
        if (lua_type(L, i) == LUA_TSTRING) bytes += (double)lua_rawlen(L, i);
    charge(L, bytes / NN_SANDBOX_BYTES_PER_STEP);
    return call_original(L);
}

/* ---- table: the loops over elements, one step per element ---------------- */

static lua_Integer check_len(lua_State *L, int t)
{
    luaL_checktype(L, t, LUA_TTABLE);
    return luaL_len(L, t);
}

/* table.insert(t, [pos,] value) */
static int cost_insert(lua_State *L)
{
    lua_Integer e = check_len(L, 1) + 1, pos;
    switch (lua_gettop(L)) {
    case 2:
        pos = e;
        break;
    case 3:
        pos = luaL_checkinteger(L, 2);
        luaL_argcheck(L, (lua_Unsigned)pos - 1u < (lua_Unsigned)e, 2, "position out of bounds");
        charge(L, (double)(e - pos));
        for (lua_Integer i = e; i > pos; i--) {
            lua_geti(L, 1, i - 1);
            lua_seti(L, 1, i);
        }
        break;
    default:
        return luaL_error(L, "wrong number of arguments to 'insert'");
    }
    lua_seti(L, 1, pos);
    return 0;
}

/* table.remove(t [, pos]) */
static int cost_remove(lua_State *L)
{
    lua_Integer size = check_len(L, 1);
    lua_Integer pos = luaL_optinteger(L, 2, size);
    if (pos != size)
        luaL_argcheck(L, (lua_Unsigned)pos - 1u <= (lua_Unsigned)size, 2, "position out of bounds");
    lua_geti(L, 1, pos);
    if (pos < size) charge(L, (double)(size - pos));
    for (; pos < size; pos++) {
        lua_geti(L, 1, pos + 1);
        lua_seti(L, 1, pos);
    }
    lua_pushnil(L);
    lua_seti(L, 1, pos);
    return 1;
}

/* table.move(a1, f, e, t [, a2]) */
static int cost_move(lua_State *L)
{
    lua_Integer f = luaL_checkinteger(L, 2), e = luaL_checkinteger(L, 3), t = luaL_checkinteger(L, 4);
    int dest = lua_isnoneornil(L, 5) ? 1 : 5;
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checktype(L, dest, LUA_TTABLE);
    if (e >= f) {
        luaL_argcheck(L, f > 0 || e < LUA_MAXINTEGER + f, 3, "too many elements to move");
        lua_Integer n = e - f;
        luaL_argcheck(L, t <= LUA_MAXINTEGER - n, 4, "destination wrap around");
        charge(L, (double)n + 1);
        int forward = t > e || t <= f || (dest != 1 && !lua_compare(L, 1, dest, LUA_OPEQ));
        for (lua_Integer i = 0; i <= n; i++) {
            lua_Integer k = forward ? i : n - i;
            lua_geti(L, 1, f + k);
            lua_seti(L, dest, t + k);
        }
    }
    lua_pushvalue(L, dest);
    return 1;
}

/* table.concat(t [, sep [, i [, j]]]) and table.unpack(t [, i [, j]]): as
 * many elements as i..j says. */
static int cost_range(lua_State *L, int first_arg)
{
    lua_Integer i = luaL_optinteger(L, first_arg, 1);
    lua_Integer j = lua_isnoneornil(L, first_arg + 1) ? luaL_len(L, 1) : luaL_checkinteger(L, first_arg + 1);
    if (j >= i) charge(L, (double)j - (double)i + 1);
    return call_original(L);
}

static int cost_concat(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    return cost_range(L, 3);
}

static int cost_unpack(lua_State *L) { return cost_range(L, 2); }

static int cost_sort(lua_State *L)
{
    double n = (double)check_len(L, 1);
    double per = lua_type(L, 2) == LUA_TFUNCTION ? 1 + STEPS_PER_CALLBACK : 1;
    if (n > 1) charge(L, per * n * log2(n));
    return call_original(L);
}

/* ---- installing them ------------------------------------------------------ */

typedef struct replacement {
    const char *lib, *name; /* lib NULL: a global */
    lua_CFunction fn;
} replacement;

static const replacement replacements[] = {
    {"string", "find", cost_find},     {"string", "match", cost_match},   {"string", "gmatch", cost_gmatch},
    {"string", "gsub", cost_gsub},     {"string", "rep", cost_rep},       {"string", "byte", cost_by_bytes},
    {"string", "pack", cost_by_bytes}, {"string", "unpack", cost_by_bytes},
    {"string", "packsize", cost_by_bytes}, {"string", "format", cost_by_bytes},
    {"utf8", "len", cost_by_bytes},    {"utf8", "offset", cost_by_bytes}, {"utf8", "codepoint", cost_by_bytes},
    {"table", "insert", cost_insert},  {"table", "remove", cost_remove},  {"table", "move", cost_move},
    {"table", "concat", cost_concat},  {"table", "unpack", cost_unpack},  {"table", "sort", cost_sort},
    {NULL, "tonumber", cost_by_bytes},  {NULL, "print", cost_by_bytes},
    {"coroutine", "resume", cost_resume}, {"coroutine", "wrap", cost_wrap},
    {NULL, "error", cost_error},        {NULL, "pcall", cost_pcall},       {NULL, "xpcall", cost_xpcall},
};

void nn_lcost_install(lua_State *L)
{
    for (size_t k = 0; k < sizeof replacements / sizeof replacements[0]; k++) {
        const replacement *r = &replacements[k];
        if (r->lib) lua_getglobal(L, r->lib);
        else lua_pushglobaltable(L);
        if (lua_getfield(L, -1, r->name) == LUA_TNIL) {
            lua_pop(L, 2);
            continue;
        }
        lua_pushcclosure(L, r->fn, 1); /* the original as its upvalue */
        lua_setfield(L, -2, r->name);
        lua_pop(L, 1);
    }
}
