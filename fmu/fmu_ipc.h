/* fmu_ipc.h - the requests and responses between the FMU's shared object
 * (fmu/fmu.c, in the importer's process) and its worker (fmu/fmu_worker.c,
 * one process per instance, running the firmware's host build).
 *
 * One fixed-size request, then one fixed-size response, over a local
 * stream socket (socketpair). Both sides are built by the same compiler for
 * the same machine from this header, so the structs go as they lie in
 * memory; the magic word and the version catch a worker of another build.
 * Values are in the FMU's units (modelDescription.xml): inputs in m/s and
 * deg, outputs in the catalog's units (struct/sensors.h). */
#ifndef RTROTOR_FMU_IPC_H
#define RTROTOR_FMU_IPC_H

#include <stdint.h>

#define FMU_IPC_MAGIC 0x31555446u /* "FTU1" little-endian */
#define FMU_IPC_VERSION 1u
#define FMU_IPC_MAX_CH 96u /* outputs carried (the catalog has ROTOR_SENSOR_COUNT) */
#define FMU_IPC_MSG 256u   /* a reason, NUL-terminated */
#define FMU_N_INPUTS 9u    /* tunnel, shaft, collective, cyclic 1c, 1s, 4 x blade pitch */

typedef enum {
    FMU_OP_HELLO = 1,   /* -> version, channel count */
    FMU_OP_CHECK = 2,   /* before the IC: would these parameters and inputs be accepted? */
    FMU_OP_INIT = 3,    /* configure and run the IC (model in IC mode): outputs of the IC */
    FMU_OP_OPERATE = 4, /* IC -> OPERATE */
    FMU_OP_SET = 5,     /* after the IC: the inputs in in_mask, taken by the next step */
    FMU_OP_STEP = 6,    /* n_steps model steps */
    FMU_OP_QUIT = 7,    /* end the worker (no response) */
} fmu_op_t;

typedef enum {
    FMU_RC_OK = 0,
    FMU_RC_REFUSED = 1, /* the request was refused and changed nothing: msg says why */
    FMU_RC_HALTED = 2,  /* STEP: the model left OPERATE (fault or safety trip) after
                         * steps_done of the steps asked for: msg says why */
    FMU_RC_BAD = 3,     /* a request the worker cannot take (protocol or sequence) */
} fmu_rc_t;

typedef struct {
    uint32_t magic, version, op;
    uint32_t n_steps;                     /* STEP */
    int32_t scenario, rpm, steps_per_rev; /* CHECK, INIT */
    uint32_t in_mask;        /* bit i: in[i] is given (else the scenario's, or as is) */
    double in[FMU_N_INPUTS]; /* CHECK, INIT, SET */
} fmu_req_t;

typedef struct {
    uint32_t magic, version, op;
    int32_t rc;          /* fmu_rc_t */
    uint32_t n_ch;       /* channels in out[] (HELLO: the catalog's count) */
    uint32_t step;       /* the model's step count since the IC */
    uint32_t steps_done; /* STEP: steps taken by this request */
    uint32_t pad;
    double out[FMU_IPC_MAX_CH]; /* the sensor record, catalog order (out[0] = step) */
    double in[FMU_N_INPUTS];    /* the inputs in force (as last accepted) */
    char msg[FMU_IPC_MSG];
} fmu_resp_t;

/* The worker's file descriptor for the socket (it is started with it). */
#define FMU_WORKER_FD 3

#endif
