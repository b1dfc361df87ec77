/* check_frame: the frame loader: validation messages, bisection, mirror pairing,
 * seams, and that no input makes it crash. */
#include <check.h>
#include <cjson/cJSON.h>
#include <dirent.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_frame.h"

#ifndef NN_TEST_DATA
#error "NN_TEST_DATA must point to tests/data"
#endif

#define PATH "t.json"
#define EPS 1e-9

/* ---- helpers ---- */

static nn_frame *parse(const char *text, nn_error *err)
{
    return nn_frame_parse(text, strlen(text), PATH, err);
}

static nn_frame *parse_ok(const char *text)
{
    nn_error err = {{0}};
    nn_frame *f = parse(text, &err);
    ck_assert_msg(f != NULL, "rejected: %s\n%s", err.msg, text);
    return f;
}

static void expect_bad_at(int line, const char *text, const char *expect)
{
    nn_error err = {{0}};
    nn_frame *f = parse(text, &err);
    ck_assert_msg(f == NULL, "line %d: accepted: %s", line, text);
    ck_assert_msg(strstr(err.msg, expect) != NULL, "line %d: message \"%s\" lacks \"%s\"", line, err.msg, expect);
    ck_assert_msg(strncmp(err.msg, PATH ":", strlen(PATH) + 1) == 0, "line %d: no path: %s", line, err.msg);
    ck_assert_msg(strchr(err.msg, '\n') == NULL, "line %d: not one line: %s", line, err.msg);
}
#define EXPECT_BAD(text, expect) expect_bad_at(__LINE__, text, expect)

/* A one-node frame; the node's `key` gets `value` (raw JSON), or is left out
 * when value is NULL, or is added when it is not one of the usual keys. */
static char *node_frame(char *buf, size_t cap, const char *key, const char *value)
{
    static const char *const keys[] = {"name", "origin", "u", "v", "size"};
    static const char *const vals[] = {"\"hull\"", "[0, 0, 0]", "[1, 0, 0]", "[0, 1, 0]", "[2, 3]"};
    int found = 0;
    size_t n = (size_t)snprintf(buf, cap, "{\"nurnie_frame\": 1, \"nodes\": [{");
    const char *sep = "";
    for (int i = 0; i < 5; i++) {
        const char *v = vals[i];
        if (key && !strcmp(key, keys[i])) {
            found = 1;
            if (!value) continue;
            v = value;
        }
        n += (size_t)snprintf(buf + n, cap - n, "%s\"%s\": %s", sep, keys[i], v);
        sep = ", ";
    }
    if (key && !found) n += (size_t)snprintf(buf + n, cap - n, ", \"%s\": %s", key, value);
    snprintf(buf + n, cap - n, "}]}");
    return buf;
}

static void node_bad_at(int line, const char *key, const char *value, const char *expect)
{
    char buf[4096];
    expect_bad_at(line, node_frame(buf, sizeof buf, key, value), expect);
}
#define NODE_BAD(key, value, expect) node_bad_at(__LINE__, key, value, expect)

static int vnear(nn_vec3 a, nn_vec3 b, double eps)
{
    return fabs(a.x - b.x) <= eps && fabs(a.y - b.y) <= eps && fabs(a.z - b.z) <= eps;
}

/* A deterministic stream for the tests (xorshift64*). */
static double rnd(unsigned long long *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}

static const char *axis_name(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

/* Appends a node in JSON to buf at *n. */
static void put_node(char *buf, size_t cap, size_t *n, const char *name, nn_vec3 o, nn_vec3 u, nn_vec3 v,
                     double su, double sv)
{
    *n += (size_t)snprintf(buf + *n, cap - *n,
                           "%s{\"name\": \"%s\", \"origin\": [%.17g, %.17g, %.17g], \"u\": [%.17g, %.17g, %.17g], "
                           "\"v\": [%.17g, %.17g, %.17g], \"size\": [%.17g, %.17g]}",
                           buf[*n - 1] == '[' ? "" : ", ", name, o.x, o.y, o.z, u.x, u.y, u.z, v.x, v.y, v.z, su, sv);
}

static void map_point(const double m[6], double s, double t, double *s2, double *t2)
{
    *s2 = m[0] * s + m[1] * t + m[2];
    *t2 = m[3] * s + m[4] * t + m[5];
}

/* A random point of node a, carried by a's mirror map, lands on the reflection
 * of that point; and the partner's map brings it back. */
static void check_mirror_map(const nn_frame *f, int a, unsigned long long *seed)
{
    const nn_node *na = &f->nodes[a], *nb = &f->nodes[na->partner];
    for (int k = 0; k < 20; k++) {
        double s = rnd(seed) * na->size[0], t = rnd(seed) * na->size[1], s2, t2, s3, t3;
        map_point(na->mirror_map, s, t, &s2, &t2);
        nn_vec3 want = nn_v3_reflect(nn_node_point(na, s, t, 0), f->symmetry);
        ck_assert_msg(vnear(nn_node_point(nb, s2, t2, 0), want, 1e-6), "mirror map of node %d is wrong", a);
        ck_assert(s2 >= -1e-6 && s2 <= nb->size[0] + 1e-6 && t2 >= -1e-6 && t2 <= nb->size[1] + 1e-6);
        map_point(nb->mirror_map, s2, t2, &s3, &t3);
        ck_assert(fabs(s3 - s) < 1e-9 && fabs(t3 - t) < 1e-9);
    }
}

static void check_unpaired(const nn_node *n)
{
    static const double identity[6] = {1, 0, 0, 0, 1, 0};
    ck_assert_int_eq(n->partner, -1);
    ck_assert_int_eq(n->primary, 1);
    for (int i = 0; i < 6; i++) ck_assert(n->mirror_map[i] == identity[i]);
}

static double seam_len(const nn_seam *s) { return nn_v3_len(nn_v3_sub(s->p1, s->p0)); }

/* The seam between nodes a and b (a < b), or NULL; fails if there are several. */
static const nn_seam *seam_of(const nn_frame *f, int a, int b)
{
    const nn_seam *found = NULL;
    for (int i = 0; i < f->nseams; i++)
        if (f->seams[i].a == a && f->seams[i].b == b) {
            ck_assert_msg(found == NULL, "two seams between %d and %d", a, b);
            found = &f->seams[i];
        }
    return found;
}

/* ---- validation: top level ---- */

START_TEST(test_empty)
{
    EXPECT_BAD("", PATH ": the file is empty");
    EXPECT_BAD("  \n\t\r\n ", PATH ": the file is empty");
}
END_TEST

START_TEST(test_syntax)
{
    EXPECT_BAD("{\n  \"nurnie_frame\": 1\n  \"nodes\": []\n}", PATH ":3:3: JSON syntax error near '\"nodes\": []");
    EXPECT_BAD("{\"nurnie_frame\": 1,\n\"nodes\": [{\"name\": tru}]}", PATH ":2:20: JSON syntax error near 'tru}]}'");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodes\": [", PATH ":1:30: JSON syntax error near '['");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"name\": \"ab", PATH ":1:29: JSON syntax error near '\"ab'");
    EXPECT_BAD("nurnie", PATH ":1:1: JSON syntax error near 'nurnie'");
    EXPECT_BAD("{\n  nurnie_frame: 1}", PATH ":2:3: JSON syntax error near 'nurnie_frame'");
    EXPECT_BAD("{\"nurnie_frame\": 1, }", PATH ":1:21: JSON syntax error near '}'");
    EXPECT_BAD("{\"nurnie_frame\": [1,,2]}", PATH ":1:21: JSON syntax error near ',2]}'");
    /* the text after the object is garbage too */
    char buf[4096];
    strcat(node_frame(buf, sizeof buf - 20, NULL, NULL), "\n\n  x");
    EXPECT_BAD(buf, PATH ":3:3: JSON syntax error near 'x'");
    strcpy(buf + strlen(buf) - 1, "{}");
    EXPECT_BAD(buf, PATH ":3:3: JSON syntax error near '{}'");
    /* a control byte in the snippet is escaped, so the message stays one line */
    EXPECT_BAD("{\"nurnie_frame\": 1,\n \"a\": \x7f\n}", PATH ":2:7: JSON syntax error near '\\x7f\\n}'");
}
END_TEST

START_TEST(test_trailing_whitespace_ok)
{
    char buf[4096];
    strcat(node_frame(buf, sizeof buf - 20, NULL, NULL), " \n\t\r\n");
    nn_frame_free(parse_ok(buf));
}
END_TEST

START_TEST(test_top_level)
{
    EXPECT_BAD("[1, 2]", PATH ": the top level must be an object");
    EXPECT_BAD("\"frame\"", "got a string");
    EXPECT_BAD("{\"nodes\": []}", PATH ": missing key 'nurnie_frame'");
    EXPECT_BAD("{\"nurnie_frame\": \"1\", \"nodes\": []}", PATH ": nurnie_frame: must be the version number 1 or 2, got a string");
    EXPECT_BAD("{\"nurnie_frame\": 3, \"nodes\": []}",
               PATH ": nurnie_frame: version 3 is not supported (this nurnie reads versions 1 and 2)");
    EXPECT_BAD("{\"nurnie_frame\": 1.5, \"nodes\": []}", "version 1.5 is not supported");
    /* the version is read before the keys: a newer file may have new keys */
    EXPECT_BAD("{\"nurnie_frame\": 3, \"lights\": []}", "version 3 is not supported");
    EXPECT_BAD("{\"nurnie_frame\": 1}", PATH ": missing key 'nodes'");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodes\": {}}", PATH ": nodes: must be a non-empty list of nodes, got an object");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodes\": []}", PATH ": nodes: must be a non-empty list of nodes, got an empty list");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodes\": [3]}", PATH ": node 0: must be an object, got a number");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodes\": [null]}", PATH ": node 0: must be an object, got null");
}
END_TEST

