/* fmu_link.h - the shared object's side of one instance's worker process:
 * start it, one request and its response at a time, stop it (fmu_ipc.h).
 * Everything lives in the caller's fmu_link_t: no state of its own. */
#ifndef RTROTOR_FMU_LINK_H
#define RTROTOR_FMU_LINK_H

#include <stddef.h>
#include <sys/types.h>

#include "fmu_ipc.h"

typedef struct {
    pid_t pid;                   /* the worker, 0: none */
    int fd;                      /* our end of its socket, -1: none */
    char why[FMU_IPC_MSG + 160]; /* why the last call failed */
} fmu_link_t;

/* The worker program beside this shared object (the directory dladdr()
 * names for it): 0, or -1 with a reason in why. */
int fmu_link_worker_path(char *path, size_t n, char *why, size_t why_n);

/* Start the worker at path with its socket on FMU_WORKER_FD. 0, or -1 with
 * the reason in l->why (nothing left running). */
int fmu_link_start(fmu_link_t *l, const char *path);

/* Send q (its magic and version filled in here), wait for the response.
 * 0; -1 if the worker is gone or answered garbage: l->why says how (exit
 * status or signal), the worker is reaped and the link is closed. */
int fmu_link_call(fmu_link_t *l, fmu_req_t *q, fmu_resp_t *r);

/* Ask the worker to end, close the socket, reap it. Idempotent. */
void fmu_link_stop(fmu_link_t *l);

#endif
