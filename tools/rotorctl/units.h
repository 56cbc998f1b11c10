/* units.h - units in rotorctl's CSV headers, status lines and plots
 * (docs/ROTORCTL.md, "Units").
 *
 * A CSV column is NAME_TOKEN, TOKEN the unit with spaces removed, '/' as
 * '_' and '^' removed; a dimensionless unit ("1") has no suffix:
 * thrust_N, m_flap1_Nm, v0_m_s, rho_kg_m3, mu. The units come from the
 * catalog the firmware reports (CATALOG) while connected; offline (plot)
 * from rotorctl's catalog: the firmware's sensor list (struct/sensors.h),
 * the protocol's extra channels (proto/proto.h) and the snapshot rows. */
#ifndef RTROTOR_ROTORCTL_UNITS_H
#define RTROTOR_ROTORCTL_UNITS_H

#include <stddef.h>

/* The snapshot's rows (docs/PROTOCOL.md, snapshots): names and units. */
#define UNITS_SNAP_ROWS 10
extern const char *const units_snap_name[UNITS_SNAP_ROWS];
extern const char *const units_snap_unit[UNITS_SNAP_ROWS];

/* unit -> header token ("N m" -> "Nm", "m/s" -> "m_s", "1" -> ""). */
void units_token(const char *unit, char *out, size_t n);
/* NAME_TOKEN, or NAME for a dimensionless unit. */
void units_column(const char *name, const char *unit, char *out, size_t n);

/* rotorctl's catalog: the unit of a channel or snapshot row, "" if the
 * unit is the firmware's timebase unit (known only while connected), NULL
 * if the name is not in it. */
const char *units_catalog(const char *name);

/* A CSV header column into its name and unit: the column itself if it is
 * a catalog name (unit from the catalog: a header without units), else
 * the longest catalog name N with column = N_TOKEN (unit: the catalog's if
 * its token is TOKEN, else TOKEN with '_' read as '/'). Returns 1 with the
 * unit, or 0 (not a catalog column, or the unit is unknown: *unit = ""). */
int units_split(const char *column, char *name, size_t nn, char *unit, size_t nu);

#endif
