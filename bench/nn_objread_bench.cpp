// nn_objread_bench: the engine's OBJ reader (nn_obj_read, what `nurnie render`
// reads a .obj with) beside tinyobjloader's LoadObj (Debian's
// libtinyobjloader, triangulating, no MTL) on the same file, read once more
// by each to warm the page cache. Prints wall seconds, MB/s, CPU seconds (of
// every thread) and the triangles each got. Asserts nothing but that both read the file.
//
// usage: nn_objread_bench FILE.obj [THREADS...]   (default: 1 and every core)

#include <tiny_obj_loader.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <time.h>
#include <vector>

extern "C" {
#include "nn_obj.h"
#include "nn_pool.h"
}

static double now()
{
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Seconds of CPU, every thread's: beside the wall clock on a shared machine.
static double cpu()
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double file_mb(const char *path)
{
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    return f ? (double)f.tellg() / 1e6 : 0;
}

// Reads every byte once, so that neither reader pays for the disk.
static void warm(const char *path)
{
    std::FILE *f = std::fopen(path, "rb");
    if (!f) return;
    static char buf[1 << 20];
    while (std::fread(buf, 1, sizeof buf, f) > 0) {
    }
    std::fclose(f);
}

static int ours(const char *path, int threads, double mb)
{
    nn_tris t;
    nn_error err = {{0}};
    double t0 = now(), c0 = cpu();
    if (nn_obj_read_threads(path, threads, &t, &err)) {
        std::fprintf(stderr, "nn_objread_bench: %s\n", err.msg);
        return -1;
    }
    double s = now() - t0, c = cpu() - c0;
    std::printf("%-28s %8.2f s %8.0f MB/s %8.2f s CPU %12zu triangles %10zu vertices\n",
                ("nn_obj_read, " + std::to_string(threads) + (threads == 1 ? " thread" : " threads")).c_str(), s,
                mb / s, c, t.ntris, t.nverts);
    nn_tris_free(&t);
    return 0;
}

static int tiny(const char *path, double mb)
{
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    double t0 = now(), c0 = cpu();
    // No MTL: the folder given is one where none is found, as ours reads
    // only the Kd of a small file.
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path, "/nonexistent/", true);
    double s = now() - t0, c = cpu() - c0;
    if (!ok) {
        std::fprintf(stderr, "nn_objread_bench: tinyobjloader: %s\n", err.c_str());
        return -1;
    }
    size_t ntris = 0;
    for (const auto &sh : shapes) ntris += sh.mesh.num_face_vertices.size();
    std::printf("%-28s %8.2f s %8.0f MB/s %8.2f s CPU %12zu triangles %10zu vertices\n", "tinyobjloader LoadObj", s,
                mb / s, c, ntris, attrib.vertices.size() / 3);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: nn_objread_bench FILE.obj [THREADS...]\n");
        return 2;
    }
    const char *path = argv[1];
    double mb = file_mb(path);
    std::vector<int> threads;
    for (int i = 2; i < argc; i++) threads.push_back(std::atoi(argv[i]));
    if (threads.empty()) {
        threads.push_back(1);
        if (nn_pool_cores() > 1) threads.push_back(nn_pool_cores());
    }
    warm(path);
    std::printf("reading %s (%.0f MB), page cache warm\n", path, mb);
    if (tiny(path, mb)) return 1;
    for (int n : threads)
        if (ours(path, n, mb)) return 1;
    return 0;
}
