/* Library-internal helpers shared between source files (not installed). */
#ifndef VSC_INTERNAL_H
#define VSC_INTERNAL_H

#include "viscodea/viscodea.h"

/* Turns GSL's aborting error handler off, once per process (pthread_once):
 * every entry point that calls GSL calls this first. Defined in run.c. */
void vsc_gsl_quiet_once(void);

/* 1 when dotted_key names a real-valued key of the key table (not an enum,
 * not an integer), whether or not a configuration holds it. config.c. */
int vsc_config_key_is_real(const char *dotted_key);

/* 1 when a sine is given in its bias-plus-signal form (voltage.offset or
 * voltage.amplitude set): V = offset + amplitude sin(2 pi f t). config.c. */
int vsc_voltage_biased(const vsc_voltage_params *v);

/* 1 when the configuration has inertia ([inertia] density set). config.c. */
int vsc_config_inertial(const vsc_config *cfg);

/* Copies every field of group from the record src into dst, field by
 * field (the padding of dst is left as it is: zero it first for records
 * compared or sent as bytes). schema.c. */
void vsc_schema_copy(int group, void *dst, const void *src);

#endif
