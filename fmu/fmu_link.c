/* fmu_link.c - one instance's worker process (see fmu_link.h).
 *
 * The worker is started with posix_spawn() and a socketpair: its end on
 * FMU_WORKER_FD, stdin /dev/null, stdout onto stderr (it prints nothing
 * but a fault report; nothing may reach the importer's stdout). Our end is
 * close-on-exec, so a worker started for another instance does not hold
 * it open, and written with MSG_NOSIGNAL, so a dead worker gives EPIPE
 * here instead of SIGPIPE in the importer (whose signal dispositions an FMU
 * must not change). */
#include "fmu_link.h"

#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fmi2/fmi2Functions.h"


#define WORKER_NAME "rtrotor_worker"

int fmu_link_worker_path(char *path, size_t n, char *why, size_t why_n)
{
    Dl_info info;
    if (dladdr((const void *)&fmi2Instantiate, &info) == 0 || info.dli_fname == NULL) {
        snprintf(why, why_n, "cannot find the FMU's own shared object (dladdr)");
        return -1;
    }
    const char *slash = strrchr(info.dli_fname, '/');
    const int dir_len = slash ? (int)(slash - info.dli_fname) : 1;
    const char *dir = slash ? info.dli_fname : ".";
    const int w = snprintf(path, n, "%.*s/%s", dir_len, dir, WORKER_NAME);
    if (w < 0 || (size_t)w >= n) {
        snprintf(why, why_n, "the path of %s is too long", WORKER_NAME);
        return -1;
    }
    return 0;
}

/* What became of the worker, once it is gone (reaped here). */
static void reap(fmu_link_t *l, const char *what)
{
    int st = 0;
    pid_t r;
    do
        r = waitpid(l->pid, &st, 0);
    while (r < 0 && errno == EINTR);
    if (r == l->pid && WIFSIGNALED(st))
        snprintf(l->why, sizeof l->why,
                 "the model's worker process %ld %s: killed by signal %d (%s)", (long)l->pid, what,
                 WTERMSIG(st), strsignal(WTERMSIG(st)));
    else if (r == l->pid && WIFEXITED(st))
        snprintf(l->why, sizeof l->why,
                 "the model's worker process %ld %s: it exited with status %d%s", (long)l->pid,
                 what, WEXITSTATUS(st),
                 WEXITSTATUS(st) == 3 ? " (its fault handler: see its report on stderr)" : "");
    else
        snprintf(l->why, sizeof l->why, "the model's worker process %ld %s (status unknown: %s)",
                 (long)l->pid, what, r < 0 ? strerror(errno) : "not reaped");
    l->pid = 0;
}

static void close_fd(fmu_link_t *l)
{
    if (l->fd >= 0)
        close(l->fd);
    l->fd = -1;
}

int fmu_link_start(fmu_link_t *l, const char *path)
{
    l->pid = 0;
    l->fd = -1;
    l->why[0] = '\0';
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
        snprintf(l->why, sizeof l->why, "socketpair: %s", strerror(errno));
        return -1;
    }
    /* the child's end above the descriptors the child's file actions set
     * (0, 1, FMU_WORKER_FD): dup2 onto itself would leave it close-on-exec,
     * and an importer without stdin would have it at 0 */
    if (sv[1] <= FMU_WORKER_FD) {
        const int moved = fcntl(sv[1], F_DUPFD_CLOEXEC, FMU_WORKER_FD + 1);
        close(sv[1]);
        sv[1] = moved;
    }
    posix_spawn_file_actions_t fa;
    posix_spawnattr_t at;
    posix_spawn_file_actions_init(&fa);
    posix_spawnattr_init(&at);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, 2, 1);
    posix_spawn_file_actions_adddup2(&fa, sv[1], FMU_WORKER_FD);
    sigset_t none, dfl;
    sigemptyset(&none);
    sigemptyset(&dfl);
    sigaddset(&dfl, SIGPIPE);
    posix_spawnattr_setsigmask(&at, &none);
    posix_spawnattr_setsigdefault(&at, &dfl);
    posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    char *const argv[] = { (char *)WORKER_NAME, NULL };
    pid_t pid;
    const int rc = sv[1] < 0 ? EMFILE : posix_spawn(&pid, path, &fa, &at, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&at);
    if (sv[1] >= 0)
        close(sv[1]);
    if (rc != 0) {
        close(sv[0]);
        snprintf(l->why, sizeof l->why, "cannot start the model's worker %.300s: %s", path,
                 strerror(rc));
        return -1;
    }
    l->pid = pid;
    l->fd = sv[0];
    return 0;
}

static int xfer(int fd, void *buf, size_t n, int out)
{
    char *p = buf;
    while (n > 0) {
        const ssize_t k = out ? send(fd, p, n, MSG_NOSIGNAL) : recv(fd, p, n, 0);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        p += k;
        n -= (size_t)k;
    }
    return 0;
}

int fmu_link_call(fmu_link_t *l, fmu_req_t *q, fmu_resp_t *r)
{
    if (l->fd < 0 || l->pid == 0) {
        if (l->why[0] == '\0')
            snprintf(l->why, sizeof l->why, "the model's worker is not running");
        return -1;
    }
    q->magic = FMU_IPC_MAGIC;
    q->version = FMU_IPC_VERSION;
    const int sent = xfer(l->fd, q, sizeof *q, 1) == 0;
    if (sent && xfer(l->fd, r, sizeof *r, 0) == 0) {
        if (r->magic == FMU_IPC_MAGIC && r->version == FMU_IPC_VERSION && r->op == q->op &&
            r->n_ch <= FMU_IPC_MAX_CH) {
            r->msg[sizeof r->msg - 1] = '\0';
            return 0;
        }
        close_fd(l);
        kill(l->pid, SIGKILL); /* ours, and no longer speaking the protocol */
        reap(l, "answered garbage and was ended");
        return -1;
    }
    close_fd(l);
    reap(l, sent ? "ended during the request" : "had ended before the request");
    return -1;
}

void fmu_link_stop(fmu_link_t *l)
{
    if (l->fd >= 0 && l->pid != 0) {
        fmu_req_t q;
        memset(&q, 0, sizeof q);
        q.magic = FMU_IPC_MAGIC;
        q.version = FMU_IPC_VERSION;
        q.op = FMU_OP_QUIT;
        (void)xfer(l->fd, &q, sizeof q, 1);
    }
    close_fd(l); /* end of file for the worker in any case */
    if (l->pid != 0)
        reap(l, "ended");
}
