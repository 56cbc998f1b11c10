/* fmi2TypesPlatform.h - the platform types of the FMI 2.0 C interface,
 * written for rtrotor from the published standard ("Functional Mock-up
 * Interface for Model Exchange and Co-Simulation", version 2.0, section
 * 2.1.2, "Platform Dependent Definitions"): the "default" platform, which
 * is what a binary FMU for linux64 is compiled for. */
#ifndef RTROTOR_FMI2_TYPES_PLATFORM_H
#define RTROTOR_FMI2_TYPES_PLATFORM_H

/* What fmi2GetTypesPlatform() returns: the name of this set of types. */
#define fmi2TypesPlatform "default"

/* Opaque handles: an instance (the FMU's), the importer's environment
 * (handed back to the logger), a saved FMU state. */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;

/* The handle of one scalar variable of one base type (modelDescription.xml,
 * ScalarVariable valueReference). */
typedef unsigned int fmi2ValueReference;

typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean; /* fmi2True or fmi2False */
typedef char fmi2Char;
typedef const fmi2Char *fmi2String; /* NUL-terminated, UTF-8 */
typedef char fmi2Byte;              /* the smallest addressable unit */

#define fmi2True 1
#define fmi2False 0

#endif
