/* nn_hull_bench: what `make bench` prints for mesh to frame. Generates hulls
 * of 10^2 to 10^6 triangles (subdivided boxes: a few large flat regions;
 * UV domes: every face of the dome its own curved region, on a flat base, as
 * a hull that is curved all over has nothing to carry detail and is refused), writes each as OBJ in a
 * scratch folder as a user's tool would, and times nn_hull_frame on it beside
 * a baseline measured in the same run: reading the same file into a mesh
 * (nn_hull_read), which is linear. Prints the growth exponent between sizes
 * (1 is linear, n log n a little above). Asserts nothing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "nn_hull.h"
#include "nn_hull_read.h"

/* CPU seconds of this (single) thread: the machine the figures come from is
 * shared, and wall-clock time there measures the neighbours too. */
static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* A box 200 x 100 x 400, each face an n x n grid: 12 n^2 triangles. */
static int write_box(FILE *f, int n)
{
    const double lo[3] = {-100, -50, -200}, hi[3] = {100, 50, 200};
    int base = 1, tris = 0;
    for (int face = 0; face < 6; face++) {
        int ax = face / 2, side = face % 2, a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
        for (int i = 0; i <= n; i++)
            for (int j = 0; j <= n; j++) {
                double p[3];
                p[ax] = side ? hi[ax] : lo[ax];
                p[a1] = lo[a1] + (hi[a1] - lo[a1]) * i / n;
                p[a2] = lo[a2] + (hi[a2] - lo[a2]) * j / n;
                fprintf(f, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
            }
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                int v00 = base + i * (n + 1) + j, v10 = v00 + n + 1, v01 = v00 + 1, v11 = v10 + 1;
                if (side) fprintf(f, "f %d %d %d\nf %d %d %d\n", v00, v10, v11, v00, v11, v01);
                else fprintf(f, "f %d %d %d\nf %d %d %d\n", v00, v11, v10, v00, v01, v11);
                tris += 2;
            }
        base += (n + 1) * (n + 1);
    }
    return tris;
}

/* A UV sphere of radius 100, nu around and nv pole to pole, with its lower
 * half pressed flat into a disc at z = 0: a dome. */
static int write_sphere(FILE *f, int nu, int nv)
{
    int tris = 0;
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i < nu; i++) {
            double th = M_PI * j / nv, ph = 2 * M_PI * i / nu;
            fprintf(f, "v %.9g %.9g %.9g\n", 100 * sin(th) * cos(ph), 100 * sin(th) * sin(ph), fmax(0, 100 * cos(th)));
        }
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            int a = 1 + j * nu + i, c = 1 + j * nu + (i + 1) % nu, d = a + nu, e = c + nu;
            if (j > 0) fprintf(f, "f %d %d %d\n", a, d, c), tris++;
            if (j < nv - 1) fprintf(f, "f %d %d %d\n", c, d, e), tris++;
        }
    return tris;
}

typedef struct row {
    int tris;
    double read, frame;
    size_t bytes;
} row;

static int measure(const char *path, row *r)
{
    nn_error err = {{0}};
    /* Best of a few for the small ones, one run for the large. */
    int reps = r->tris < 20000 ? 7 : r->tris < 500000 ? 3 : 1;
    r->read = r->frame = INFINITY;
    for (int k = 0; k < reps; k++) {
        nn_hull_mesh m = {0};
        double t0 = now();
        if (nn_hull_read(path, &m, &err)) return fprintf(stderr, "nn_hull_bench: %s\n", err.msg), -1;
        double t1 = now();
        nn_hull_mesh_free(&m);
        char *json = NULL;
        size_t len = 0;
        double t2 = now();
        if (nn_hull_frame(path, NULL, &json, &len, &err)) return fprintf(stderr, "nn_hull_bench: %s\n", err.msg), -1;
        double t3 = now();
        free(json);
        r->read = fmin(r->read, t1 - t0);
        r->frame = fmin(r->frame, t3 - t2);
        r->bytes = len;
    }
    return 0;
}

int main(int argc, char **argv)
{
    int quick = argc > 1 && !strcmp(argv[1], "--quick");
    char dir[] = "/tmp/nn_hull_bench.XXXXXX";
    if (!mkdtemp(dir)) return perror("mkdtemp"), 1;
    char path[256];
    snprintf(path, sizeof path, "%s/hull.obj", dir);
    static const int box_n[] = {3, 9, 29, 91, 289};
    static const int sph[][2] = {{10, 6}, {32, 16}, {100, 51}, {316, 159}, {1000, 501}};
    int sizes = quick ? 4 : 5;
    printf("mesh to frame (nn_hull_frame on an OBJ file), 1 thread, CPU seconds; baseline: reading the same file (nn_hull_read)\n");
    printf("%-8s %9s %10s %10s %8s %10s %10s %9s\n", "hull", "triangles", "read/s", "frame/s", "ratio", "us/tri",
           "JSON MB", "exponent");
    for (int kind = 0; kind < 2; kind++) {
        row prev = {0};
        for (int s = 0; s < sizes; s++) {
            FILE *f = fopen(path, "w");
            if (!f) return perror(path), 1;
            row r = {0};
            r.tris = kind ? write_sphere(f, sph[s][0], sph[s][1]) : write_box(f, box_n[s]);
            fclose(f);
            if (measure(path, &r)) break;
            char ex[16] = "";
            if (prev.tris) snprintf(ex, sizeof ex, "%.2f", log(r.frame / prev.frame) / log((double)r.tris / prev.tris));
            printf("%-8s %9d %10.4f %10.4f %7.1fx %10.2f %10.2f %9s\n", kind ? "dome" : "box", r.tris, r.read, r.frame,
                   r.frame / r.read, 1e6 * r.frame / r.tris, r.bytes / 1e6, ex);
            fflush(stdout);
            prev = r;
        }
    }
    printf("exponent: log(time ratio) / log(size ratio) from the row above; 1 is linear\n");
    unlink(path);
    rmdir(dir);
    return 0;
}