START_TEST(test_top_keys)
{
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodez\": []}", PATH ": unknown key 'nodez' (did you mean 'nodes'?)");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"symetry\": \"x\", \"nodes\": []}", "unknown key 'symetry' (did you mean 'symmetry'?)");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nmae\": \"a\", \"nodes\": []}", "unknown key 'nmae' (did you mean 'name'?)");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"author\": \"me\", \"nodes\": []}",
               "unknown key 'author' (a frame's keys are nurnie_frame, name, symmetry, nodes)");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"Nodes\": []}", "unknown key 'Nodes' (did you mean 'nodes'?)");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"it's\": 1}", "unknown key 'it\\'s'");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodes\": [], \"nodes\": []}", PATH ": duplicate key 'nodes'");
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nurnie_frame\": 1}", PATH ": duplicate key 'nurnie_frame'");
}
END_TEST

START_TEST(test_symmetry_and_name)
{
    char buf[4096];
    const char *node = "[{\"name\": \"a\", \"origin\": [0,0,1], \"u\": [1,0,0], \"v\": [0,1,0], \"size\": [1,1]}]";
    const char *bad[][2] = {
        {"\"q\"", PATH ": symmetry: must be one of \"x\", \"y\", \"z\", \"none\", got \"q\""},
        {"\"X\"", "got \"X\""},
        {"1", "symmetry: must be one of \"x\", \"y\", \"z\", \"none\", got a number"},
        {"null", "got null"},
        {"\"a\\\"b\"", "got \"a\\\"b\""},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": %s, \"nodes\": %s}", bad[i][0], node);
        EXPECT_BAD(buf, bad[i][1]);
    }
    snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"name\": \"my ship\", \"nodes\": %s}", node);
    EXPECT_BAD(buf, PATH ": name: \"my ship\" has a character that is not allowed (use 1 to 63 of the characters "
                    "A-Z a-z 0-9 _ . -)");
    snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"name\": 7, \"nodes\": %s}", node);
    EXPECT_BAD(buf, PATH ": name: must be a string, got a number");

    const char *good[][2] = {{"\"x\"", "0"}, {"\"y\"", "1"}, {"\"z\"", "2"}, {"\"none\"", "-1"}};
    for (size_t i = 0; i < 4; i++) {
        snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": %s, \"name\": \"S-1.b_2\", \"nodes\": %s}",
                 good[i][0], node);
        nn_frame *f = parse_ok(buf);
        ck_assert_int_eq(f->symmetry, atoi(good[i][1]));
        ck_assert_str_eq(f->name, "S-1.b_2");
        ck_assert_str_eq(f->path, PATH);
        nn_frame_free(f);
    }
}
END_TEST

START_TEST(test_default_name)
{
    const char *text = "{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"a\", \"origin\": [0,0,0], \"u\": [1,0,0], "
                       "\"v\": [0,1,0], \"size\": [1,1]}]}";
    const char *paths[][2] = {{"ships/trench.json", "trench"}, {"trench", "trench"}, {"a.b.json", "a.b"},
                              {"dir.d/my ship.json", "my_ship"}, {".hidden", ".hidden"}, {"x/", "frame"}};
    for (size_t i = 0; i < sizeof paths / sizeof *paths; i++) {
        nn_error err = {{0}};
        nn_frame *f = nn_frame_parse(text, strlen(text), paths[i][0], &err);
        ck_assert_msg(f != NULL, "%s", err.msg);
        ck_assert_str_eq(f->name, paths[i][1]);
        ck_assert_int_eq(f->symmetry, NN_SYM_NONE);
        nn_frame_free(f);
    }
}
END_TEST

START_TEST(test_too_many_nodes)
{
    size_t cap = 64 + 3 * 100001;
    char *buf = malloc(cap);
    size_t n = (size_t)sprintf(buf, "{\"nurnie_frame\": 1, \"nodes\": [");
    for (int i = 0; i < 100001; i++) n += (size_t)sprintf(buf + n, i ? ",{}" : "{}");
    strcpy(buf + n, "]}");
    EXPECT_BAD(buf, PATH ": nodes: 100001 nodes is more than the limit of 100000");
    free(buf);
}
END_TEST

START_TEST(test_depth)
{
    /* params value lists are the deepest level allowed */
    nn_frame_free(parse_ok("{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"a\", \"origin\": [0,0,0], \"u\": [1,0,0], "
                           "\"v\": [0,1,0], \"size\": [1,1], \"params\": {\"k\": [1, \"[[[{{{\", \"\\\"[[[\"]}}]}"));
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"a\",\n  \"params\": {\"k\": [[1]]}}]}",
               PATH ":2:20: nested too deeply: a frame file has at most 5 levels");
    EXPECT_BAD("{\"a\": \"}}}]]]\", \"b\": [[[[[[[[[[[[[[[[", PATH ":1:26: nested too deeply");
    /* the scan runs before the parser, so it also reports what cJSON would take */
    char *deep = malloc(20001);
    memset(deep, '[', 20000);
    deep[20000] = '\0';
    EXPECT_BAD(deep, PATH ":1:6: nested too deeply");
    free(deep);
}
END_TEST

/* ---- validation: nodes ---- */

START_TEST(test_node_missing)
{
    NODE_BAD("origin", NULL, PATH ": node 0 'hull': missing key 'origin'");
    NODE_BAD("u", NULL, PATH ": node 0 'hull': missing key 'u'");
    NODE_BAD("v", NULL, PATH ": node 0 'hull': missing key 'v'");
    NODE_BAD("size", NULL, PATH ": node 0 'hull': missing key 'size'");
    NODE_BAD("name", NULL, PATH ": node 0: missing key 'name'");
}
END_TEST

START_TEST(test_node_keys)
{
    NODE_BAD("sise", "[1, 2]", PATH ": node 0 'hull': unknown key 'sise' (did you mean 'size'?)");
    NODE_BAD("orgin", "[1, 2]", "unknown key 'orgin' (did you mean 'origin'?)");
    NODE_BAD("tag", "[]", "unknown key 'tag' (did you mean 'tags'?)");
    NODE_BAD("w", "[]", "unknown key 'w' (a node's keys are name, origin, u, v, size, params, tags)");
    NODE_BAD("colour", "1", "unknown key 'colour' (a node's keys are");
    NODE_BAD("u", "[1, 0, 0], \"u\": [1, 0, 0]", PATH ": node 0 'hull': duplicate key 'u'");
    NODE_BAD("name", "\"a\", \"name\": \"b\"", PATH ": node 0 'a': duplicate key 'name'");
    /* a name that is not valid is not shown as the node's label */
    NODE_BAD("name", "\"a b\", \"sise\": 1", PATH ": node 0: unknown key 'sise'");
}
END_TEST

START_TEST(test_node_names)
{
    char long_name[80], ok_name[80];
    NODE_BAD("name", "\"wing 1\"", PATH ": node 0: name: \"wing 1\" has a character that is not allowed (use 1 to "
                                   "63 of the characters A-Z a-z 0-9 _ . -)");
    NODE_BAD("name", "\"\"", PATH ": node 0: name: must not be empty (use 1 to 63 of the characters");
    NODE_BAD("name", "\"caf\xc3\xa9\"", "name: \"caf\\xc3\\xa9\" has a character that is not allowed");
    NODE_BAD("name", "\"bad\xc3\x28\"", "name: \"bad\\xc3(\" has a character that is not allowed");
    NODE_BAD("name", "\"a/b\"", "has a character that is not allowed");
    NODE_BAD("name", "\"a+x\"", "has a character that is not allowed");
    NODE_BAD("name", "\"tab\\there\"", "name: \"tab\\there\" has a character");
    NODE_BAD("name", "5", PATH ": node 0: name: must be a string, got a number");
    NODE_BAD("name", "[\"a\"]", "name: must be a string, got a list");
    snprintf(long_name, sizeof long_name, "\"%064d\"", 0);
    NODE_BAD("name", long_name, "is 64 bytes long (use 1 to 63 of the characters");
    char buf[4096];
    snprintf(ok_name, sizeof ok_name, "\"%063d\"", 0);
    nn_frame *f = parse_ok(node_frame(buf, sizeof buf, "name", ok_name));
    ck_assert_int_eq((int)strlen(f->nodes[0].name), 63);
    nn_frame_free(f);
    f = parse_ok(node_frame(buf, sizeof buf, "name", "\"Az09_.-\""));
    ck_assert_str_eq(f->nodes[0].name, "Az09_.-");
    nn_frame_free(f);
}
END_TEST

START_TEST(test_duplicate_names)
{
    const char *node = "{\"name\": \"%s\", \"origin\": [%d,0,0], \"u\": [1,0,0], \"v\": [0,1,0], \"size\": [1,1]}";
    char fmt[1024], buf[2048];
    snprintf(fmt, sizeof fmt, "{\"nurnie_frame\": 1, \"nodes\": [%s, %s, %s, %s]}", node, node, node, node);
    snprintf(buf, sizeof buf, fmt, "a", 0, "b", 5, "c", 10, "b", 15);
    EXPECT_BAD(buf, PATH ": node 3 'b': name: duplicate of node 1 'b'");
    snprintf(buf, sizeof buf, fmt, "z", 0, "a", 5, "z", 10, "a", 15);
    EXPECT_BAD(buf, PATH ": node 2 'z': name: duplicate of node 0 'z'");
}
END_TEST

