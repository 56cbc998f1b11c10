/* fmu_load.c - unpack and load an FMU (see fmu_load.h). */
#include "fmu_load.h"

#include <dlfcn.h>
#include <errno.h>
#include <ftw.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>


int fmu_unpack(const char *fmu, char *dir, size_t dir_n, char *err, size_t err_n)
{
    if (snprintf(dir, dir_n, "/tmp/rtrotor-fmu.XXXXXX") >= (int)dir_n || mkdtemp(dir) == NULL) {
        snprintf(err, err_n, "mkdtemp: %s", strerror(errno));
        return -1;
    }
    char a0[] = "unzip", a1[] = "-q", a2[] = "-o", a4[] = "-d";
    char *const argv[] = { a0, a1, a2, (char *)fmu, a4, dir, NULL };
    pid_t pid;
    const int rc = posix_spawnp(&pid, "unzip", NULL, NULL, argv, environ);
    if (rc != 0) {
        snprintf(err, err_n, "cannot run unzip: %s", strerror(rc));
        return -1;
    }
    int st;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
        snprintf(err, err_n, "unzip %s failed (status %d)", fmu, st);
        return -1;
    }
    return 0;
}

int fmu_lib_open(fmu_lib_t *lib, const char *dir, const char *model_identifier, char *err,
                 size_t err_n)
{
    char path[4096];
    memset(lib, 0, sizeof *lib);
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, model_identifier);
    lib->dl = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (lib->dl == NULL) {
        snprintf(err, err_n, "dlopen: %s", dlerror());
        return -1;
    }
    int missing = 0;
    err[0] = '\0';
#define FIND(f) \
    do { \
        *(void **)&lib->f = dlsym(lib->dl, "fmi2" #f); \
        if (lib->f == NULL) { \
            missing++; \
            size_t l = strlen(err); \
            snprintf(err + l, err_n - l, "%sfmi2" #f, missing > 1 ? ", " : "no "); \
        } \
    } while (0)
    FIND(GetTypesPlatform);
    FIND(GetVersion);
    FIND(SetDebugLogging);
    FIND(Instantiate);
    FIND(FreeInstance);
    FIND(SetupExperiment);
    FIND(EnterInitializationMode);
    FIND(ExitInitializationMode);
    FIND(Terminate);
    FIND(Reset);
    FIND(GetReal);
    FIND(GetInteger);
    FIND(GetBoolean);
    FIND(GetString);
    FIND(SetReal);
    FIND(SetInteger);
    FIND(SetBoolean);
    FIND(SetString);
    FIND(GetFMUstate);
    FIND(SetFMUstate);
    FIND(FreeFMUstate);
    FIND(SerializedFMUstateSize);
    FIND(SerializeFMUstate);
    FIND(DeSerializeFMUstate);
    FIND(GetDirectionalDerivative);
    FIND(SetRealInputDerivatives);
    FIND(GetRealOutputDerivatives);
    FIND(DoStep);
    FIND(CancelStep);
    FIND(GetStatus);
    FIND(GetRealStatus);
    FIND(GetIntegerStatus);
    FIND(GetBooleanStatus);
    FIND(GetStringStatus);
#undef FIND
    if (missing) {
        dlclose(lib->dl);
        lib->dl = NULL;
        return -1;
    }
    return 0;
}

void fmu_lib_close(fmu_lib_t *lib)
{
    if (lib->dl)
        dlclose(lib->dl);
    lib->dl = NULL;
}

static int rm_one(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb;
    (void)flag;
    (void)ftw;
    return remove(path);
}

void fmu_remove_tree(const char *dir)
{
    if (dir[0] != '\0' && strncmp(dir, "/tmp/rtrotor-fmu.", 17) == 0)
        (void)nftw(dir, rm_one, 16, FTW_DEPTH | FTW_PHYS);
}
