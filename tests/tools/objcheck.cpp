// nn_objcheck: reads an OBJ back the way other tools do (tinyobjloader) and
// checks what a viewer would trip over: counts, non-finite vertices, missing
// materials or MTL, and faces that point into their own piece.
//
//   nn_objcheck FILE.obj [--expect-objects N] [--expect-faces N] [--allow-no-mtl]
//                        [--require-uvs]
//
// Prints "objects=N faces=N vertices=N materials=N texcoords=N". Exit 0 when
// all is well, 1 listing the first problems otherwise, 2 when the file cannot
// be loaded.
//
// Texture coordinates: when any face corner has one, every corner must, each
// naming an existing, finite vt (with --require-uvs, a file without them fails).
//
// A piece is a set of faces connected through shared vertex indices. Each face
// of a piece must face away from the piece's centroid (the mean of its
// vertices): Newell normal . (face centroid - piece centroid) > 0. That holds
// for the engine's primitives, which are convex and open only at the bottom. A
// piece lying in one plane has no inside; there all faces must agree instead.

#include <tiny_obj_loader.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

const int kMaxReported = 10;

struct Vec {
    double x, y, z;
};

Vec sub(Vec a, Vec b) { return Vec{a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double len(Vec a) { return std::sqrt(dot(a, a)); }

struct Face {
    size_t shape, index; // for messages
    int material;
    std::vector<int> v;  // vertex indices
    std::vector<int> vt; // texcoord indices, -1 where a corner has none
};

struct Report {
    int problems = 0;
    void fail(const std::string &what)
    {
        if (problems++ < kMaxReported) std::fprintf(stderr, "nn_objcheck: %s\n", what.c_str());
    }
};

struct Options {
    const char *path = nullptr;
    long objects = -1, faces = -1;
    bool allow_no_mtl = false;
    bool require_uvs = false;
};

bool parse_count(const char *s, long *out)
{
    char *end;
    long v = std::strtol(s, &end, 10);
    if (end == s || *end || v < 0) return false;
    *out = v;
    return true;
}

bool parse_args(int argc, char **argv, Options *o)
{
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        if (a == "--expect-objects" && i + 1 < argc) {
            if (!parse_count(argv[++i], &o->objects)) return false;
        } else if (a == "--expect-faces" && i + 1 < argc) {
            if (!parse_count(argv[++i], &o->faces)) return false;
        } else if (a == "--allow-no-mtl") {
            o->allow_no_mtl = true;
        } else if (a == "--require-uvs") {
            o->require_uvs = true;
        } else if (a.size() > 1 && a[0] == '-') {
            return false;
        } else if (o->path) {
            return false;
        } else {
            o->path = argv[i];
        }
    }
    return o->path != nullptr;
}

std::string dir_of(const std::string &path)
{
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// What tinyobjloader is lenient about, read from the text itself: the mtllib
// files exist, every usemtl names a loaded material, every coordinate parses
// to a finite number.
void scan_text(const Options &o, const std::vector<tinyobj::material_t> &mats, Report *r)
{
    std::ifstream in(o.path);
    std::set<std::string> known;
    for (const auto &m : mats) known.insert(m.name);
    std::string line;
    bool mtllib = false;
    for (long no = 1; std::getline(in, line); no++) {
        std::istringstream ls(line);
        std::string key, arg;
        ls >> key;
        if (key == "mtllib") {
            mtllib = true;
            while (ls >> arg) {
                std::ifstream f(dir_of(o.path) + arg);
                if (!f) r->fail("line " + std::to_string(no) + ": MTL file '" + arg + "' not found");
            }
        } else if (key == "usemtl") {
            ls >> arg;
            if (!known.count(arg))
                r->fail("line " + std::to_string(no) + ": material '" + arg + "' is not in the MTL");
        } else if (key == "v") {
            for (int k = 0; k < 3; k++) {
                ls >> arg;
                char *end;
                double x = std::strtod(arg.c_str(), &end);
                if (arg.empty() || *end || !std::isfinite(x))
                    r->fail("line " + std::to_string(no) + ": vertex coordinate '" + arg + "' is not a finite number");
            }
        }
    }
    if (!mtllib && !o.allow_no_mtl) r->fail("no mtllib line: the MTL is missing");
}

std::vector<Face> collect_faces(const std::vector<tinyobj::shape_t> &shapes)
{
    std::vector<Face> faces;
    for (size_t s = 0; s < shapes.size(); s++) {
        const tinyobj::mesh_t &m = shapes[s].mesh;
        size_t at = 0;
        for (size_t f = 0; f < m.num_face_vertices.size(); f++) {
            Face face{s, f, m.material_ids.empty() ? -1 : m.material_ids[f], {}, {}};
            for (unsigned k = 0; k < m.num_face_vertices[f]; k++) {
                face.v.push_back(m.indices[at + k].vertex_index);
                face.vt.push_back(m.indices[at + k].texcoord_index);
            }
            at += m.num_face_vertices[f];
            faces.push_back(face);
        }
    }
    return faces;
}

int find(std::vector<int> &parent, int i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

// Piece id per face, through a union-find over vertex indices.
std::vector<int> pieces_of(const std::vector<Face> &faces, size_t nverts)
{
    std::vector<int> parent(nverts);
    for (size_t i = 0; i < nverts; i++) parent[i] = (int)i;
    for (const Face &f : faces)
        for (size_t k = 1; k < f.v.size(); k++) parent[find(parent, f.v[k])] = find(parent, f.v[0]);
    std::vector<int> piece;
    for (const Face &f : faces) piece.push_back(find(parent, f.v[0]));
    return piece;
}

struct Geometry {
    const std::vector<tinyobj::real_t> &v;
    Vec at(int i) const { return Vec{v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

    Vec newell(const Face &f) const
    {
        Vec n{0, 0, 0};
        for (size_t k = 0; k < f.v.size(); k++) {
            Vec a = at(f.v[k]), b = at(f.v[(k + 1) % f.v.size()]);
            n.x += (a.y - b.y) * (a.z + b.z);
            n.y += (a.z - b.z) * (a.x + b.x);
            n.z += (a.x - b.x) * (a.y + b.y);
        }
        return n;
    }

    Vec centroid(const std::vector<int> &idx) const
    {
        Vec c{0, 0, 0};
        for (int i : idx) c = Vec{c.x + at(i).x, c.y + at(i).y, c.z + at(i).z};
        double k = idx.empty() ? 1 : 1.0 / idx.size();
        return Vec{c.x * k, c.y * k, c.z * k};
    }
};

std::string face_name(const std::vector<tinyobj::shape_t> &shapes, const Face &f)
{
    return "object '" + shapes[f.shape].name + "' face " + std::to_string(f.index + 1);
}

// A closed piece (every edge walked once each way: consistent winding) faces
// outward exactly when its signed volume is positive, convex or not (a bent
// pipe is not convex, so the centroid test below would not do).
bool closed_piece(const std::vector<const Face *> &faces)
{
    std::map<std::pair<int, int>, int> walked;
    for (const Face *f : faces)
        for (size_t k = 0; k < f->v.size(); k++) walked[{f->v[k], f->v[(k + 1) % f->v.size()]}]++;
    for (const auto &e : walked)
        if (e.second != 1 || walked.count({e.first.second, e.first.first}) == 0) return false;
    return true;
}

double signed_volume(const Geometry &g, const std::vector<const Face *> &faces)
{
    double v = 0;
    for (const Face *f : faces)
        for (size_t k = 1; k + 1 < f->v.size(); k++) {
            Vec a = g.at(f->v[0]), b = g.at(f->v[k]), c = g.at(f->v[k + 1]);
            v += a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
        }
    return v / 6;
}

// One piece: a closed one has a positive volume; an open one (a primitive
// standing on the hull) has faces pointing away from its centroid, or, for a
// flat piece, all the same way.
void check_piece(const Geometry &g, const std::vector<tinyobj::shape_t> &shapes,
                 const std::vector<const Face *> &faces, Report *r)
{
    if (closed_piece(faces)) {
        if (!(signed_volume(g, faces) > 0)) r->fail(face_name(shapes, *faces[0]) + ": a closed piece turned inside out");
        return;
    }
    std::set<int> uniq;
    for (const Face *f : faces) uniq.insert(f->v.begin(), f->v.end());
    std::vector<int> verts(uniq.begin(), uniq.end());
    Vec c = g.centroid(verts);
    Vec n0{0, 0, 0};
    double size = 0;
    for (int i : verts) size = std::fmax(size, len(sub(g.at(i), c)));
    for (const Face *f : faces)
        if (len(n0) == 0) n0 = g.newell(*f);
    bool flat = len(n0) > 0;
    for (int i : verts)
        if (flat && std::fabs(dot(sub(g.at(i), c), n0)) > 1e-6 * size * len(n0)) flat = false;
    for (const Face *f : faces) {
        Vec n = g.newell(*f);
        double d = flat ? dot(n, n0) : dot(n, sub(g.centroid(f->v), c));
        if (len(n) == 0) r->fail(face_name(shapes, *f) + ": degenerate (no area)");
        else if (!(d > 0))
            r->fail(face_name(shapes, *f) + (flat ? ": wound against the rest of its flat piece"
                                                  : ": faces inward (normal . outward = " +
                                                        std::to_string(d) + ")"));
    }
}

void check_outward(const tinyobj::attrib_t &a, const std::vector<tinyobj::shape_t> &shapes,
                   const std::vector<Face> &faces, Report *r)
{
    size_t nverts = a.vertices.size() / 3;
    for (const Face &f : faces)
        for (int i : f.v)
            if (i < 0 || (size_t)i >= nverts) {
                r->fail(face_name(shapes, f) + ": vertex index out of range");
                return;
            }
    std::vector<int> piece = pieces_of(faces, nverts);
    std::map<int, std::vector<const Face *>> by_piece;
    for (size_t i = 0; i < faces.size(); i++) by_piece[piece[i]].push_back(&faces[i]);
    Geometry g{a.vertices};
    for (const auto &p : by_piece) check_piece(g, shapes, p.second, r);
}

void check_values(const tinyobj::attrib_t &a, const std::vector<tinyobj::shape_t> &shapes,
                  const std::vector<Face> &faces, size_t nmats, Report *r)
{
    for (size_t i = 0; i < a.vertices.size(); i++)
        if (!std::isfinite(a.vertices[i])) {
            r->fail("vertex " + std::to_string(i / 3 + 1) + " is not finite");
            break;
        }
    for (const Face &f : faces)
        if (f.material >= (int)nmats || (f.material < 0 && nmats > 0)) {
            r->fail(face_name(shapes, f) + ": no material (missing from the MTL?)");
            break;
        }
}

// Every corner with a texcoord, or none at all; each one existing and finite.
void check_uvs(const Options &o, const tinyobj::attrib_t &a, const std::vector<tinyobj::shape_t> &shapes,
               const std::vector<Face> &faces, Report *r)
{
    size_t ntex = a.texcoords.size() / 2, with = 0, corners = 0;
    for (size_t i = 0; i < a.texcoords.size(); i++)
        if (!std::isfinite(a.texcoords[i])) {
            r->fail("texcoord " + std::to_string(i / 2 + 1) + " is not finite");
            break;
        }
    for (const Face &f : faces)
        for (int t : f.vt) {
            corners++;
            if (t < 0) continue;
            with++;
            if ((size_t)t >= ntex) {
                r->fail(face_name(shapes, f) + ": texcoord index out of range");
                return;
            }
        }
    if (with > 0 && with < corners)
        r->fail(std::to_string(corners - with) + " of " + std::to_string(corners) + " face corners have no texcoord");
    if (o.require_uvs && with == 0 && corners > 0) r->fail("no texture coordinates (vt) on the faces");
}

void check_counts(const Options &o, size_t objects, size_t faces, Report *r)
{
    if (o.objects >= 0 && (size_t)o.objects != objects)
        r->fail("expected " + std::to_string(o.objects) + " objects, found " + std::to_string(objects));
    if (o.faces >= 0 && (size_t)o.faces != faces)
        r->fail("expected " + std::to_string(o.faces) + " faces, found " + std::to_string(faces));
}

// Counted by name, not by shape: this tinyobjloader keeps one shape per `o`,
// but others cut an object into one shape per material.
size_t count_objects(const std::vector<tinyobj::shape_t> &shapes)
{
    std::set<std::string> names;
    for (const auto &s : shapes) names.insert(s.name);
    return names.size();
}

} // namespace

int main(int argc, char **argv)
{
    Options o;
    if (!parse_args(argc, argv, &o)) {
        std::fprintf(stderr, "usage: nn_objcheck FILE.obj [--expect-objects N] [--expect-faces N] [--allow-no-mtl] "
                             "[--require-uvs]\n");
        return 2;
    }
    tinyobj::ObjReaderConfig config;
    config.triangulate = false; // quads stay quads
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(o.path, config)) {
        std::fprintf(stderr, "nn_objcheck: %s: cannot load: %s\n", o.path, reader.Error().c_str());
        return 2;
    }
    const tinyobj::attrib_t &a = reader.GetAttrib();
    const auto &shapes = reader.GetShapes();
    const auto &mats = reader.GetMaterials();
    std::vector<Face> faces = collect_faces(shapes);
    size_t objects = count_objects(shapes);
    std::printf("objects=%zu faces=%zu vertices=%zu materials=%zu texcoords=%zu\n", objects, faces.size(),
                a.vertices.size() / 3, mats.size(), a.texcoords.size() / 2);
    Report r;
    scan_text(o, mats, &r);
    check_values(a, shapes, faces, mats.size(), &r);
    check_counts(o, objects, faces.size(), &r);
    check_uvs(o, a, shapes, faces, &r);
    check_outward(a, shapes, faces, &r);
    if (r.problems > kMaxReported)
        std::fprintf(stderr, "nn_objcheck: ... and %d more\n", r.problems - kMaxReported);
    // Only when failing: on a good file they are noise, on a bad one a clue.
    if (r.problems && !reader.Warning().empty())
        std::fprintf(stderr, "nn_objcheck: tinyobjloader says:\n%s", reader.Warning().c_str());
    return r.problems ? 1 : 0;
}