START_TEST(test_vectors)
{
    NODE_BAD("u", "\"x\"", PATH ": node 0 'hull': u: must be a list of 3 numbers, got a string");
    NODE_BAD("v", "{}", "v: must be a list of 3 numbers, got an object");
    NODE_BAD("u", "[1, 0]", PATH ": node 0 'hull': u: must be a list of 3 numbers, got a list of 2");
    NODE_BAD("origin", "[0, 0, 0, 0]", "origin: must be a list of 3 numbers, got a list of 4");
    NODE_BAD("origin", "[]", "origin: must be a list of 3 numbers, got a list of 0");
    NODE_BAD("v", "[0, true, 0]", "v: must be a list of 3 numbers, but item 1 is a boolean");
    NODE_BAD("origin", "[0, 0, \"1\"]", "origin: must be a list of 3 numbers, but item 2 is a string");
    NODE_BAD("origin", "[0, 1e999, 0]", "origin: item 1 must be a finite number, got inf");
    NODE_BAD("u", "[-1e999, 0, 0]", "u: item 0 must be a finite number, got -inf");
    NODE_BAD("origin", "[2e6, 0, 0]", "origin: item 0 is 2e+06, larger than 1e+06 in magnitude");
    NODE_BAD("origin", "[0, -1000000.5, 0]", "origin: item 1 is -1e+06, larger than 1e+06 in magnitude");
    NODE_BAD("u", "[0, 0, 0]", PATH ": node 0 'hull': u: must not be zero-length, got [0, 0, 0]");
    NODE_BAD("v", "[0, -0, 1e-330]", "v: must not be zero-length");
    NODE_BAD("v", "[1, 1, 0]", "v: must be perpendicular to u (after normalising, u.v = 0.707");
    NODE_BAD("v", "[-3, 0, 0]", "v: must be perpendicular to u");
    NODE_BAD("v", "[1e-5, 1, 0]", "v: must be perpendicular to u");
}
END_TEST

START_TEST(test_vectors_ok)
{
    char buf[4096];
    nn_frame *f = parse_ok(node_frame(buf, sizeof buf, "u", "[3, 0, 4]"));
    const nn_node *n = &f->nodes[0];
    ck_assert(vnear(n->u, nn_v3(0.6, 0, 0.8), 1e-15));
    nn_frame_free(f);
    /* within 1e-6 of perpendicular after normalising */
    f = parse_ok(node_frame(buf, sizeof buf, "v", "[5e-7, 2, 0]"));
    ck_assert(vnear(f->nodes[0].v, nn_v3(2.5e-7, 1, 0), 1e-12));
    ck_assert(fabs(nn_v3_len(f->nodes[0].n) - 1) < 1e-12);
    nn_frame_free(f);
    /* directions far from unit length still normalise */
    f = parse_ok(node_frame(buf, sizeof buf, "u", "[1e-300, 0, 0]"));
    ck_assert(vnear(f->nodes[0].u, nn_v3(1, 0, 0), 0));
    nn_frame_free(f);
    f = parse_ok(node_frame(buf, sizeof buf, "u", "[1e300, 0, 1e300]"));
    ck_assert(vnear(f->nodes[0].u, nn_v3(sqrt(0.5), 0, sqrt(0.5)), 1e-15));
    nn_frame_free(f);
    f = parse_ok(node_frame(buf, sizeof buf, "origin", "[1000000, -1e6, 0.5]"));
    ck_assert(vnear(f->nodes[0].origin, nn_v3(1e6, -1e6, 0.5), 0));
    ck_assert(vnear(f->nodes[0].n, nn_v3(0, 0, 1), 0));
    nn_frame_free(f);
}
END_TEST

START_TEST(test_size)
{
    NODE_BAD("size", "[0, 5]", PATH ": node 0 'hull': size: must be two positive numbers, got [0, 5]");
    NODE_BAD("size", "[2.5, -1]", "size: must be two positive numbers, got [2.5, -1]");
    NODE_BAD("size", "[1]", "size: must be a list of 2 numbers, got a list of 1");
    NODE_BAD("size", "[1, 2, 3]", "size: must be a list of 2 numbers, got a list of 3");
    NODE_BAD("size", "4", "size: must be a list of 2 numbers, got a number");
    NODE_BAD("size", "[1, null]", "size: must be a list of 2 numbers, but item 1 is null");
    NODE_BAD("size", "[1e999, 1]", "size: item 0 must be a finite number, got inf");
    NODE_BAD("size", "[1, 2e6]", "size: item 1 is 2e+06, larger than 1e+06 in magnitude");
}
END_TEST

START_TEST(test_params)
{
    NODE_BAD("params", "[1]", PATH ": node 0 'hull': params: must be an object, got a list");
    NODE_BAD("params", "null", "params: must be an object, got null");
    NODE_BAD("params", "{\"cell\": null}",
             "params: 'cell' must be a number, boolean, string or list of numbers and strings, got null");
    NODE_BAD("params", "{\"a\": 1, \"cell\": {\"x\": 1}}", "params: 'cell' must be a number, boolean, string or "
                                                       "list of numbers and strings, got an object");
    NODE_BAD("params", "{\"cell\": [1, true]}", "params: 'cell': item 1 must be a number or a string, got a boolean");
    NODE_BAD("params", "{\"cell\": [null]}", "params: 'cell': item 0 must be a number or a string, got null");
    NODE_BAD("params", "{\"cell\": 1e999}", "params: 'cell' must be a finite number, got inf");
    NODE_BAD("params", "{\"cell\": [1, -1e999]}", "params: 'cell': item 1 must be a finite number, got -inf");
    NODE_BAD("params", "{\"cell\": 1, \"b\": 2, \"cell\": 2}", PATH ": node 0 'hull': params: duplicate key 'cell'");
}
END_TEST

START_TEST(test_params_kept)
{
    char buf[4096];
    node_frame(buf, sizeof buf, "params",
               "{\"cell\": 6, \"on\": true, \"style\": \"dense\", \"list\": [1, \"two\", 3.5], \"none\": []}");
    char *text = strdup(buf);
    nn_error err = {{0}};
    nn_frame *f = nn_frame_parse(text, strlen(text), PATH, &err);
    memset(text, 0, strlen(text));
    free(text);
    ck_assert_msg(f != NULL, "%s", err.msg);
    const cJSON *p = f->nodes[0].params;
    ck_assert(cJSON_IsObject(p));
    ck_assert(cJSON_GetObjectItemCaseSensitive(p, "cell")->valuedouble == 6);
    ck_assert(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(p, "on")));
    ck_assert_str_eq(cJSON_GetObjectItemCaseSensitive(p, "style")->valuestring, "dense");
    const cJSON *list = cJSON_GetObjectItemCaseSensitive(p, "list");
    ck_assert_int_eq(cJSON_GetArraySize(list), 3);
    ck_assert_str_eq(cJSON_GetArrayItem(list, 1)->valuestring, "two");
    ck_assert_int_eq(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(p, "none")), 0);
    nn_frame_free(f);
    f = parse_ok(node_frame(buf, sizeof buf, NULL, NULL));
    ck_assert_ptr_null(f->nodes[0].params);
    ck_assert_int_eq(f->nodes[0].ntags, 0);
    nn_frame_free(f);
}
END_TEST

START_TEST(test_tags)
{
    NODE_BAD("tags", "\"quiet\"", PATH ": node 0 'hull': tags: must be a list of strings, got a string");
    NODE_BAD("tags", "[\"a\", \"\"]", "tags: item 1 must be a non-empty string, got an empty string");
    NODE_BAD("tags", "[\"a\", 3]", "tags: item 1 must be a non-empty string, got a number");
    char buf[4096];
    nn_frame *f = parse_ok(node_frame(buf, sizeof buf, "tags", "[\"quiet\", \"engine\"]"));
    ck_assert_int_eq(f->nodes[0].ntags, 2);
    ck_assert_str_eq(f->nodes[0].tags[0], "quiet");
    ck_assert_str_eq(f->nodes[0].tags[1], "engine");
    nn_frame_free(f);
    f = parse_ok(node_frame(buf, sizeof buf, "tags", "[]"));
    ck_assert_int_eq(f->nodes[0].ntags, 0);
    nn_frame_free(f);
}
END_TEST

START_TEST(test_null_path_and_bom)
{
    nn_error err = {{0}};
    ck_assert_ptr_null(nn_frame_parse("{", 1, NULL, &err));
    ck_assert_str_eq(err.msg, "<memory>:1:1: JSON syntax error near '{'");
    ck_assert_ptr_null(nn_frame_parse(NULL, 5, "p", &err));
    ck_assert_ptr_null(nn_frame_parse("{}", 2, "p", NULL));
    /* a UTF-8 byte order mark is skipped, and not counted in columns */
    EXPECT_BAD("\xEF\xBB\xBF \n", PATH ": the file is empty");
    EXPECT_BAD("\xEF\xBB\xBF{]", PATH ":1:2: JSON syntax error near ']'");
    char buf[4096] = "\xEF\xBB\xBF";
    node_frame(buf + 3, sizeof buf - 3, NULL, NULL);
    nn_frame_free(parse_ok(buf));
}
END_TEST

/* ---- find, point ---- */

START_TEST(test_find_and_point)
{
    char buf[4096];
    nn_frame *f = parse_ok(node_frame(buf, sizeof buf, "origin", "[1, 2, 3]"));
    ck_assert_int_eq(nn_frame_find(f, "hull"), 0);
    ck_assert_int_eq(nn_frame_find(f, "hul"), -1);
    ck_assert_int_eq(nn_frame_find(f, NULL), -1);
    ck_assert_int_eq(nn_frame_find(NULL, "hull"), -1);
    ck_assert(vnear(nn_node_point(&f->nodes[0], 0.5, 2, 4), nn_v3(1.5, 4, 7), 0));
    nn_frame_free(f);
}
END_TEST

