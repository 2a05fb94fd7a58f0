/* cpu_gate FEATURE PROGRAM [ARGS...] - runs PROGRAM only where the CPU (and
   the OS) supports FEATURE (a __builtin_cpu_supports name, e.g. avx512f);
   elsewhere prints SKIPPED and exits 77, which CTest's SKIP_RETURN_CODE
   reports as skipped, never as passed.  Built with the default flags, so
   it runs on every x86 CPU; PROGRAM may then use the instructions from its
   first one on (a check inside it could come too late). */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static int supports(const char *f)
{
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
    __builtin_cpu_init();
    if (!strcmp(f, "avx2")) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    if (!strcmp(f, "avx512f")) return __builtin_cpu_supports("avx512f");
    if (!strcmp(f, "avx512vl")) return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
#endif
    (void)f;
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: cpu_gate FEATURE PROGRAM [ARGS...]\n");
        return 2;
    }
    if (!supports(argv[1])) {
        printf("SKIPPED: this CPU lacks %s; %s not run\n", argv[1], argv[2]);
        return 77;
    }
    fflush(stdout);
    execv(argv[2], argv + 2);
    perror("cpu_gate: execv");
    return 2;
}
