/* nn_readback: reads what nurnie wrote back from the file, without the
 * engine's own readers, so that the CLI tests count what a writer emitted
 * rather than what the run reported.
 *
 *   nn_readback glb FILE   triangles T vertices V nodes N instanced I
 *       Walks the scene's nodes; a node's mesh counts once, or once per
 *       instance under EXT_mesh_gpu_instancing (the count of its TRANSLATION
 *       accessor), so an instanced file expands to the plain file's counts.
 *       Every index is read from the binary chunk (decoded with meshoptimizer
 *       when its view is EXT_meshopt_compression's) and must name a vertex of
 *       its primitive.
 *   nn_readback glb FILE LEVEL
 *       The same for a level of detail: in place of each scene node, its
 *       MSFT_lod ids[LEVEL - 1] (level 0: the scene's own). A scene node
 *       without MSFT_lod, or with fewer levels, fails.
 *   nn_readback ply FILE   faces F triangles T vertices V
 *       nurnie's binary PLY: x y z u v per vertex, a list of int corners and
 *       a material per face. Every corner must name a vertex, and the file
 *       must end where its last face does.
 *   nn_readback png FILE   WxH colours C
 *       C distinct RGB colours of the decoded image: 1 for a blank one.
 *
 * Exit 0 with the line on stdout, or 1 with the reason on stderr. */
#include <cjson/cJSON.h>
#include <meshoptimizer.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

static const char *file;

static void die(const char *what)
{
    fprintf(stderr, "nn_readback: %s: %s\n", file, what);
    exit(1);
}

/* The whole file, in one buffer of its size (the files are regular: no
 * growing a buffer through hundreds of MB). */
static unsigned char *slurp(size_t *len)
{
    FILE *f = fopen(file, "rb");
    if (!f) die("cannot open");
    struct stat st;
    if (fstat(fileno(f), &st) || !S_ISREG(st.st_mode)) die("not a regular file");
    size_t n = (size_t)st.st_size;
    unsigned char *buf = malloc(n ? n : 1);
    if (!buf) die("out of memory");
    if (fread(buf, 1, n, f) != n || ferror(f)) die("read error");
    fclose(f);
    *len = n;
    return buf;
}

static uint32_t le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* ---- glb ------------------------------------------------------------------ */

static const cJSON *json;
static const unsigned char *bin;
static size_t binlen;

static const cJSON *item(const char *array, int i)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(json, array);
    const cJSON *it = cJSON_GetArrayItem(a, i);
    if (!it) die("an index past the end of an array");
    return it;
}

static long num(const cJSON *obj, const char *key, long dflt)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!v) return dflt;
    if (!cJSON_IsNumber(v) || v->valuedouble < 0) die("a count or index that is not a number");
    return (long)v->valuedouble;
}

static long accessor_count(int a)
{
    long n = num(item("accessors", a), "count", -1);
    if (n < 0) die("an accessor without a count");
    return n;
}

/* A view compressed by EXT_meshopt_compression, decoded (TRIANGLES mode,
 * 4-byte indices): a new buffer of its byteLength. */
static unsigned char *decode_indices(const cJSON *bv, const cJSON *ext)
{
    const cJSON *mode = cJSON_GetObjectItemCaseSensitive(ext, "mode");
    size_t off = (size_t)num(ext, "byteOffset", 0), len = (size_t)num(ext, "byteLength", 0);
    size_t n = (size_t)num(ext, "count", 0), vlen = (size_t)num(bv, "byteLength", 0);
    if (!cJSON_IsString(mode) || strcmp(mode->valuestring, "TRIANGLES") || num(ext, "byteStride", 0) != 4 ||
        num(ext, "buffer", -1) != 0 || n * 4 != vlen || off + len > binlen)
        die("a compressed index view that is not 4-byte TRIANGLES in the binary chunk");
    unsigned char *d = malloc(vlen ? vlen : 1);
    if (!d) die("out of memory");
    if (meshopt_decodeIndexBuffer(d, n, 4, bin + off, len) != 0) die("a compressed index view does not decode");
    return d;
}