/* ---- pairing ---- */

/* For each axis: B is A's mirror image written from each of its four corners
 * with u and v either way round; it pairs exactly when its normal mirrors A's. */
START_TEST(test_pair_corner_orders)
{
    unsigned long long seed = 42;
    int axis = _i;
    nn_vec3 u = nn_v3(1.0 / 3, 2.0 / 3, 2.0 / 3), v = nn_v3(2.0 / 3, 1.0 / 3, -2.0 / 3), o = nn_v3(10, 11, 12);
    double su = 4, sv = 3;
    nn_vec3 c[4] = {o, nn_v3_add(o, nn_v3_scale(u, su)), nn_v3_add(o, nn_v3_scale(v, sv)),
                    nn_v3_add(nn_v3_add(o, nn_v3_scale(u, su)), nn_v3_scale(v, sv))};
    static const int adj[4][2] = {{1, 2}, {0, 3}, {0, 3}, {1, 2}};
    nn_vec3 rn = nn_v3_reflect(nn_v3_cross(u, v), axis);
    int paired = 0;
    for (int k = 0; k < 4; k++)
        for (int swap = 0; swap < 2; swap++) {
            nn_vec3 bo = nn_v3_reflect(c[k], axis);
            nn_vec3 p = nn_v3_sub(nn_v3_reflect(c[adj[k][swap]], axis), bo);
            nn_vec3 q = nn_v3_sub(nn_v3_reflect(c[adj[k][!swap]], axis), bo);
            char buf[4096];
            size_t n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": \"%s\", \"nodes\": [",
                                        axis_name(axis));
            put_node(buf, sizeof buf, &n, "a", o, u, v, su, sv);
            put_node(buf, sizeof buf, &n, "b", bo, p, q, nn_v3_len(p), nn_v3_len(q));
            snprintf(buf + n, sizeof buf - n, "]}");
            nn_frame *f = parse_ok(buf);
            ck_assert_int_eq(f->nnodes, 2);
            int want = nn_v3_dot(nn_v3_cross(p, q), rn) > 0;
            paired += want;
            if (want) {
                ck_assert_int_eq(f->nodes[0].partner, 1);
                ck_assert_int_eq(f->nodes[1].partner, 0);
                ck_assert_int_eq(f->nodes[0].primary, 1);
                ck_assert_int_eq(f->nodes[1].primary, 0);
                for (int i = 0; i < 6; i++) {
                    double m = f->nodes[0].mirror_map[i];
                    if (i != 2 && i != 5) ck_assert(m == 0 || m == 1 || m == -1);
                }
                check_mirror_map(f, 0, &seed);
                check_mirror_map(f, 1, &seed);
            } else {
                check_unpaired(&f->nodes[0]);
                check_unpaired(&f->nodes[1]);
            }
            nn_frame_free(f);
        }
    ck_assert_int_eq(paired, 4);
}
END_TEST

START_TEST(test_pair_needs_symmetry)
{
    char buf[4096];
    size_t n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"nodes\": [");
    put_node(buf, sizeof buf, &n, "a", nn_v3(1, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 1, 0), 2, 2);
    put_node(buf, sizeof buf, &n, "b", nn_v3(-1, 0, 0), nn_v3(-1, 0, 0), nn_v3(0, 1, 0), 2, 2);
    snprintf(buf + n, sizeof buf - n, "]}");
    nn_frame *f = parse_ok(buf);
    check_unpaired(&f->nodes[0]);
    check_unpaired(&f->nodes[1]);
    nn_frame_free(f);
}
END_TEST

/* Of two candidates the lower index wins; the third node stays alone. Also
 * checks that names play no part and that a small offset beyond the tolerance
 * breaks the pair. */
START_TEST(test_pair_lowest_index)
{
    char buf[4096];
    size_t n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": [");
    put_node(buf, sizeof buf, &n, "right", nn_v3(3, 0, 0), nn_v3(0, 1, 0), nn_v3(1, 0, 0), 2, 2);
    put_node(buf, sizeof buf, &n, "left2", nn_v3(-3, 0, 0), nn_v3(-1, 0, 0), nn_v3(0, 1, 0), 2, 2);
    put_node(buf, sizeof buf, &n, "left1", nn_v3(-3, 0, 0), nn_v3(-1, 0, 0), nn_v3(0, 1, 0), 2, 2);
    put_node(buf, sizeof buf, &n, "far", nn_v3(-3 - 1e-4, 5, 0), nn_v3(-1, 0, 0), nn_v3(0, 1, 0), 2, 2);
    put_node(buf, sizeof buf, &n, "near", nn_v3(3, 5, 0), nn_v3(0, 1, 0), nn_v3(1, 0, 0), 2, 2);
    put_node(buf, sizeof buf, &n, "close", nn_v3(-3 - 1e-7, 10, 0), nn_v3(-1, 0, 0), nn_v3(0, 1, 0), 2, 2);
    put_node(buf, sizeof buf, &n, "closer", nn_v3(3, 10, 0), nn_v3(0, 1, 0), nn_v3(1, 0, 0), 2, 2);
    snprintf(buf + n, sizeof buf - n, "]}");
    nn_frame *f = parse_ok(buf);
    ck_assert_int_eq(f->nodes[0].partner, 1);
    ck_assert_int_eq(f->nodes[1].partner, 0);
    check_unpaired(&f->nodes[2]);
    check_unpaired(&f->nodes[3]);
    check_unpaired(&f->nodes[4]);
    ck_assert_int_eq(f->nodes[5].partner, 6);
    ck_assert_int_eq(f->nodes[6].primary, 0);
    nn_frame_free(f);
}
END_TEST

/* Nodes in the plane stay alone, even back to back; so does a node that is its
 * own mirror image (a diamond across the plane, not split since tilted). */
START_TEST(test_pair_in_plane_and_self)
{
    char buf[4096];
    double h = sqrt(0.5);
    size_t n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": [");
    put_node(buf, sizeof buf, &n, "fin", nn_v3(0, 0, 0), nn_v3(0, 1, 0), nn_v3(0, 0, 1), 2, 3);
    put_node(buf, sizeof buf, &n, "fin-back", nn_v3(0, 0, 0), nn_v3(0, 0, 1), nn_v3(0, 1, 0), 3, 2);
    put_node(buf, sizeof buf, &n, "diamond", nn_v3(0, -10, 5), nn_v3(h, h, 0), nn_v3(-h, h, 0), 2, 2);
    snprintf(buf + n, sizeof buf - n, "]}");
    nn_frame *f = parse_ok(buf);
    ck_assert_int_eq(f->nnodes, 3);
    for (int i = 0; i < 3; i++) {
        check_unpaired(&f->nodes[i]);
        ck_assert_int_eq(f->nodes[i].half, 0);
    }
    nn_frame_free(f);
}
END_TEST

/* Nodes touching the plane with an edge are not cut and pair normally. */
START_TEST(test_pair_touching)
{
    char buf[4096];
    size_t n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": \"z\", \"nodes\": [");
    put_node(buf, sizeof buf, &n, "r", nn_v3(0, 0, 0), nn_v3(0, 0, 1), nn_v3(1, 0, 0), 20, 5);
    put_node(buf, sizeof buf, &n, "l", nn_v3(0, 0, -20), nn_v3(0, 0, 1), nn_v3(1, 0, 0), 20, 5);
    snprintf(buf + n, sizeof buf - n, "]}");
    nn_frame *f = parse_ok(buf);
    ck_assert_int_eq(f->nnodes, 2);
    ck_assert_int_eq(f->nodes[0].partner, 1);
    unsigned long long seed = 7;
    check_mirror_map(f, 0, &seed);
    const nn_seam *s = seam_of(f, 0, 1);
    ck_assert_ptr_nonnull(s);
    ck_assert_double_eq_tol(s->angle, 180, 1e-9);
    nn_frame_free(f);
    /* past the plane by less than the tolerance: still touching, not cut */
    n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": \"z\", \"nodes\": [");
    put_node(buf, sizeof buf, &n, "r", nn_v3(0, 0, -1e-7), nn_v3(0, 0, 1), nn_v3(1, 0, 0), 20, 5);
    put_node(buf, sizeof buf, &n, "l", nn_v3(0, 0, -20 + 1e-7), nn_v3(0, 0, 1), nn_v3(1, 0, 0), 20, 5);
    snprintf(buf + n, sizeof buf - n, "]}");
    f = parse_ok(buf);
    ck_assert_int_eq(f->nnodes, 2);
    ck_assert_int_eq(f->nodes[0].half, 0);
    ck_assert_int_eq(f->nodes[0].partner, 1);
    nn_frame_free(f);
}
END_TEST

/* ---- bisection ---- */

static nn_frame *floor_frame(const char *origin, const char *u, const char *v, const char *size, const char *sym)
{
    char buf[4096];
    snprintf(buf, sizeof buf,
             "{\"nurnie_frame\": 1, \"symmetry\": \"%s\", \"nodes\": [{\"name\": \"floor\", \"origin\": %s, "
             "\"u\": %s, \"v\": %s, \"size\": %s, \"params\": {\"cell\": 6, \"l\": [1, \"a\"]}, "
             "\"tags\": [\"quiet\", \"deck\"]}]}",
             sym, origin, u, v, size);
    return parse_ok(buf);
}

