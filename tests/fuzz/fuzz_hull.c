/* libFuzzer harness: a hull mesh made into a frame (nn_hull_frame, the path of
 * `nurnie frame HULL` and `nurnie run STYLE HULL`), on arbitrary bytes written
 * to a temporary file. The file's extension follows its first bytes, as a
 * user's file would be named: "glTF" is a .glb, "ply" a .ply, anything else
 * an .obj. A mesh it accepts must give a frame the frame parser accepts too
 * (what mesh-to-frame writes is a valid frame, always); one it refuses must
 * say why in one clean line naming the file. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz_check.h"
#include "nn_frame.h"
#include "nn_hull.h"

static char paths[3][256];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    static const char *ext[3] = {"obj", "glb", "ply"};
    const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    for (int i = 0; i < 3; i++)
        snprintf(paths[i], sizeof paths[i], "%s/nurnie-fuzz-hull-%ld.%s", dir, (long)getpid(), ext[i]);
    return 0;
}

static const char *path_for(const uint8_t *data, size_t size)
{
    if (size >= 4 && memcmp(data, "glTF", 4) == 0) return paths[1];
    if (size >= 3 && memcmp(data, "ply", 3) == 0) return paths[2];
    return paths[0];
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = path_for(data, size);
    FILE *fp = fopen(path, "wb");
    FUZZ_REQUIRE(fp != NULL, "cannot write %s", path);
    FUZZ_REQUIRE(fwrite(data, 1, size, fp) == size && fclose(fp) == 0, "cannot write %s", path);
    nn_error err = {{0}};
    char *json = NULL;
    size_t len = 0;
    if (nn_hull_frame(path, &(nn_hull_opts){0}, &json, &len, &err) != 0) {
        FUZZ_REQUIRE(json == NULL, "a refused mesh left its text allocated");
        fuzz_check_message(err.msg, path, 1);
    } else {
        FUZZ_REQUIRE(json != NULL && len == strlen(json), "the frame's text and its length disagree");
        nn_frame *f = nn_frame_parse(json, len, path, &err);
        FUZZ_REQUIRE(f != NULL, "the frame made of an accepted mesh is refused: %s", err.msg);
        FUZZ_REQUIRE(f->nnodes > 0, "a frame of no nodes");
        nn_frame_free(f);
        free(json);
    }
    unlink(path);
    return 0;
}