/* The uint32 indices of accessor a, each checked against nverts. */
static long check_indices(int a, long nverts)
{
    const cJSON *acc = item("accessors", a);
    if (num(acc, "componentType", 0) != 5125) die("indices that are not uint32");
    long count = accessor_count(a);
    const cJSON *bv = item("bufferViews", (int)num(acc, "bufferView", -1));
    const cJSON *ext = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(bv, "extensions"),
                                                        "EXT_meshopt_compression");
    unsigned char *dec = ext ? decode_indices(bv, ext) : NULL;
    size_t off = (ext ? 0 : (size_t)num(bv, "byteOffset", 0)) + (size_t)num(acc, "byteOffset", 0);
    size_t vlen = (size_t)num(bv, "byteLength", 0);
    if ((size_t)num(acc, "byteOffset", 0) + (size_t)count * 4 > vlen || (!ext && off + (size_t)count * 4 > binlen))
        die("indices past their buffer view or the binary chunk");
    const unsigned char *base = ext ? dec : bin;
    for (long i = 0; i < count; i++)
        if (le32(base + off + 4 * (size_t)i) >= (uint32_t)nverts) die("an index past its primitive's vertices");
    free(dec);
    return count;
}

static long tris, verts, nodes, instanced;

static void walk(int n, int depth)
{
    if (depth > 64) die("nodes nested deeper than 64");
    const cJSON *node = item("nodes", n);
    nodes++;
    long mesh = num(node, "mesh", -1), times = 1;
    const cJSON *ext = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(node, "extensions"),
                                                        "EXT_mesh_gpu_instancing");
    if (ext) {
        const cJSON *attrs = cJSON_GetObjectItemCaseSensitive(ext, "attributes");
        long t = num(attrs, "TRANSLATION", -1);
        if (t < 0) die("instancing without TRANSLATION");
        times = accessor_count((int)t);
        instanced++;
    }
    if (mesh >= 0) {
        const cJSON *prim;
        cJSON_ArrayForEach(prim, cJSON_GetObjectItemCaseSensitive(item("meshes", (int)mesh), "primitives"))
        {
            if (num(prim, "mode", 4) != 4) die("a primitive that is not triangles");
            long pos = num(cJSON_GetObjectItemCaseSensitive(prim, "attributes"), "POSITION", -1);
            long ind = num(prim, "indices", -1);
            if (pos < 0 || ind < 0) die("a primitive without POSITION or indices");
            long nv = accessor_count((int)pos), ni = check_indices((int)ind, nv);
            if (ni % 3) die("an index count that is not a multiple of 3");
            tris += times * (ni / 3);
            verts += times * nv;
        }
    }
    const cJSON *child;
    cJSON_ArrayForEach(child, cJSON_GetObjectItemCaseSensitive(node, "children"))
    {
        if (!cJSON_IsNumber(child)) die("a child that is not an index");
        walk(child->valueint, depth + 1);
    }
}

static int level; /* of detail (MSFT_lod), 0: the scene's nodes */

/* The node that stands for scene node n at `level`. */
static int at_level(int n)
{
    if (level == 0) return n;
    const cJSON *lod = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(item("nodes", n), "extensions"),
                                                        "MSFT_lod");
    const cJSON *id = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(lod, "ids"), level - 1);
    if (!cJSON_IsNumber(id)) die("a scene node without that level (MSFT_lod ids)");
    return id->valueint;
}

