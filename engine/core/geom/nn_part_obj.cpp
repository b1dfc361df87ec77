// nn_part_obj: the engine's one C++ file, an adapter over tinyobjloader that
// hands nn_part plain arrays (see nn_part_obj.h). Nothing C++ leaves this file:
// every exception is caught here and becomes a message.
//
// tinyobjloader is lenient where a part must not be: it reads "nan" or "abc" as
// 0, drops faces of one or two corners with a warning and keeps out-of-range
// indices. So the text is scanned first, with line numbers for the messages,
// and then parsed from memory (which also skips mtllib: materials are not ours).
//
// Debian's tinyobjloader is the float build: TINYOBJLOADER_USE_DOUBLE must stay
// undefined here, or real_t and the library's layout disagree.

#include "nn_part_obj.h"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace {

const size_t kShowMax = 24; // bytes of a bad token shown in a message

struct Out {
    char *buf;
    size_t size;
    const char *path;
};

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
int fail_line(const Out &o, long line, const char *fmt, ...)
{
    char what[512];
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (line > 0) std::snprintf(o.buf, o.size, "%s:%ld: %s", o.path, line, what);
    else std::snprintf(o.buf, o.size, "%s: %s", o.path, what);
    return -1;
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A token of a file in a message: short, printable, one line.
std::string show(const char *s, size_t n)
{
    std::string r;
    for (size_t i = 0; i < n && i < kShowMax; i++) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        r += (c >= 32 && c < 127 && c != '\'') ? static_cast<char>(c) : '?';
    }
    if (n > kShowMax) r += "...";
    return r;
}

int too_big(const Out &o, long long size)
{
    if (size < 0)
        return fail_line(o, 0, "the file is larger than the limit of %ld bytes (%ld MiB) for a part",
                         NN_PART_FILE_LIMIT, NN_PART_FILE_LIMIT >> 20);
    return fail_line(o, 0, "the file is %lld bytes (%.1f MiB), larger than the limit of %ld bytes (%ld MiB) for a part",
                     size, size / 1048576.0, NN_PART_FILE_LIMIT, NN_PART_FILE_LIMIT >> 20);
}

// A huge file is refused by its size before a byte of it is read; a pipe or a
// device, whose size stat cannot tell, is refused once it passes the limit.
int read_text(const Out &o, std::string *text)
{
    std::FILE *f = std::fopen(o.path, "rb");
    if (!f) return fail_line(o, 0, "cannot read (%s)", std::strerror(errno));
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > NN_PART_FILE_LIMIT) {
        std::fclose(f);
        return too_big(o, static_cast<long long>(st.st_size));
    }
    char buf[1 << 16];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0 && text->size() <= static_cast<size_t>(NN_PART_FILE_LIMIT))
        text->append(buf, n);
    if (text->size() > static_cast<size_t>(NN_PART_FILE_LIMIT)) {
        std::fclose(f);
        return too_big(o, -1);
    }
    int bad = std::ferror(f), e = errno;
    std::fclose(f);
    // A directory opens but does not read (EISDIR).
    if (bad) return fail_line(o, 0, "cannot read (%s)", std::strerror(e ? e : EIO));
    return 0;
}

// What tinyobjloader reads as a number: [+-] digits [. digits] [e [+-] digits].
bool is_decimal(const char *s, size_t n)
{
    size_t i = 0, digits = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    for (; i < n && is_digit(s[i]); i++) digits++;
    if (i < n && s[i] == '.')
        for (i++; i < n && is_digit(s[i]); i++) digits++;
    if (digits == 0) return false;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-')) i++;
        size_t exp = 0;
        for (; i < n && is_digit(s[i]); i++) exp++;
        if (exp == 0) return false;
    }
    return i == n;
}