static void check_half(const nn_frame *f, int i, const char *name, int half, nn_vec3 origin, double s0, double s1)
{
    const nn_node *n = &f->nodes[i];
    ck_assert_str_eq(n->name, name);
    ck_assert_int_eq(n->half, half);
    ck_assert_int_eq(n->src_index, 0);
    ck_assert_msg(vnear(n->origin, origin, 1e-12), "%s origin %g %g %g", name, n->origin.x, n->origin.y, n->origin.z);
    ck_assert_double_eq_tol(n->size[0], s0, 1e-12);
    ck_assert_double_eq_tol(n->size[1], s1, 1e-12);
    ck_assert_int_eq(n->ntags, 2);
    ck_assert_str_eq(n->tags[1], "deck");
    ck_assert(cJSON_GetObjectItemCaseSensitive(n->params, "cell")->valuedouble == 6);
    ck_assert_str_eq(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(n->params, "l"), 1)->valuestring, "a");
}

static void check_halves_pair(const nn_frame *f, double seam_length)
{
    const nn_node *a = &f->nodes[0], *b = &f->nodes[1];
    ck_assert_int_eq(f->nnodes, 2);
    ck_assert(vnear(a->u, b->u, 0) && vnear(a->v, b->v, 0) && vnear(a->n, b->n, 0));
    ck_assert_ptr_ne(a->params, b->params);
    ck_assert_ptr_ne(a->tags, b->tags);
    ck_assert_int_eq(a->partner, 1);
    ck_assert_int_eq(b->partner, 0);
    ck_assert_int_eq(a->primary, 1);
    ck_assert_int_eq(b->primary, 0);
    unsigned long long seed = 3;
    check_mirror_map(f, 0, &seed);
    check_mirror_map(f, 1, &seed);
    ck_assert_int_eq(f->nseams, 1);
    const nn_seam *s = seam_of(f, 0, 1);
    ck_assert_ptr_nonnull(s);
    ck_assert_double_eq_tol(s->angle, 180, 1e-9);
    ck_assert_double_eq_tol(seam_len(s), seam_length, 1e-9);
    ck_assert(fabs(nn_v3_get(s->p0, f->symmetry)) < 1e-12 && fabs(nn_v3_get(s->p1, f->symmetry)) < 1e-12);
}

START_TEST(test_bisect_u)
{
    nn_frame *f = floor_frame("[-20, 0, -200]", "[1, 0, 0]", "[0, 0, 1]", "[40, 400]", "x");
    check_half(f, 0, "floor+x", 1, nn_v3(0, 0, -200), 20, 400);
    check_half(f, 1, "floor-x", -1, nn_v3(-20, 0, -200), 20, 400);
    ck_assert(vnear(f->nodes[0].n, nn_v3(0, -1, 0), 0));
    check_halves_pair(f, 400);
    ck_assert_int_eq(nn_frame_find(f, "floor-x"), 1);
    ck_assert_int_eq(nn_frame_find(f, "floor"), -1);
    nn_frame_free(f);
}
END_TEST

START_TEST(test_bisect_v_negative)
{
    /* v runs towards -y, so the part at the start of v is the positive half */
    nn_frame *f = floor_frame("[3, 6, 1]", "[0, 0, 1]", "[0, -1, 0]", "[5, 12]", "y");
    check_half(f, 0, "floor+y", 1, nn_v3(3, 6, 1), 5, 6);
    check_half(f, 1, "floor-y", -1, nn_v3(3, 0, 1), 5, 6);
    check_halves_pair(f, 5);
    nn_frame_free(f);
}
END_TEST

START_TEST(test_bisect_z)
{
    nn_frame *f = floor_frame("[0, 0, -1.5]", "[0, 1, 0]", "[0, 0, 1]", "[2, 3]", "z");
    check_half(f, 0, "floor+z", 1, nn_v3(0, 0, 0), 2, 1.5);
    check_half(f, 1, "floor-z", -1, nn_v3(0, 0, -1.5), 2, 1.5);
    ck_assert(vnear(f->nodes[0].n, nn_v3(1, 0, 0), 0));
    check_halves_pair(f, 2);
    nn_frame_free(f);
}
END_TEST

START_TEST(test_bisect_not)
{
    /* tilted across the plane: whole and alone */
    nn_frame *f = floor_frame("[-2, 0, -1]", "[0.8, 0, 0.6]", "[0, 1, 0]", "[5, 5]", "x");
    ck_assert_int_eq(f->nnodes, 1);
    ck_assert_str_eq(f->nodes[0].name, "floor");
    ck_assert_int_eq(f->nodes[0].half, 0);
    check_unpaired(&f->nodes[0]);
    nn_frame_free(f);
    /* two tilted nodes crossing the plane as each other's mirror image (an X):
     * still unpaired */
    char buf[4096];
    size_t n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": [");
    put_node(buf, sizeof buf, &n, "a", nn_v3(-2, 0, -1), nn_v3(0.8, 0, 0.6), nn_v3(0, 1, 0), 5, 5);
    put_node(buf, sizeof buf, &n, "b", nn_v3(2, 0, -1), nn_v3(0, 1, 0), nn_v3(-0.8, 0, 0.6), 5, 5);
    snprintf(buf + n, sizeof buf - n, "]}");
    f = parse_ok(buf);
    ck_assert_int_eq(f->nnodes, 2);
    check_unpaired(&f->nodes[0]);
    check_unpaired(&f->nodes[1]);
    nn_frame_free(f);
    /* the normal along the axis (parallel to the plane): never cut */
    f = floor_frame("[1, -1, -1]", "[0, 1, 0]", "[0, 0, 1]", "[2, 2]", "x");
    ck_assert_int_eq(f->nnodes, 1);
    nn_frame_free(f);
    /* no symmetry, no cut */
    f = floor_frame("[-20, 0, -200]", "[1, 0, 0]", "[0, 0, 1]", "[40, 400]", "none");
    ck_assert_int_eq(f->nnodes, 1);
    ck_assert_int_eq(f->nseams, 0);
    nn_frame_free(f);
}
END_TEST

/* Cut off-centre, the halves differ in size: they are not mirror images, so
 * they stay unpaired (mirroring one onto the other would leave detail hanging
 * over nothing). */
START_TEST(test_bisect_off_centre)
{
    nn_frame *f = floor_frame("[-10, 0, 0]", "[1, 0, 0]", "[0, 0, 1]", "[40, 4]", "x");
    check_half(f, 0, "floor+x", 1, nn_v3(0, 0, 0), 30, 4);
    check_half(f, 1, "floor-x", -1, nn_v3(-10, 0, 0), 10, 4);
    check_unpaired(&f->nodes[0]);
    check_unpaired(&f->nodes[1]);
    ck_assert_int_eq(f->nseams, 1);
    nn_frame_free(f);
}
END_TEST

START_TEST(test_bisect_name_too_long)
{
    char buf[4096], name[70];
    memset(name, 'n', 62);
    name[62] = '\0';
    snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": [{\"name\": \"%s\", "
                              "\"origin\": [-1, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [2, 1]}]}", name);
    EXPECT_BAD(buf, "name: too long for its halves");
    name[61] = '\0';
    snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": [{\"name\": \"%s\", "
                              "\"origin\": [-1, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [2, 1]}]}", name);
    nn_frame *f = parse_ok(buf);
    ck_assert_int_eq((int)strlen(f->nodes[0].name), 63);
    nn_frame_free(f);
}
END_TEST

/* ---- seams ---- */

static nn_frame *load_good(const char *name)
{
    char path[1024];
    nn_error err = {{0}};
    snprintf(path, sizeof path, "%s/frames/good/%s", NN_TEST_DATA, name);
    nn_frame *f = nn_frame_load(path, &err);
    ck_assert_msg(f != NULL, "%s", err.msg);
    return f;
}

START_TEST(test_trench)
{
    nn_frame *f = load_good("trench.json");
    ck_assert_str_eq(f->name, "trench");
    ck_assert_int_eq(f->nnodes, 4);
    int fp = nn_frame_find(f, "floor+x"), fm = nn_frame_find(f, "floor-x");
    int wl = nn_frame_find(f, "wall-l"), wr = nn_frame_find(f, "wall-r");
    ck_assert(fp == 0 && fm == 1 && wl == 2 && wr == 3);
    ck_assert_int_eq(f->nodes[wl].src_index, 1);
    ck_assert_int_eq(f->nodes[wl].partner, wr);
    ck_assert_int_eq(f->nodes[fp].partner, fm);
    ck_assert_int_eq(f->nseams, 3);
    ck_assert_double_eq_tol(seam_of(f, fp, fm)->angle, 180, 1e-9);
    const nn_seam *l = seam_of(f, fm, wl), *r = seam_of(f, fp, wr);
    ck_assert_ptr_nonnull(l);
    ck_assert_ptr_nonnull(r);
    ck_assert_double_eq_tol(l->angle, 90, 1e-9);
    ck_assert_double_eq_tol(r->angle, 90, 1e-9);
    ck_assert_double_eq_tol(seam_len(l), 400, 1e-9);
    ck_assert(vnear(l->p0, nn_v3(-20, 0, -200), 1e-9) && vnear(l->p1, nn_v3(-20, 0, 200), 1e-9));
    ck_assert_ptr_null(seam_of(f, wl, wr));
    unsigned long long seed = 11;
    check_mirror_map(f, wl, &seed);
    nn_frame_free(f);
}
END_TEST

/* A small hull: the deck is cut by the plane, the fin lies in it, the sides
 * and engines pair (the right engine written from another corner). */