static void glb(void)
{
    size_t len;
    unsigned char *b = slurp(&len);
    if (len < 28 || memcmp(b, "glTF", 4) || le32(b + 4) != 2) die("not a glTF 2 binary");
    if (le32(b + 8) != len) die("the header's length is not the file's");
    size_t jlen = le32(b + 12);
    if (memcmp(b + 16, "JSON", 4) || 20 + jlen + 8 > len) die("no JSON chunk, or no room for a BIN chunk after it");
    binlen = le32(b + 20 + jlen);
    if (memcmp(b + 24 + jlen, "BIN", 4) || b[27 + jlen] || 28 + jlen + binlen != len)
        die("the BIN chunk does not end the file");
    bin = b + 28 + jlen;
    json = cJSON_ParseWithLength((const char *)b + 20, jlen);
    if (!json) die("the JSON chunk does not parse");
    const cJSON *scene = item("scenes", (int)num(json, "scene", 0)), *root;
    cJSON_ArrayForEach(root, cJSON_GetObjectItemCaseSensitive(scene, "nodes"))
    {
        if (!cJSON_IsNumber(root)) die("a scene node that is not an index");
        walk(at_level(root->valueint), 0);
    }
    printf("triangles %ld vertices %ld nodes %ld instanced %ld\n", tris, verts, nodes, instanced);
    cJSON_Delete((cJSON *)json);
    free(b);
}

/* ---- ply ------------------------------------------------------------------ */

static void ply(void)
{
    size_t len;
    unsigned char *b = slurp(&len);
    char *head = strndup((const char *)b, len < 65536 ? len : 65536); /* the text before the binary body */
    char *end = head ? strstr(head, "end_header\n") : NULL;
    if (len < 4 || memcmp(b, "ply\n", 4) || !end) die("no PLY header");
    size_t body = (size_t)(end - head) + 11;
    end[11] = 0;
    if (!strstr(head, "\nformat binary_little_endian 1.0\n")) die("not binary little-endian");
    long nv = -1, nf = -1;
    for (char *line = strtok(head, "\n"); line; line = strtok(NULL, "\n")) {
        sscanf(line, "element vertex %ld", &nv);
        sscanf(line, "element face %ld", &nf);
    }
    free(head);
    if (nv < 0 || nf < 0) die("no vertex or face element");
    size_t p = body + (size_t)nv * 20; /* x y z u v, float each */
    long tri = 0;
    for (long f = 0; f < nf; f++) {
        if (p + 1 > len) die("the faces end early");
        unsigned n = b[p++];
        if (n < 3) die("a face of fewer than 3 corners");
        if (p + 4 * (size_t)n + 4 > len) die("the faces end early");
        for (unsigned k = 0; k < n; k++, p += 4)
            if (le32(b + p) >= (uint32_t)nv) die("a corner past the vertices");
        p += 4; /* material_index */
        tri += n - 2;
    }
    if (p != len) die("bytes after the last face");
    printf("faces %ld triangles %ld vertices %ld\n", nf, tri, nv);
    free(b);
}

/* ---- png ------------------------------------------------------------------ */

static void png(void)
{
    int w, h, ch;
    unsigned char *px = stbi_load(file, &w, &h, &ch, 3);
    if (!px) die(stbi_failure_reason());
    unsigned char *seen = calloc(1 << 21, 1); /* a bit per 24-bit colour */
    if (!seen) die("out of memory");
    long colours = 0;
    for (long i = 0; i < (long)w * h; i++) {
        uint32_t c = (uint32_t)px[3 * i] << 16 | (uint32_t)px[3 * i + 1] << 8 | px[3 * i + 2];
        if (!(seen[c >> 3] & (1u << (c & 7)))) seen[c >> 3] |= (unsigned char)(1u << (c & 7)), colours++;
    }
    printf("%dx%d colours %ld\n", w, h, colours);
    free(seen);
    stbi_image_free(px);
}

int main(int argc, char **argv)
{
    if (argc == 4 && !strcmp(argv[1], "glb")) level = atoi(argv[3]);
    else if (argc != 3) {
        fprintf(stderr, "usage: nn_readback glb|ply|png FILE\n");
        return 2;
    }
    file = argv[2];
    if (!strcmp(argv[1], "glb")) glb();
    else if (!strcmp(argv[1], "ply")) ply();
    else if (!strcmp(argv[1], "png")) png();
    else {
        fprintf(stderr, "nn_readback: unknown kind '%s'\n", argv[1]);
        return 2;
    }
    return 0;
}