bool looks_non_finite(const char *s, size_t n)
{
    if (n > 0 && (s[0] == '+' || s[0] == '-')) s++, n--;
    if (n < 3) return false;
    char w[3];
    for (int k = 0; k < 3; k++) w[k] = static_cast<char>(s[k] | 0x20); // ASCII lower case
    return std::memcmp(w, "nan", 3) == 0 || std::memcmp(w, "inf", 3) == 0;
}

// The next blank-separated token of [*p, end); false at the end of the line.
bool next_token(const char **p, const char *end, const char **tok, size_t *len)
{
    const char *s = *p;
    while (s < end && is_blank(*s)) s++;
    const char *t = s;
    while (t < end && !is_blank(*t)) t++;
    *tok = s;
    *len = static_cast<size_t>(t - s);
    *p = t;
    return t > s;
}

int scan_vertex(const Out &o, long line, const char *p, const char *end)
{
    for (int k = 0; k < 3; k++) {
        const char *tok;
        size_t n;
        if (!next_token(&p, end, &tok, &n)) return fail_line(o, line, "a vertex needs three coordinates");
        if (is_decimal(tok, n)) continue;
        if (looks_non_finite(tok, n)) return fail_line(o, line, "has a non-finite coordinate");
        return fail_line(o, line, "'%s' is not a number", show(tok, n).c_str());
    }
    return 0;
}

// The vertex part of a corner ("7", "-1", "7/2", "7//3"), checked the way the
// parser will read it with atoi: it must be a non-zero int.
int scan_corner(const Out &o, long line, const char *tok, size_t n)
{
    size_t i = 0, digits = 0;
    if (i < n && (tok[i] == '+' || tok[i] == '-')) i++;
    long long v = 0;
    for (; i < n && is_digit(tok[i]); i++, digits++)
        if (v <= INT_MAX) v = v * 10 + (tok[i] - '0');
    if (digits == 0 || (i < n && tok[i] != '/'))
        return fail_line(o, line, "'%s' is not a vertex index", show(tok, n).c_str());
    if (v == 0) return fail_line(o, line, "a face refers to vertex 0 (OBJ counts vertices from 1)");
    if (v > INT_MAX) return fail_line(o, line, "vertex index '%s' is out of range", show(tok, n).c_str());
    return 0;
}

int scan_face(const Out &o, long line, const char *p, const char *end)
{
    const char *tok;
    size_t n;
    int corners = 0;
    while (next_token(&p, end, &tok, &n)) {
        if (scan_corner(o, line, tok, n)) return -1;
        corners++;
    }
    if (corners < 3 || corners > 4)
        return fail_line(o, line, "has a face of %d corner%s (parts take triangles and quads)", corners,
                         corners == 1 ? "" : "s");
    return 0;
}

// One line's check; counts its vertex.
int scan_line(const Out &o, long line, const char *p, const char *end, size_t max_verts, size_t *nverts)
{
    while (p < end && is_blank(*p)) p++;
    if (end - p < 2 || !is_blank(p[1])) return 0;
    if (p[0] == 'v') {
        if (++*nverts > max_verts) return fail_line(o, 0, "has more than %zu vertices", max_verts);
        return scan_vertex(o, line, p + 1, end);
    }
    if (p[0] == 'f') return scan_face(o, line, p + 1, end);
    return 0;
}

// Lines end at \n, \r\n or a lone \r, as tinyobjloader's reader has them.
int scan_text(const Out &o, const std::string &text, size_t max_verts)
{
    const char *s = text.data(), *end = s + text.size();
    size_t nverts = 0;
    for (long line = 1; s < end; line++) {
        const char *e = s;
        while (e < end && *e != '\n' && *e != '\r') e++;
        if (scan_line(o, line, s, e, max_verts, &nverts)) return -1;
        if (e < end && *e == '\r' && e + 1 < end && e[1] == '\n') e++;
        s = e + 1;
    }
    return 0;
}

// The first line of tinyobjloader's error, for the rare one the scan missed.
std::string first_line(const std::string &s)
{
    size_t n = s.find_first_of("\r\n");
    return show(s.data(), n == std::string::npos ? s.size() : n);
}