START_TEST(test_hull)
{
    nn_frame *f = load_good("hull.json");
    const char *names[] = {"deck+x", "deck-x", "side-l", "side-r", "fin", "engine-l", "engine-r"};
    const int partners[] = {1, 0, 3, 2, -1, 6, 5};
    ck_assert_int_eq(f->nnodes, 7);
    for (int i = 0; i < 7; i++) {
        ck_assert_str_eq(f->nodes[i].name, names[i]);
        ck_assert_int_eq(f->nodes[i].partner, partners[i]);
    }
    ck_assert_int_eq(f->nodes[0].ntags, 2);
    ck_assert_str_eq(cJSON_GetObjectItemCaseSensitive(f->nodes[1].params, "style")->valuestring, "dense");
    ck_assert_double_eq_tol(seam_of(f, 1, 2)->angle, 270, 1e-9);
    ck_assert_double_eq_tol(seam_of(f, 0, 3)->angle, 270, 1e-9);
    /* the fin stands on the cut between the halves: a valley on each side */
    ck_assert_double_eq_tol(seam_of(f, 0, 4)->angle, 90, 1e-9);
    ck_assert_double_eq_tol(seam_of(f, 1, 4)->angle, 90, 1e-9);
    ck_assert_double_eq_tol(seam_len(seam_of(f, 1, 4)), 20, 1e-9);
    unsigned long long seed = 5;
    check_mirror_map(f, 5, &seed);
    nn_frame_free(f);
}
END_TEST

/* A cube with outward normals: 12 ridges of 270 degrees; inward: 90. */
START_TEST(test_box)
{
    for (int inward = 0; inward < 2; inward++) {
        nn_frame *f = load_good(inward ? "box-inside.json" : "box.json");
        ck_assert_int_eq(f->nnodes, 6);
        ck_assert_int_eq(f->nseams, 12);
        for (int i = 0; i < f->nseams; i++) {
            const nn_seam *s = &f->seams[i];
            ck_assert_double_eq_tol(s->angle, inward ? 90 : 270, 1e-9);
            ck_assert_double_eq_tol(seam_len(s), 2, 1e-12);
            ck_assert_int_lt(s->a, s->b);
            /* each end is a corner of the cube */
            ck_assert(fabs(fabs(s->p0.x) + fabs(s->p0.y) + fabs(s->p0.z) - 3) < 1e-12);
            /* the local segments are on the nodes' edges at the same world points */
            const nn_node *a = &f->nodes[s->a], *b = &f->nodes[s->b];
            ck_assert(vnear(nn_node_point(a, s->a_seg[0], s->a_seg[1], 0), s->p0, 1e-12));
            ck_assert(vnear(nn_node_point(a, s->a_seg[2], s->a_seg[3], 0), s->p1, 1e-12));
            ck_assert(vnear(nn_node_point(b, s->b_seg[0], s->b_seg[1], 0), s->p0, 1e-12));
            ck_assert(vnear(nn_node_point(b, s->b_seg[2], s->b_seg[3], 0), s->p1, 1e-12));
        }
        for (int i = 1; i < f->nseams; i++)
            ck_assert(f->seams[i - 1].a < f->seams[i].a ||
                      (f->seams[i - 1].a == f->seams[i].a && f->seams[i - 1].b <= f->seams[i].b));
        nn_frame_free(f);
    }
}
END_TEST

static nn_frame *two_panels(nn_vec3 ob, double sb0, double sb1)
{
    char buf[4096];
    size_t n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"nodes\": [");
    put_node(buf, sizeof buf, &n, "a", nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 1, 0), 10, 10);
    put_node(buf, sizeof buf, &n, "b", ob, nn_v3(1, 0, 0), nn_v3(0, 1, 0), sb0, sb1);
    snprintf(buf + n, sizeof buf - n, "]}");
    return parse_ok(buf);
}

START_TEST(test_seam_coplanar_partial)
{
    /* b beside a, sharing 3 units of a's s = 10 edge */
    nn_frame *f = two_panels(nn_v3(10, 4, 0), 5, 3);
    ck_assert_int_eq(f->nseams, 1);
    const nn_seam *s = &f->seams[0];
    ck_assert_double_eq_tol(s->angle, 180, 1e-12);
    ck_assert_double_eq_tol(seam_len(s), 3, 1e-12);
    ck_assert(vnear(s->p0, nn_v3(10, 4, 0), 1e-12) && vnear(s->p1, nn_v3(10, 7, 0), 1e-12));
    double a_seg[4] = {10, 4, 10, 7}, b_seg[4] = {0, 0, 0, 3};
    for (int i = 0; i < 4; i++) {
        ck_assert_double_eq_tol(s->a_seg[i], a_seg[i], 1e-12);
        ck_assert_double_eq_tol(s->b_seg[i], b_seg[i], 1e-12);
    }
    nn_frame_free(f);
    /* b sticks out past a's corner: only the shared 2 units */
    f = two_panels(nn_v3(10, 8, 0), 5, 5);
    ck_assert_int_eq(f->nseams, 1);
    ck_assert_double_eq_tol(seam_len(&f->seams[0]), 2, 1e-12);
    ck_assert_double_eq_tol(f->seams[0].b_seg[3], 2, 1e-12);
    nn_frame_free(f);
    /* b above a (sharing a's t = 10 edge over s in [2, 6]) */
    f = two_panels(nn_v3(2, 10, 0), 4, 1);
    ck_assert_int_eq(f->nseams, 1);
    ck_assert_double_eq_tol(seam_len(&f->seams[0]), 4, 1e-12);
    ck_assert(f->seams[0].a_seg[1] == 10);
    nn_frame_free(f);
}
END_TEST

START_TEST(test_seam_none)
{
    nn_frame *f = two_panels(nn_v3(10.001, 0, 0), 5, 5); /* a gap */
    ck_assert_int_eq(f->nseams, 0);
    nn_frame_free(f);
    f = two_panels(nn_v3(10, 10, 0), 5, 5); /* corners touch */
    ck_assert_int_eq(f->nseams, 0);
    nn_frame_free(f);
    f = two_panels(nn_v3(10, 10 - 1e-7, 0), 5, 5); /* overlap below the tolerance */
    ck_assert_int_eq(f->nseams, 0);
    nn_frame_free(f);
    f = two_panels(nn_v3(10, 0, 0.01), 5, 5); /* parallel edges, not on one line */
    ck_assert_int_eq(f->nseams, 0);
    nn_frame_free(f);
    /* a wall standing inside a panel meets no edge of it */
    char buf[4096];
    size_t n = (size_t)snprintf(buf, sizeof buf, "{\"nurnie_frame\": 1, \"nodes\": [");
    put_node(buf, sizeof buf, &n, "a", nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 1, 0), 10, 10);
    put_node(buf, sizeof buf, &n, "b", nn_v3(5, 0, 0), nn_v3(0, 1, 0), nn_v3(0, 0, 1), 10, 10);
    snprintf(buf + n, sizeof buf - n, "]}");
    f = parse_ok(buf);
    ck_assert_int_eq(f->nseams, 0);
    nn_frame_free(f);
}
END_TEST

/* Edges off by less than the tolerance still meet. */
START_TEST(test_seam_tolerance)
{
    nn_frame *f = two_panels(nn_v3(10 + 5e-6, 0, -5e-6), 5, 10);
    ck_assert_int_eq(f->nseams, 1);
    ck_assert_double_eq_tol(f->seams[0].angle, 180, 1e-6);
    nn_frame_free(f);
}
END_TEST

/* 10^4 panels: a 100 x 100 grid mirrored across x. Every node pairs with the
 * right one and every shared edge is a seam. (How fast is for `make bench`.) */
