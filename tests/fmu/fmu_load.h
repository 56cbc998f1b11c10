/* fmu_load.h - what an importer does with an .fmu before it can simulate:
 * unpack the zip into a fresh directory (unzip, started with
 * posix_spawnp), dlopen binaries/linux64/<modelIdentifier>.so and look up
 * the FMI 2.0 functions by name (their types from fmu/fmi2/). */
#ifndef RTROTOR_TESTS_FMU_LOAD_H
#define RTROTOR_TESTS_FMU_LOAD_H

#include <stddef.h>

#include "fmi2/fmi2FunctionTypes.h"

typedef struct {
    void *dl;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2GetStringTYPE *GetString;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2GetDirectionalDerivativeTYPE *GetDirectionalDerivative;
    fmi2SetRealInputDerivativesTYPE *SetRealInputDerivatives;
    fmi2GetRealOutputDerivativesTYPE *GetRealOutputDerivatives;
    fmi2DoStepTYPE *DoStep;
    fmi2CancelStepTYPE *CancelStep;
    fmi2GetStatusTYPE *GetStatus;
    fmi2GetRealStatusTYPE *GetRealStatus;
    fmi2GetIntegerStatusTYPE *GetIntegerStatus;
    fmi2GetBooleanStatusTYPE *GetBooleanStatus;
    fmi2GetStringStatusTYPE *GetStringStatus;
} fmu_lib_t;

/* Unpack fmu into a new directory under /tmp (its path into dir). 0, or
 * -1 with the reason in err. */
int fmu_unpack(const char *fmu, char *dir, size_t dir_n, char *err, size_t err_n);

/* dlopen dir/binaries/linux64/<id>.so and find every function of the
 * common and Co-Simulation API. 0, or -1 with the reason in err. */
int fmu_lib_open(fmu_lib_t *lib, const char *dir, const char *model_identifier, char *err,
                 size_t err_n);
void fmu_lib_close(fmu_lib_t *lib);

/* Remove the unpacked tree. */
void fmu_remove_tree(const char *dir);

#endif
