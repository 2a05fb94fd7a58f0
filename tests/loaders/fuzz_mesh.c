/* libFuzzer target for tools/mesh.h: any bytes, as OBJ or PLY, must load
   with every index < nverts and finite coordinates, or fail with a message
   naming the input; never crash (ASan/UBSan), never read out of bounds.
   Built with clang:  clang -g -O1 -fsanitize=fuzzer,address,undefined
       tests/loaders/fuzz_mesh.c -o fuzz_mesh -lm ; ./fuzz_mesh tests/loaders/corpus
   With RTRI_FUZZ_REPLAY it is a plain program that runs the files given on
   the command line (CTest: loaders_fuzz_replay over tests/loaders/corpus). */
#include <stdio.h>
#include <stdlib.h>
#include "../../tools/mesh.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);
int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    rtri_mesh m;
    size_t i;
    if (rtri_mesh_load_memory(&m, data, size, "fuzz")) {
        for (i = 0; i < 3 * m.ntris; i++)
            if (m.tri[i] >= m.nverts) abort();
        for (i = 0; i < 3 * m.nverts; i++)
            if (!(fabs(m.pos[i]) <= DBL_MAX)) abort();
        if (m.ntris == 0) abort();
        rtri_mesh_free(&m);
    } else if (m.error[0] == '\0' || strstr(m.error, "fuzz") == NULL || m.pos || m.tri) {
        abort();
    }
    return 0;
}

#ifdef RTRI_FUZZ_REPLAY
int main(int argc, char **argv)
{
    int i, n = 0;
    for (i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        unsigned char *buf;
        long len;
        if (!f) { fprintf(stderr, "cannot open %s\n", argv[i]); return 1; }
        fseek(f, 0, SEEK_END);
        len = ftell(f);
        fseek(f, 0, SEEK_SET);
        buf = (unsigned char *)malloc(len > 0 ? (size_t)len : 1);
        if (!buf || (len > 0 && fread(buf, 1, (size_t)len, f) != (size_t)len)) { fclose(f); free(buf); return 1; }
        fclose(f);
        LLVMFuzzerTestOneInput(buf, (size_t)len);
        free(buf);
        n++;
    }
    printf("loaders fuzz replay: %d inputs, no crash\n", n);
    return n > 0 ? 0 : 1;
}
#endif