START_TEST(test_big_grid)
{
    size_t cap = 10000 * 200 + 100, n;
    char *buf = malloc(cap);
    n = (size_t)snprintf(buf, cap, "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": [");
    for (int i = 0; i < 100; i++)
        for (int j = 0; j < 100; j++) {
            char name[32];
            snprintf(name, sizeof name, "p%d_%d", i, j);
            put_node(buf, cap, &n, name, nn_v3(i - 50, 0, j), nn_v3(0, 0, 1), nn_v3(1, 0, 0), 1, 1);
        }
    snprintf(buf + n, cap - n, "]}");
    nn_frame *f = parse_ok(buf);
    ck_assert_int_eq(f->nnodes, 10000);
    ck_assert_int_eq(f->nseams, 2 * 100 * 99);
    int pairs = 0;
    for (int i = 0; i < f->nnodes; i++) {
        const nn_node *a = &f->nodes[i];
        ck_assert_int_ge(a->partner, 0);
        pairs += a->primary;
        /* p{i}_{j} mirrors p{99-i}_{j} */
        ck_assert_int_eq(a->partner, (99 - i / 100) * 100 + i % 100);
    }
    ck_assert_int_eq(pairs, 5000);
    for (int i = 0; i < f->nseams; i++) ck_assert_double_eq_tol(f->seams[i].angle, 180, 1e-9);
    nn_frame_free(f);
    free(buf);
}
END_TEST

/* ---- files ---- */

START_TEST(test_load_missing)
{
    nn_error err = {{0}};
    ck_assert_ptr_null(nn_frame_load("/nonexistent/dir/ship.json", &err));
    ck_assert_str_eq(err.msg, "/nonexistent/dir/ship.json: cannot open: no such file or directory");
    ck_assert_ptr_null(nn_frame_load(NN_TEST_DATA, &err));
    ck_assert_msg(strstr(err.msg, ": is a directory") != NULL, "%s", err.msg);
}
END_TEST

START_TEST(test_load_too_big)
{
    char path[256];
    nn_error err = {{0}};
    snprintf(path, sizeof path, "/tmp/nn_check_frame_%ld.json", (long)getpid());
    int fd = open(path, O_CREAT | O_TRUNC | O_WRONLY, 0600);
    ck_assert_int_ge(fd, 0);
    ck_assert_int_eq(ftruncate(fd, 17L * 1024 * 1024), 0);
    close(fd);
    nn_frame *f = nn_frame_load(path, &err);
    unlink(path);
    ck_assert_ptr_null(f);
    ck_assert_msg(strncmp(err.msg, path, strlen(path)) == 0, "%s", err.msg);
    ck_assert_msg(strstr(err.msg, "the file is 17825792 bytes (17.0 MiB), larger than the limit of 16777216 bytes"),
                  "%s", err.msg);
}
END_TEST

START_TEST(test_load_empty_file)
{
    char path[256];
    nn_error err = {{0}};
    snprintf(path, sizeof path, "/tmp/nn_check_frame_empty_%ld.json", (long)getpid());
    FILE *fp = fopen(path, "w");
    ck_assert_ptr_nonnull(fp);
    fclose(fp);
    nn_frame *f = nn_frame_load(path, &err);
    unlink(path);
    ck_assert_ptr_null(f);
    ck_assert_msg(strstr(err.msg, ": the file is empty") != NULL, "%s", err.msg);
}
END_TEST

static int has_suffix(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && !strcmp(s + n - m, suffix);
}

/* Every tests/data/frames/bad/NAME.json fails with its NAME.expect substring. */
START_TEST(test_bad_fixtures)
{
    char dir[1024], path[2048], expect[512];
    snprintf(dir, sizeof dir, "%s/frames/bad", NN_TEST_DATA);
    DIR *d = opendir(dir);
    ck_assert_ptr_nonnull(d);
    int count = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (!has_suffix(e->d_name, ".json")) continue;
        snprintf(path, sizeof path, "%s/%.*s.expect", dir, (int)(strlen(e->d_name) - 5), e->d_name);
        FILE *fp = fopen(path, "r");
        ck_assert_msg(fp != NULL, "%s has no .expect", e->d_name);
        ck_assert_ptr_nonnull(fgets(expect, sizeof expect, fp));
        fclose(fp);
        expect[strcspn(expect, "\n")] = '\0';
        ck_assert_msg(expect[0] != '\0', "%s: empty .expect", e->d_name);
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        nn_error err = {{0}};
        nn_frame *f = nn_frame_load(path, &err);
        ck_assert_msg(f == NULL, "%s was accepted", e->d_name);
        ck_assert_msg(strncmp(err.msg, path, strlen(path)) == 0, "%s: %s", e->d_name, err.msg);
        ck_assert_msg(strstr(err.msg, expect) != NULL, "%s: \"%s\" lacks \"%s\"", e->d_name, err.msg, expect);
        ck_assert(strchr(err.msg, '\n') == NULL);
        count++;
    }
    closedir(d);
    ck_assert_int_ge(count, 30);
}
END_TEST

START_TEST(test_good_fixtures)
{
    char dir[1024], path[2048];
    snprintf(dir, sizeof dir, "%s/frames/good", NN_TEST_DATA);
    DIR *d = opendir(dir);
    ck_assert_ptr_nonnull(d);
    int count = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (!has_suffix(e->d_name, ".json")) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        nn_error err = {{0}};
        nn_frame *f = nn_frame_load(path, &err);
        ck_assert_msg(f != NULL, "%s", err.msg);
        ck_assert_str_eq(f->path, path);
        nn_frame_free(f);
        count++;
    }
    closedir(d);
    ck_assert_int_ge(count, 3);
}
END_TEST

/* ---- robustness ---- */

static const char fuzz_base[] =
    "{ \"nurnie_frame\": 1, \"name\": \"trench\", \"symmetry\": \"x\",\n"
    "  \"nodes\": [\n"
    "    { \"name\": \"floor\", \"origin\": [-20, 0, -200], \"u\": [0, 0, 1], \"v\": [1, 0, 0], \"size\": [400, 40],\n"
    "      \"params\": { \"cell\": 6, \"mix\": [1, \"a\", 2.5e1], \"on\": true }, \"tags\": [\"quiet\"] },\n"
    "    { \"name\": \"wall-l\", \"origin\": [-20, 0, -200], \"u\": [0, 1, 0], \"v\": [0, 0, 1], \"size\": [30, 400] },\n"
    "    { \"name\": \"wall-r\", \"origin\": [20, 0, -200], \"u\": [0, 0, 1], \"v\": [0, 1, 0], \"size\": [400, 30] }\n"
    "  ] }\n";

static size_t mutate(char *buf, size_t len, size_t cap, unsigned long long *seed)
{
    static const char tokens[] = "{}[]\",:\\0123456789.-e \n\"u\x80\xff\x00";
    int op = (int)(rnd(seed) * 5);
    size_t at = (size_t)(rnd(seed) * (double)len);
    if (op == 0) { /* flip bits */
        buf[at] ^= (char)(1u << (int)(rnd(seed) * 8));
    } else if (op == 1) { /* truncate */
        len = at;
    } else if (op == 2) { /* replace with a JSON-ish byte */
        buf[at] = tokens[(size_t)(rnd(seed) * (sizeof tokens - 1))];
    } else if (op == 3 && len + 8 < cap) { /* insert */
        size_t k = 1 + (size_t)(rnd(seed) * 7);
        memmove(buf + at + k, buf + at, len - at);
        for (size_t i = 0; i < k; i++) buf[at + i] = tokens[(size_t)(rnd(seed) * (sizeof tokens - 1))];
        len += k;
    } else if (len > 0) { /* delete */
        size_t k = 1 + (size_t)(rnd(seed) * 7);
        if (at + k > len) k = len - at;
        memmove(buf + at, buf + at + k, len - at - k);
        len -= k;
    }
    return len;
}

START_TEST(test_fuzz)
{
    unsigned long long seed = 0x9e3779b97f4a7c15ULL;
    size_t base_len = sizeof fuzz_base - 1, cap = base_len + 512;
    char *work = malloc(cap);
    int loaded = 0;
    nn_frame_free(parse_ok(fuzz_base));
    for (int iter = 0; iter < 2000; iter++) {
        memcpy(work, fuzz_base, base_len);
        size_t len = base_len;
        int rounds = 1 + (int)(rnd(&seed) * 4);
        for (int r = 0; r < rounds && len > 0; r++) len = mutate(work, len, cap, &seed);
        /* an exact-size copy, so that ASan sees any read past the end */
        char *text = malloc(len ? len : 1);
        memcpy(text, work, len);
        nn_error err = {{0}};
        nn_frame *f = nn_frame_parse(text, len, "fuzz.json", &err);
        if (f) {
            loaded++;
            nn_frame_free(f);
        } else {
            ck_assert_msg(strncmp(err.msg, "fuzz.json:", 10) == 0, "iteration %d: %s", iter, err.msg);
            ck_assert_msg(strchr(err.msg, '\n') == NULL, "iteration %d: %s", iter, err.msg);
        }
        free(text);
    }
    free(work);
    ck_assert_int_gt(loaded, 0);
}
END_TEST


/* ---- version 2: outlines ---- */

#include "nn_clip.h"
#include "nn_outline.h"
#include <time.h>

static char *v2_node(char *buf, size_t cap, const char *extra)
{
    snprintf(buf, cap, "{\"nurnie_frame\": 2, \"nodes\": [{\"name\": \"wing\", \"origin\": [0, 0, 0], "
                       "\"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [10, 10]%s}]}", extra);
    return buf;
}

START_TEST(test_v2_outline_winding)
{
    char buf[1024];
    /* clockwise as written: made counter-clockwise; the hole the other way */
    nn_frame *f = parse_ok(v2_node(buf, sizeof buf, ", \"outline\": [[0, 0], [0, 10], [10, 10], [10, 0]], "
                                   "\"holes\": [[[2, 2], [4, 2], [4, 4]]], \"hull\": true"));
    ck_assert_int_eq(f->version, 2);
    const nn_node *n = &f->nodes[0];
    ck_assert_ptr_nonnull(n->outline);
    ck_assert_int_eq(n->outline->nrings, 2);
    ck_assert_double_eq_tol(nn_poly_ring_area(n->outline, 0), 100, EPS);
    ck_assert_double_eq_tol(nn_poly_ring_area(n->outline, 1), -2, EPS);
    ck_assert_int_eq(n->hull_only, 1);
    ck_assert(nn_outline_contains(n->outline, 5, 5));
    ck_assert(!nn_outline_contains(n->outline, 3.5, 2.5));
    nn_frame_free(f);
    f = parse_ok(v2_node(buf, sizeof buf, ""));
    ck_assert_ptr_null(f->nodes[0].outline);
    ck_assert_int_eq(f->nodes[0].hull_only, 0);
    nn_frame_free(f);
}
END_TEST

START_TEST(test_v2_bad_outlines)
{
    char buf[1024];
    EXPECT_BAD(v2_node(buf, sizeof buf, ", \"outline\": [[0, 0], [10, 10], [10, 0], [0, 6]]"),
               PATH ": node 0 'wing': outline: outline: edges");
    EXPECT_BAD(v2_node(buf, sizeof buf, ", \"outline\": [[0, 0], [10, 0], [10, 10], [5, 0], [0, 10]]"),
               "cross or touch");
    EXPECT_BAD(v2_node(buf, sizeof buf, ", \"outline\": [[0, 0], [10, 0], [5, 1e-9]]"), "has no area");
    EXPECT_BAD(v2_node(buf, sizeof buf, ", \"outline\": [[0, 0], [10.1, 0], [5, 5]]"), "outside the node's size");
    /* within the tolerance: accepted, and pulled onto the rectangle */
    nn_frame *f = parse_ok(v2_node(buf, sizeof buf, ", \"outline\": [[0, -1e-7], [10, 0], [5, 5]]"));
    ck_assert(f->nodes[0].outline->xy[1] == 0);
    nn_frame_free(f);
    EXPECT_BAD(v2_node(buf, sizeof buf, ", \"outline\": [[0, 0], [10, 0], [10, 10], [0, 10]], "
                       "\"holes\": [[[1, 1], [3, 1], [3, 3], [1, 3]], [[3, 1], [5, 1], [5, 3]]]"),
               "hole 0 edge");
    EXPECT_BAD(v2_node(buf, sizeof buf, ", \"holes\": []"), "holes: a node has holes only in an outline");
    /* a version 1 frame names the key it does not know */
    EXPECT_BAD("{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"a\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0], "
               "\"v\": [0, 1, 0], \"size\": [1, 1], \"hull\": true}]}",
               PATH ": node 0 'a': hull: needs \"nurnie_frame\": 2");
}
END_TEST