template <typename T> T *alloc_array(size_t n)
{
    void *p = std::malloc((n ? n : 1) * sizeof(T));
    if (!p) throw std::bad_alloc();
    return static_cast<T *>(p);
}

int copy_vertices(const Out &o, const tinyobj::attrib_t &a, nn_part_obj *out)
{
    size_t n = a.vertices.size() / 3;
    out->pos = alloc_array<float>(3 * n);
    for (size_t i = 0; i < 3 * n; i++) {
        float x = a.vertices[i];
        // The scan saw a decimal number; one beyond float range became inf.
        if (!std::isfinite(x))
            return fail_line(o, 0, "has a non-finite coordinate (vertex %zu is beyond float range)",
                             i / 3 + 1);
        out->pos[i] = x;
    }
    out->nverts = n;
    return 0;
}

int copy_faces(const Out &o, const std::vector<tinyobj::shape_t> &shapes, nn_part_obj *out)
{
    size_t nfaces = 0, nindex = 0;
    for (const tinyobj::shape_t &s : shapes) {
        nfaces += s.mesh.num_face_vertices.size();
        nindex += s.mesh.indices.size();
    }
    out->counts = alloc_array<uint32_t>(nfaces);
    out->index = alloc_array<uint32_t>(nindex);
    for (const tinyobj::shape_t &s : shapes) {
        size_t k = 0;
        for (size_t f = 0; f < s.mesh.num_face_vertices.size(); f++) {
            unsigned c = s.mesh.num_face_vertices[f];
            if (k + c > s.mesh.indices.size()) return fail_line(o, 0, "tinyobjloader returned a short face");
            for (unsigned j = 0; j < c; j++, k++) {
                int v = s.mesh.indices[k].vertex_index;
                // A relative index that reaches back too far comes out negative.
                if (v < 0) return fail_line(o, 0, "a face refers to a vertex before the first");
                if (static_cast<size_t>(v) >= out->nverts)
                    return fail_line(o, 0, "a face refers to vertex %d, but there are %zu", v + 1,
                                     out->nverts);
                out->index[out->nindex++] = static_cast<uint32_t>(v);
            }
            out->counts[out->nfaces++] = c;
        }
    }
    return 0;
}

int parse(const Out &o, const std::string &text, nn_part_obj *out)
{
    tinyobj::ObjReaderConfig config;
    config.triangulate = false; // quads stay quads; nn_part checks the counts
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, std::string(), config))
        return fail_line(o, 0, "tinyobjloader: %s", first_line(reader.Error()).c_str());
    if (copy_vertices(o, reader.GetAttrib(), out)) return -1;
    return copy_faces(o, reader.GetShapes(), out);
}

int read_obj(const Out &o, size_t max_verts, nn_part_obj *out)
{
    std::string text;
    if (read_text(o, &text) || scan_text(o, text, max_verts)) return -1;
    return parse(o, text, out);
}

} // namespace

extern "C" void nn_part_obj_free(nn_part_obj *o)
{
    std::free(o->pos);
    std::free(o->counts);
    std::free(o->index);
    std::memset(o, 0, sizeof *o);
}

extern "C" int nn_part_obj_read(const char *path, size_t max_verts, nn_part_obj *out, char *msg,
                                size_t msg_size)
{
    std::memset(out, 0, sizeof *out);
    Out o = {msg, msg_size, path};
    int rc;
    try {
        rc = read_obj(o, max_verts, out);
    } catch (const std::bad_alloc &) {
        rc = fail_line(o, 0, "out of memory");
    } catch (const std::exception &e) {
        rc = fail_line(o, 0, "cannot read (%s)", e.what());
    } catch (...) {
        rc = fail_line(o, 0, "cannot read (an unknown C++ exception)");
    }
    if (rc) nn_part_obj_free(out);
    return rc;
}