/* A star of 16384 points whose long spikes all pass near the centre: the
 * sweep takes it in well under a second, valid or with one crossing. */
START_TEST(test_v2_outline_fast)
{
    size_t n = NN_OUTLINE_MAX_POINTS, cap = 64 * n + 512;
    char *text = malloc(cap);
    for (int bad = 0; bad < 2; bad++) {
        size_t len = (size_t)snprintf(text, cap, "{\"nurnie_frame\": 2, \"nodes\": [{\"name\": \"star\", "
                                      "\"origin\": [0, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [200, 200], "
                                      "\"outline\": [");
        for (size_t k = 0; k < n; k++) {
            double a = 2 * M_PI * (double)k / (double)n, r = k % 2 ? 99 : 0.5 + 0.001 * (double)(k % 7);
            if (bad && k == n / 2) r = 50, a += M_PI; /* across the star: its edges cross spikes */
            len += (size_t)snprintf(text + len, cap - len, "%s[%.9f, %.9f]", k ? ", " : "", 100 + r * cos(a),
                                    100 + r * sin(a));
        }
        len += (size_t)snprintf(text + len, cap - len, "]}]}");
        clock_t t0 = clock();
        nn_error err = {{0}};
        nn_frame *f = nn_frame_parse(text, len, PATH, &err);
        double secs = (double)(clock() - t0) / CLOCKS_PER_SEC;
        ck_assert_msg(bad ? f == NULL : f != NULL, "bad=%d: %s", bad, err.msg);
        if (bad) ck_assert_msg(strstr(err.msg, "cross or touch"), "%s", err.msg);
        ck_assert_msg(secs < 2.0, "%zu points took %.2f s", n, secs);
        nn_frame_free(f);
    }
    free(text);
}
END_TEST

START_TEST(test_v2_bisect_and_pair)
{
    char path[1024];
    nn_error err = {{0}};
    snprintf(path, sizeof path, "%s/frames/good/v2-cut.json", NN_TEST_DATA);
    nn_frame *f = nn_frame_load(path, &err);
    ck_assert_msg(f != NULL, "%s", err.msg);
    ck_assert_int_eq(f->nnodes, 2);
    ck_assert_int_eq(f->nodes[0].partner, 1);
    for (int i = 0; i < 2; i++) {
        ck_assert_ptr_nonnull(f->nodes[i].outline);
        /* a trapezoid of area (40 + 20) / 2 * 40 = 1200, halved */
        ck_assert_double_eq_tol(nn_poly_area(f->nodes[i].outline), 600, 1e-3);
    }
    nn_frame_free(f);
    snprintf(path, sizeof path, "%s/frames/good/v2-pair.json", NN_TEST_DATA);
    ck_assert_ptr_nonnull(f = nn_frame_load(path, &err));
    ck_assert_int_eq(f->nodes[0].partner, 1);
    nn_frame_free(f);
    /* the same rectangles with outlines that are not mirror images do not pair */
    const char *unpaired = "{\"nurnie_frame\": 2, \"symmetry\": \"x\", \"nodes\": ["
        "{\"name\": \"r\", \"origin\": [5, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 0, -1], \"size\": [30, 40], "
        "\"outline\": [[0, 0], [30, 10], [30, 30], [0, 40]]},"
        "{\"name\": \"l\", \"origin\": [-5, 0, -40], \"u\": [-1, 0, 0], \"v\": [0, 0, 1], \"size\": [30, 40], "
        "\"outline\": [[0, 0], [30, 0], [30, 30], [0, 40]]}]}";
    f = parse_ok(unpaired);
    ck_assert_int_eq(f->nodes[0].partner, -1);
    nn_frame_free(f);
    /* symmetry_at moves the plane: the cut is at x = 10, a half is dropped where nothing is left */
    snprintf(path, sizeof path, "%s/frames/good/v2-cut-at.json", NN_TEST_DATA);
    ck_assert_msg((f = nn_frame_load(path, &err)) != NULL, "%s", err.msg);
    ck_assert_double_eq(f->symmetry_at, 10);
    int nose = nn_frame_find(f, "nose+x");
    ck_assert_int_ge(nose, 0);
    ck_assert_int_eq(f->nodes[nose].partner, nn_frame_find(f, "nose-x"));
    ck_assert_double_eq_tol(f->nodes[nose].size[0], 20, 1e-9);
    ck_assert_uint_eq(f->surface_ntris, 1);
    ck_assert_uint_eq(f->surface_tri[1], 2);
    ck_assert_ptr_nonnull(f->source == NULL ? (void *)1 : f->source);
    nn_frame_free(f);
}
END_TEST

/* Two triangles of a square, split along its diagonal and folded along it:
 * the diagonal is a seam, with the angle of the fold. */
START_TEST(test_v2_diagonal_seam)
{
    const char *text = "{\"nurnie_frame\": 2, \"nodes\": ["
        "{\"name\": \"a\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [10, 10], "
        "\"outline\": [[0, 0], [10, 0], [10, 10]]},"
        "{\"name\": \"b\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [10, 10], "
        "\"outline\": [[0, 0], [10, 10], [0, 10]]}]}";
    nn_frame *f = parse_ok(text);
    ck_assert_int_eq(f->nseams, 1);
    ck_assert_double_eq_tol(f->seams[0].angle, 180, 1e-6);
    ck_assert_double_eq_tol(nn_v3_len(nn_v3_sub(f->seams[0].p1, f->seams[0].p0)), sqrt(200), 1e-6);
    const double *g = f->seams[0].a_seg;
    ck_assert_double_eq_tol(fabs(g[2] - g[0]), 10, 1e-9);
    ck_assert_double_eq_tol(fabs(g[3] - g[1]), 10, 1e-9);
    nn_frame_free(f);
}
END_TEST

static Suite *frame_suite(void)
{
    Suite *s = suite_create("frame");
    TCase *v = tcase_create("validation");
    tcase_add_test(v, test_empty);
    tcase_add_test(v, test_syntax);
    tcase_add_test(v, test_trailing_whitespace_ok);
    tcase_add_test(v, test_top_level);
    tcase_add_test(v, test_top_keys);
    tcase_add_test(v, test_symmetry_and_name);
    tcase_add_test(v, test_default_name);
    tcase_add_test(v, test_too_many_nodes);
    tcase_add_test(v, test_depth);
    tcase_add_test(v, test_node_missing);
    tcase_add_test(v, test_node_keys);
    tcase_add_test(v, test_node_names);
    tcase_add_test(v, test_duplicate_names);
    tcase_add_test(v, test_vectors);
    tcase_add_test(v, test_vectors_ok);
    tcase_add_test(v, test_size);
    tcase_add_test(v, test_params);
    tcase_add_test(v, test_params_kept);
    tcase_add_test(v, test_tags);
    tcase_add_test(v, test_null_path_and_bom);
    tcase_add_test(v, test_find_and_point);
    suite_add_tcase(s, v);

    TCase *p = tcase_create("symmetry");
    tcase_add_loop_test(p, test_pair_corner_orders, 0, 3);
    tcase_add_test(p, test_pair_needs_symmetry);
    tcase_add_test(p, test_pair_lowest_index);
    tcase_add_test(p, test_pair_in_plane_and_self);
    tcase_add_test(p, test_pair_touching);
    tcase_add_test(p, test_bisect_u);
    tcase_add_test(p, test_bisect_v_negative);
    tcase_add_test(p, test_bisect_z);
    tcase_add_test(p, test_bisect_not);
    tcase_add_test(p, test_bisect_off_centre);
    tcase_add_test(p, test_bisect_name_too_long);
    suite_add_tcase(s, p);

    TCase *m = tcase_create("seams");
    tcase_add_test(m, test_trench);
    tcase_add_test(m, test_hull);
    tcase_add_test(m, test_box);
    tcase_add_test(m, test_seam_coplanar_partial);
    tcase_add_test(m, test_seam_none);
    tcase_add_test(m, test_seam_tolerance);
    tcase_add_test(m, test_big_grid);
    tcase_set_timeout(m, 60);
    suite_add_tcase(s, m);

    TCase *f = tcase_create("files");
    tcase_add_test(f, test_load_missing);
    tcase_add_test(f, test_load_too_big);
    tcase_add_test(f, test_load_empty_file);
    tcase_add_test(f, test_bad_fixtures);
    tcase_add_test(f, test_good_fixtures);
    tcase_add_test(f, test_fuzz);
    tcase_add_test(f, test_v2_outline_winding);
    tcase_add_test(f, test_v2_bad_outlines);
    tcase_add_test(f, test_v2_outline_fast);
    tcase_add_test(f, test_v2_bisect_and_pair);
    tcase_add_test(f, test_v2_diagonal_seam);
    tcase_set_timeout(f, 120);
    suite_add_tcase(s, f);
    return s;
}

int main(void)
{
    SRunner *r = srunner_create(frame_suite());
    srunner_run_all(r, CK_NORMAL);
    int failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
