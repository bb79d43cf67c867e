/**
 * @file viscodea.h
 * @brief viscodea: viscoelastic dielectric elastomer actuators under cyclic voltage.
 *
 * Public C API. The library never prints and never exits: every function
 * that can fail returns a status code (vsc_status) and, where it takes a
 * vsc_error, fills it with a message naming the offending key.
 *
 * Units: SI throughout. Every physical field carries its unit in its name
 * (thickness_m, mu_Pa, tau_s, peak_V, ...); stretches and strains are
 * dimensionless.
 *
 * Thread safety: no mutable global state. Distinct vsc_result objects and
 * distinct vsc_config objects may be used from different threads at once;
 * vsc_run() is reentrant.
 */
#ifndef VISCODEA_VISCODEA_H
#define VISCODEA_VISCODEA_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Marks the functions exported by the shared library. Building it
 *  (VISCODEA_BUILDING), every other symbol is hidden; for users of the
 *  header it is empty. */
#if defined(VISCODEA_BUILDING) && defined(__GNUC__)
#define VSC_API __attribute__((visibility("default")))
#else
#define VSC_API
#endif

/* VSC_VERSION_MAJOR, _MINOR, _PATCH, _STRING, _NUMBER: generated from
 * CMake's project(VERSION) (include/viscodea/version.h.in). */
#include "viscodea/version.h"

/** Version of the library actually linked, "MAJOR.MINOR.PATCH"; compare
 *  VSC_VERSION_STRING, the version of the header a program was built with. */
VSC_API const char *vsc_version(void);

/** Version of the library actually linked as VSC_VERSION_NUMBER encodes it,
 *  MAJOR * 10000 + MINOR * 100 + PATCH. */
VSC_API int vsc_version_number(void);

/* ------------------------------------------------------------------------
 * Status codes: 0 success, > 0 information, < 0 failure.
 * ------------------------------------------------------------------------ */
/** Every status code once, as X(name, value, text): the enum vsc_status
 *  and vsc_status_string() are generated from it. */
#define VSC_STATUS_TABLE(X)                                                  \
  X(VSC_OK, 0, "success")                                                    \
  X(VSC_INSTABILITY, 1,                                                      \
    "the run ended at an instability (pull-in: fold of the equilibrium "     \
    "branch; or wrinkling of the circular membrane)")                        \
  X(VSC_EINVAL, -1, "invalid argument or parameter")                         \
  X(VSC_ENOMEM, -2, "out of memory")                                         \
  X(VSC_ESOLVER, -3, "the time integrator failed")                           \
  X(VSC_ENOEQUIL, -4, "no mechanical equilibrium")                           \
  X(VSC_ENOCONV, -5, "an iteration did not converge")                        \
  X(VSC_ERANGE, -6, "index out of range")                                    \
  X(VSC_EUNKNOWN_KEY, -7, "unknown configuration key")                       \
  X(VSC_EMISSING, -8, "a required configuration key is missing")             \
  X(VSC_EUNKNOWN_SECTION, -9, "unknown configuration section")               \
  X(VSC_EIO, -10, "an input file cannot be read")                            \
  X(VSC_EFORMAT, -11, "malformed input text (INI or CSV grammar)")           \
  X(VSC_ESTOPPED, -12, "stopped by the caller's progress callback")          \
  X(VSC_ELIMIT, -13,                                                         \
    "a spring reached its strain-stiffening limit: the model does not hold " \
    "there")

/** @cond VSC_INTERNAL */
#define VSC_STATUS_ENUM_(name, value, text) name = value,
/** @endcond */
/** Status code returned by the library's functions: VSC_OK (0) success,
 *  VSC_INSTABILITY (> 0) a result that ended at an instability, negative
 *  values failures. Names, values and texts: VSC_STATUS_TABLE. */
typedef enum vsc_status { VSC_STATUS_TABLE(VSC_STATUS_ENUM_) } vsc_status;
#undef VSC_STATUS_ENUM_

/** Static text for a status code; never NULL. */
VSC_API const char *vsc_status_string(int status);

/** The status code's name in VSC_STATUS_TABLE ("VSC_EINVAL"); NULL for a
 *  value that is no status. */
VSC_API const char *vsc_status_name(int status);

/** Size of a file path buffer (vsc_voltage_params.file, vsc_error.file),
 *  bytes: the path's length + 1 at most. */
#define VSC_PATH_MAX 512

/** Detailed error report filled by functions that can fail.
 *
 *  message is one complete line, ready to print. An error in the content
 *  of an input file starts with its place, as compilers write it:
 *  "FILE:LINE: [section] key: reason" (the INI reader, vsc_ini_locate()),
 *  "FILE:LINE: reason" (a CSV table); file and line then name that place
 *  as well, for programs. Whether an error is of one kind or another is
 *  its status, never its text. */
typedef struct vsc_error {
  int status;              /**< the vsc_status returned */
  char key[96];            /**< "section.key" concerned, or "" */
  char message[1024];      /**< human-readable reason, with the accepted range */
  char file[VSC_PATH_MAX]; /**< the input file whose content is at fault (message starts with it), or "" */
  int line;                /**< 1-based line in file, 0 when the error is about the file as a whole or none */
} vsc_error;

/** The one way an error is recorded: fills err (when not NULL) with status,
 *  key ("" or NULL for none) and the printf-formatted message, clears file
 *  and line, and returns status. key and the arguments may point into err
 *  itself (a caller that prefixes a message it received). */
VSC_API int vsc_error_set(vsc_error *err, int status, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* ------------------------------------------------------------------------
 * Physical parameters.
 * ------------------------------------------------------------------------ */

/** Strain-energy law of a spring (docs/model.md, "Spring laws"). Every law
 *  is incompressible; I1, I2 are the invariants of the left Cauchy-Green
 *  tensor B, lambda_i the principal stretches. */
typedef enum vsc_spring_model {
  VSC_SPRING_GENT = 0,          /**< Gent: W = -(mu J/2) ln(1 - (I1-3)/J) */
  VSC_SPRING_NEO_HOOKEAN = 1,   /**< neo-Hookean, the limit J -> infinity: W = (mu/2)(I1-3) */
  VSC_SPRING_MOONEY_RIVLIN = 2, /**< Mooney-Rivlin: W = c10 (I1-3) + c01 (I2-3) */
  VSC_SPRING_YEOH = 3,          /**< Yeoh: W = c10 (I1-3) + c20 (I1-3)^2 + c30 (I1-3)^3 */
  VSC_SPRING_OGDEN =
      4, /**< Ogden: W = sum_p (2 mu_p/alpha_p^2)(lambda1^alpha_p + lambda2^alpha_p + lambda3^alpha_p - 3) */
  VSC_SPRING_ARRUDA_BOYCE = 5 /**< Arruda-Boyce with Cohen's Pade approximant of the inverse Langevin
                                     function: Cauchy stress mu zeta dev B, zeta = (lambda_L/(3 lambda_bar))
                                     z (3 - z^2)/(1 - z^2), z = lambda_bar/lambda_L, lambda_bar = sqrt(I1/3);
                                     locks at z = 1 */
} vsc_spring_model;

#define VSC_SPRING_N_MODELS 6 /**< number of vsc_spring_model values */
#define VSC_OGDEN_MAX_TERMS 6 /**< most terms of an Ogden spring (keys mu1, alpha1 .. mu6, alpha6) */

/** A hyperelastic spring. Each law reads its own fields (the others are
 *  ignored, and a configuration file may set only the keys of its law):
 *  gent mu_Pa, jlim; neo-hookean mu_Pa; mooney-rivlin c10_Pa, c01_Pa;
 *  yeoh c10_Pa, c20_Pa, c30_Pa; ogden ogden_mu_Pa[p], ogden_alpha[p];
 *  arruda-boyce mu_Pa, lambda_lock. An unused or absent value is NaN or 0.
 *  The initial (small-strain) shear modulus of any law:
 *  vsc_spring_shear_modulus_Pa(). */
typedef struct vsc_spring {
  vsc_spring_model model; /**< strain-energy law */
  double mu_Pa;           /**< key mu, Pa (> 0): gent and neo-hookean, the shear modulus; arruda-boyce, the modulus mu
                     of its stress (initial shear modulus mu (3 lambda_L^2 - 1)/(3 (lambda_L^2 - 1))) */
  double jlim;            /**< key jlim, gent: extension limit of I1 - 3 (> 0); ignored by the other laws */
  double c10_Pa;          /**< key c10, mooney-rivlin and yeoh: coefficient of (I1 - 3), Pa (> 0) */
  double c01_Pa;          /**< key c01, mooney-rivlin: coefficient of (I2 - 3), Pa (>= 0) */
  double c20_Pa;          /**< key c20, yeoh: coefficient of (I1 - 3)^2, Pa (default 0) */
  double c30_Pa;          /**< key c30, yeoh: coefficient of (I1 - 3)^3, Pa (default 0, >= 0) */
  double ogden_mu_Pa[VSC_OGDEN_MAX_TERMS]; /**< keys mu1 .. mu6, ogden: term p's share of the initial shear
                                                modulus, Pa (> 0); the terms are the leading ones with a
                                                value other than NaN or 0 */
  double ogden_alpha[VSC_OGDEN_MAX_TERMS]; /**< keys alpha1 .. alpha6, ogden: exponents (nonzero, |alpha| <= 50) */
  double lambda_lock; /**< key lambda_lock, arruda-boyce: locking stretch lambda_L of the chains (> 1) */
} vsc_spring;

/** Equibiaxial Cauchy stress of a spring at in-plane stretch a, Pa, from
 *  its energy W(a) per unit reference volume: sigma = (a/2) dW/da (Gent:
 *  mu (a^2 - a^-4) / (1 - (2 a^2 + a^-4 - 3)/J)). Returns NaN outside the
 *  admissible range (a <= 0, at or beyond the Gent limit or the
 *  Arruda-Boyce lock). */
VSC_API double vsc_spring_stress(const vsc_spring *spring, double a);

/** Initial (small-strain) shear modulus of a spring, Pa: gent and
 *  neo-hookean mu; mooney-rivlin 2 (c10 + c01); yeoh 2 c10; ogden sum mu_p;
 *  arruda-boyce mu (3 lambda_L^2 - 1)/(3 (lambda_L^2 - 1)). A Maxwell
 *  branch given a relaxation time has the viscosity tau times this. */
VSC_API double vsc_spring_shear_modulus_Pa(const vsc_spring *spring);

/** The i-th key (0-based) of the spring's law with its value and unit
 *  ("Pa" or ""), in configuration-file order (gent: mu, jlim; ogden: mu1,
 *  alpha1, mu2, ... for its terms): what a report or an echo of the
 *  parameters prints. model itself is not listed. Returns VSC_OK, or
 *  VSC_ERANGE past the last key. Any output pointer may be NULL. */
VSC_API int vsc_spring_key(const vsc_spring *spring, int i, const char **key, double *value, const char **unit);

#define VSC_MAX_BRANCHES 16 /**< most Maxwell branches a configuration holds */
#define VSC_NAME_MAX 48     /**< size of a branch name buffer, NUL included */

/** How a branch relaxes (key kind of [branch.NAME]; docs/model.md). */
typedef enum vsc_branch_kind {
  VSC_BRANCH_MAXWELL = 0,      /**< "maxwell": spring in series with a Newtonian dashpot (the seed's law, and
                                     its 2-D form) */
  VSC_BRANCH_FINITE_LINEAR = 1 /**< "finite-linear" (Linder, Tkachuk & Miehe 2011): an internal tensor A
                                     with dA/dt = (C^-1 - A)/tau and Cauchy stress G (F A F^T - (A:C)/3 I),
                                     free energy (G/2)(tr(A C) - 3 - ln det A); relaxed at the prestretch */
} vsc_branch_kind;

#define VSC_BRANCH_N_KINDS 2 /**< number of vsc_branch_kind values */

/** A branch of the rheology.
 *
 *  kind maxwell (the default): spring in series with a Newtonian dashpot
 *  of viscosity eta = viscosity_Pa_s, or tau_s times the spring's initial
 *  shear modulus (vsc_branch_viscosity_Pa_s()); a configuration gives
 *  exactly one of tau and viscosity.
 *
 *  kind finite-linear: keys mu (its modulus G, stored in spring.mu_Pa)
 *  and tau (tau_s) only; spring.model is VSC_SPRING_NEO_HOOKEAN (or the
 *  unset default VSC_SPRING_GENT), the law of its instantaneous response
 *  from the relaxed prestretched state, and no other spring key, nor a
 *  viscosity, may be given. */
typedef struct vsc_branch {
  char name[VSC_NAME_MAX]; /**< the NAME of its [branch.NAME] section */
  vsc_spring spring;       /**< the branch's spring, sees lambda / xi (finite-linear: mu_Pa is G, Pa) */
  double tau_s;            /**< key tau: relaxation time, s (> 0); NaN (or 0) when viscosity_Pa_s is given */
  double viscosity_Pa_s;   /**< key viscosity: dashpot viscosity eta, Pa s (> 0); NaN or 0 when tau_s is given
                              (maxwell only) */
  vsc_branch_kind kind;    /**< key kind: VSC_BRANCH_MAXWELL (0, the default) or VSC_BRANCH_FINITE_LINEAR */
} vsc_branch;

/** Dashpot viscosity of a maxwell branch, Pa s: viscosity_Pa_s when
 *  given, else tau_s x vsc_spring_shear_modulus_Pa(&branch->spring).
 *  A finite-linear branch has no dashpot: NaN. */
VSC_API double vsc_branch_viscosity_Pa_s(const vsc_branch *branch);

/** Relaxation time of a branch, s: tau_s when given, else viscosity /
 *  initial shear modulus. (A finite-linear branch of time tau has, at
 *  small strain, the response of a maxwell branch of the same modulus and
 *  time 6 tau: docs/model.md.) */
VSC_API double vsc_branch_tau_s(const vsc_branch *branch);

/** Name of a branch kind as used in config files ("maxwell",
 *  "finite-linear"). */
VSC_API const char *vsc_branch_kind_name(vsc_branch_kind kind);

/** Voltage waveforms of [voltage] waveform = NAME. */
typedef enum vsc_waveform_kind {
  VSC_WAVE_TRIANGLE = 0,  /**< 0 -> peak -> 0 at a constant ramp rate, repeated */
  VSC_WAVE_SINE = 1,      /**< peak (1 - cos 2 pi f t)/2, or peak sin 2 pi f t when bipolar, or
                               offset + amplitude sin 2 pi f t (the bias-plus-signal form) */
  VSC_WAVE_TRAPEZOID = 2, /**< ramp up, hold high, ramp down, hold low at 0 V, repeated */
  VSC_WAVE_STEP = 3,      /**< creep test: ramp to peak in rise_s, hold for hold_s (one cycle) */
  VSC_WAVE_CSV = 4        /**< measured trace from a CSV file, piecewise linear */
} vsc_waveform_kind;

/** The supply voltage. Which keys a waveform uses (others are ignored):
 *  triangle: peak_V, ramp_V_per_s, cycles;
 *  sine: peak_V, frequency_Hz, cycles, bipolar; or instead of peak and
 *    bipolar, offset_V and amplitude_V (V = offset + amplitude sin 2 pi f t);
 *  trapezoid: peak_V, ramp_V_per_s, hold_high_s, hold_low_s, cycles;
 *  step: peak_V, rise_s, hold_s;
 *  csv: file, period_s. */
typedef struct vsc_voltage_params {
  vsc_waveform_kind waveform; /**< shape of one cycle */
  double peak_V;              /**< peak voltage, V (>= 0) */
  double ramp_V_per_s;        /**< ramp rate, V/s (> 0) */
  int cycles;                 /**< number of cycles (>= 1) */
  double frequency_Hz;        /**< sine: frequency, Hz (> 0) */
  int bipolar;                /**< sine: 0 raised cosine 0..peak (default), 1 peak sin(2 pi f t) */
  double hold_high_s;         /**< trapezoid: hold at peak, s (>= 0, default 0) */
  double hold_low_s;          /**< trapezoid: hold at 0 V after the ramp down, s (>= 0, default 0) */
  double rise_s;              /**< step: duration of the linear rise to peak, s (> 0) */
  double hold_s;              /**< step: hold at peak after the rise, s (>= 0) */
  char file[VSC_PATH_MAX];    /**< csv: a CSV table (vsc_table_parse()) with columns time and voltage;
                                opened by vsc_run() as given (relative to the working directory;
                                the INI reader makes a relative path in a file relative to that
                                file's folder) */
  double period_s;            /**< csv: cut the trace into cycles of this length, s (> 0); NaN: one cycle */
  double offset_V;            /**< sine, bias-plus-signal form: the bias, V (any sign; NaN: unset, 0 when amplitude_V
                            is given) */
  double amplitude_V;         /**< sine, bias-plus-signal form: the signal's amplitude, V (>= 0; NaN: unset, the
                            peak form) */
} vsc_voltage_params;

/** Time integrator ([solver] method; docs/numerics.md). */
typedef enum vsc_method {
  VSC_METHOD_AUTO = 0,    /**< explicit unless a relaxation time (or R C) is short against the waveform's
                                pieces (stiff): BDF */
  VSC_METHOD_ADAMS = 1,   /**< CVODE Adams-Moulton, orders 1-12, on the dashpot stretches */
  VSC_METHOD_BDF = 2,     /**< CVODE BDF, orders 1-5: stiff problems (tau << period) */
  VSC_METHOD_EXPLICIT = 3 /**< GSL rk8pd (Runge-Kutta Prince-Dormand 8(9)) on the index-reduced model:
                                non-stiff problems, the fastest there */
} vsc_method;

/** Numerical options. Tolerances are parameters, not constants. */
typedef struct vsc_solver_params {
  vsc_method method;       /**< default VSC_METHOD_AUTO */
  double rtol;             /**< relative tolerance, on the departure of each state from the relaxed rest state
                       (default 1e-9) */
  double atol;             /**< absolute tolerance on stretches (default 1e-11) */
  long max_steps;          /**< step limit for a whole run (default 5e6); exceeding it is an error */
  int samples_per_segment; /**< history samples per smooth piece of the waveform (default 64) */
} vsc_solver_params;

/** Shape of the actuator model. */
typedef enum vsc_shape {
  VSC_SHAPE_HOMOGENEOUS = 0, /**< the seed's model: homogeneous equibiaxial state, constant prestress load */
  VSC_SHAPE_CIRCULAR = 1     /**< radial boundary-value problem: electroded disc in a passive annulus on a rigid ring */
} vsc_shape;

/** Geometry, given in the prestretched state as a user measures it. */
typedef struct vsc_geometry_params {
  vsc_shape shape;           /**< default VSC_SHAPE_HOMOGENEOUS */
  double electrode_radius_m; /**< radius of the electroded disc after prestretch, m (NaN: unset) */
  double ring_radius_m;      /**< radius of the rigid ring, m (NaN: unset) */
  int elements;              /**< radial mesh size for shape = circular (0: default) */
} vsc_geometry_params;

/** Inertia ([inertia]; docs/dynamics.md). Unset (NaN density): the
 *  quasi-static model, exactly as without the section. */
typedef struct vsc_inertia_params {
  double density_kg_per_m3; /**< key density: mass density of the elastomer, kg/m^3 (VHB about 960); NaN: no
                                 inertia */
} vsc_inertia_params;

/** External circuit. */
typedef struct vsc_circuit_params {
  double resistance_ohm; /**< series resistance between supply and actuator, ohm (default 0) */
} vsc_circuit_params;

/** A complete model + load + numerics description. Plain data: copy it freely. */
typedef struct vsc_config {
  /* [elastomer] */
  double thickness_m;           /**< H0, unstretched elastomer thickness, m */
  double prestretch;            /**< lambda_p, equibiaxial prestretch (> 1) */
  double permittivity_F_per_m;  /**< key permittivity, epsilon, F/m: absolute, from the vacuum permittivity
                                    8.854e-12 to 1e-6; NaN when relative_permittivity is given (use
                                    vsc_config_permittivity_F_per_m()) */
  double relative_permittivity; /**< key relative_permittivity, epsilon_r (1 to 1e5): the alternative to
                                     permittivity (exactly one is given); NaN when not given */
  /* [equilibrium] */
  vsc_spring equilibrium; /**< spring alpha, sees lambda */
  /* [branch.NAME] */
  int n_branches;                      /**< 0 .. VSC_MAX_BRANCHES */
  vsc_branch branch[VSC_MAX_BRANCHES]; /**< spring beta_k sees lambda/xi_k */
  /* [electrode] */
  double electrode_thickness_m;       /**< H2, total thickness of both electrode layers as attached, m; 0 = compliant */
  vsc_spring electrode;               /**< spring gamma, sees lambda/lambda_p */
  double electrode_density_kg_per_m3; /**< key electrode.density: mass density of a solid electrode layer,
                                           kg/m^3 (NaN: unset); required with inertia when H2 > 0 */
  /* [voltage] */
  vsc_voltage_params voltage; /**< applied voltage */
  /* [solver] */
  vsc_solver_params solver; /**< numerical options */
  /* [geometry] */
  vsc_geometry_params geometry; /**< actuator shape */
  /* [circuit] */
  vsc_circuit_params circuit; /**< external circuit */
  /* [inertia] */
  vsc_inertia_params inertia; /**< mass of the membrane (docs/dynamics.md) */
} vsc_config;

/** Initialise a configuration with every required key unset (NaN / 0) and
 *  the optional ones at their defaults: what a config file starts from. */
VSC_API void vsc_config_init(vsc_config *cfg);

/** Which of the seed paper's presets. */
typedef enum vsc_seed_case {
  VSC_SEED_HYDROGEL = 0,     /**< 0.5 mm PAAm-LiCl hydrogel electrodes */
  VSC_SEED_CARBON_GREASE = 1 /**< compliant electrodes */
} vsc_seed_case;

/** Initialise with the seed paper's parameters (4 kV, 250 V/s, 30 cycles,
 *  lambda_p = 3 as the project's stated assumption). */
VSC_API void vsc_config_init_seed(vsc_config *cfg, vsc_seed_case which);

/** Set one key from its text value, as read from a config file.
 *  section is e.g. "elastomer" or "branch.beta" (the branch is created on
 *  first use), key e.g. "thickness". Values are parsed with strtod and must
 *  be finite and inside the key's admissible range (vsc_config_key_range());
 *  constraints between keys are checked by vsc_config_validate().
 *  Returns VSC_OK, VSC_EUNKNOWN_SECTION or VSC_EUNKNOWN_KEY (the message
 *  carries a did-you-mean and the known names), or VSC_EINVAL. */
VSC_API int vsc_config_set(vsc_config *cfg, const char *section, const char *key, const char *value, vsc_error *err);

/** Declare a section as a "[name]" header does, before or without any key:
 *  checks that name is a section of a configuration ("elastomer", ...,
 *  "branch.NAME" with NAME of letters, digits, '_' or '-') and creates an
 *  empty [branch.NAME] (model gent, its keys unset, so that validation names
 *  what it lacks). VSC_OK, VSC_EUNKNOWN_SECTION with a did-you-mean
 *  ("[datset.x]": did you mean [dataset.x]?; a fit's [dataset.NAME] gets a
 *  hint), or VSC_EINVAL (a bad branch name, too many branches). */
VSC_API int vsc_config_declare_section(vsc_config *cfg, const char *section, vsc_error *err);

/** Set a numeric key by its dotted name "section.key" (last dot separates
 *  the key). Only keys whose value is a number; VSC_EINVAL otherwise. */
VSC_API int vsc_config_set_number(vsc_config *cfg, const char *dotted_key, double value, vsc_error *err);

/** Read a numeric key by its dotted name. */
VSC_API int vsc_config_get_number(const vsc_config *cfg, const char *dotted_key, double *value, vsc_error *err);

/** Any key by its dotted name, as the text vsc_config_set() reads back to
 *  the same value: a number in the fewest digits that round-trip, an enum
 *  by its name ("gent"), a flag as true/false, a file name as it is ("" and
 *  "nan" for unset). Into buf (n bytes). VSC_OK, VSC_EUNKNOWN_SECTION,
 *  VSC_EUNKNOWN_KEY (also for a branch the configuration lacks),
 *  VSC_EINVAL (bad arguments; buf too small). */
VSC_API int vsc_config_get_text(const vsc_config *cfg, const char *dotted_key, char *buf, size_t n, vsc_error *err);

/** The admissible range of a numeric key (vsc_config_key_range()). */
typedef struct vsc_key_range {
  double lo;   /**< lower bound (-INFINITY: none) */
  double hi;   /**< upper bound (+INFINITY: none) */
  int lo_open; /**< 1: the value must be > lo; 0: >= lo */
  int hi_open; /**< 1: the value must be < hi; 0: <= hi */
  int integer; /**< 1: whole numbers only (voltage.cycles, solver.max_steps, ...) */
} vsc_key_range;

/** The range of a numeric key (dotted; "branch.NAME.tau" for any NAME),
 *  the one vsc_config_set() and vsc_config_validate() check: e.g.
 *  elastomer.prestretch is (1, +inf), solver.rtol [1e-14, 1e-2]. Ranges
 *  that depend on other keys (a Gent jlim above the invariant the spring
 *  has at rest, ring radius > electrode radius) are not part of it:
 *  vsc_config_validate() checks them. VSC_OK; VSC_EUNKNOWN_SECTION,
 *  VSC_EUNKNOWN_KEY, or VSC_EINVAL for a key that is not a number (an
 *  enum, a file name) or a NULL argument. */
VSC_API int vsc_config_key_range(const char *dotted_key, vsc_key_range *range, vsc_error *err);

/** Check completeness, every key's range (as vsc_config_set() does, for a
 *  configuration filled in directly) and the constraints between keys.
 *  Returns VSC_OK, VSC_EMISSING or VSC_EINVAL with err->key naming the key
 *  and err->message the range. */
VSC_API int vsc_config_validate(const vsc_config *cfg, vsc_error *err);

/** Name of a spring model as used in config files ("gent", "neo-hookean",
 *  "mooney-rivlin", "yeoh", "ogden", "arruda-boyce"). */
VSC_API const char *vsc_spring_model_name(vsc_spring_model model);
/** Name of a shape as used in config files ("homogeneous", "circular"). */
VSC_API const char *vsc_shape_name(vsc_shape shape);
/** Name of a solver method as used in config files ("auto", "adams", "bdf", "explicit"). */
VSC_API const char *vsc_method_name(vsc_method method);
/** Name of a waveform as used in config files ("triangle", "sine",
 *  "trapezoid", "step", "csv"). */
VSC_API const char *vsc_waveform_name(vsc_waveform_kind kind);

/** Duration of one voltage cycle, s (csv: period_s, NaN without it since
 *  the trace file is only read by vsc_run()). */
VSC_API double vsc_config_period_s(const vsc_config *cfg);

/** Length of the whole run, s, and its number of cycles, as vsc_run() will
 *  simulate them: cycles * period for the periodic waveforms, the rise and
 *  hold of a step, the trace's own length for a csv waveform (which reads
 *  the file). Either pointer may be NULL. VSC_OK, or VSC_EINVAL with err
 *  filled when the waveform is unusable. */
VSC_API int vsc_config_run_span(const vsc_config *cfg, double *end_s, int *cycles, vsc_error *err);

/** Reference (unstretched) volume of the electroded elastomer,
 *  pi (electrode_radius / lambda_p)^2 H0, m^3: multiply a J/m^3 energy by it
 *  for joules of the whole actuator (shape = circular: of the whole
 *  membrane, disc and passive annulus, whose energies are normalised by
 *  this volume). NaN when geometry.electrode_radius is unset. */
VSC_API double vsc_config_active_volume_m3(const vsc_config *cfg);

/** Absolute permittivity of the elastomer, F/m: permittivity_F_per_m, or
 *  relative_permittivity x 8.8541878128e-12 when that is given. */
VSC_API double vsc_config_permittivity_F_per_m(const vsc_config *cfg);

/** Cauchy stress of the prestretch, sigma_p = sigma_alpha(lambda_p), Pa. */
VSC_API double vsc_config_prestress_Pa(const vsc_config *cfg);

/* ------------------------------------------------------------------------
 * Running a simulation.
 * ------------------------------------------------------------------------ */

/** What a run reports to its progress callback (vsc_run_options.progress). */
typedef struct vsc_run_progress {
  int phase;     /**< VSC_PROGRESS_RUN: the cycles; VSC_PROGRESS_STEADY: the periodic steady state
                         (one call as it starts; its duration is a few cycles' worth) */
  double time_s; /**< simulated time reached, s (VSC_PROGRESS_RUN) */
  double end_s;  /**< the run's end time, s */
  int cycle;     /**< 1-based cycle time_s is in */
  int n_cycles;  /**< cycles of the waveform */
} vsc_run_progress;

#define VSC_PROGRESS_RUN 0    /**< vsc_run_progress.phase: integrating the cycles */
#define VSC_PROGRESS_STEADY 1 /**< vsc_run_progress.phase: solving for the periodic steady state */

/** Called after every integration step of a run and once as the steady
 *  state starts, never concurrently; non-zero stops the run (VSC_ESTOPPED,
 *  no result). Cheap calls: the caller throttles what it shows. */
typedef int (*vsc_run_callback)(const vsc_run_progress *progress, void *user);

/** What vsc_run() computes besides the per-cycle metrics. */
typedef struct vsc_run_options {
  int record_history; /**< keep a time history (default 1) */
  int compute_steady; /**< compute the periodic steady state (default 1) */
  int compute_energy; /**< energy accounting per cycle (default 0): electrical work, dissipation,
                           mechanical work, stored-energy change, resistor heat (docs/energy.md).
                           The energy integrals are integrated on the states' steps and never
                           in the error test: the run takes the same steps with or without
                           them, and every other result is the same bit for bit; with 0 those
                           fields are NaN. Both shapes (circular: docs/circular.md). */
  /** Optional output times, s (default NULL): strictly increasing, within
   *  [0, cycles * period]. The solution there is the integrator's own (its
   *  dense output inside the step that contains the time, a side step for
   *  the explicit method), taken without changing any step; the rows are
   *  read with vsc_result_sample_data(). Borrowed for the call only. */
  const double *sample_times_s;
  size_t n_sample_times;     /**< length of sample_times_s (default 0) */
  int record_profiles;       /**< shape = circular: keep radial profiles at every cycle's strain maximum
                            and end (default 1; see vsc_result_profile()) */
  vsc_run_callback progress; /**< default NULL: none */
  void *user;                /**< passed to progress */
} vsc_run_options;

/** Fill opt with the defaults: history recorded, steady state computed,
 *  no energy accounting. */
VSC_API void vsc_run_options_default(vsc_run_options *opt);

/** Metrics of one completed voltage cycle. */
typedef struct vsc_cycle {
  int cycle;               /**< 1-based cycle number */
  double max_strain;       /**< maximum areal strain over the cycle (continuous solution) */
  double time_of_max_s;    /**< time of that maximum, s from the start of the run */
  double max_stretch;      /**< lambda at the maximum */
  double residual_strain;  /**< areal strain at the end of the cycle (V back to 0) */
  double residual_stretch; /**< lambda at the end of the cycle */
  double end_time_s;       /**< time at the end of the cycle, s */
  /* Energy over the cycle per unit reference (unstretched) volume of
   * elastomer, J/m^3. They balance:
   *   electrical_work + mechanical_work = stored_energy_change + dissipation
   * (docs/energy.md). NaN when energy is not accounted (compute_energy 0).
   * shape = circular: integrals over the whole membrane divided by the
   * reference volume of the electroded disc (vsc_config_active_volume_m3),
   * q = eps V lambda1^2 lambda2^2 / H0^2 on the disc, the 2-D dashpot
   * dissipation, no mechanical work (the ring is fixed). */
  double electrical_work_J_per_m3;      /**< integral of V_film dq, q = eps V_film lambda^4 / H0^2 */
  double dissipation_J_per_m3;          /**< viscous: integral of sum_b 2 sigma_b^2 / eta_b dt over the maxwell
                                         branches, plus -dpsi/dA : dA/dt of the finite-linear ones */
  double mechanical_work_J_per_m3;      /**< work of the prestretch load, 2 (sigma_p/lambda_p) delta lambda;
                                         0 for shape = circular */
  double stored_energy_change_J_per_m3; /**< change of springs + hydrogel + electrostatic energy */
  double resistor_heat_J_per_m3;        /**< heat in the series resistance, integral of (V - V_film)^2 / R dt,
                                         per unit reference volume of the electroded elastomer; 0 for R = 0 */
  double film_peak_V;                   /**< largest |voltage across the elastomer| over the cycle, V
                                         (the supply's for R = 0) */
} vsc_cycle;

/** What stopped a run early. */
typedef enum vsc_instability_kind {
  VSC_INSTAB_NONE = 0,
  VSC_INSTAB_PULL_IN = 1, /**< fold of the equilibrium branch: the equilibrium Hessian stops being positive definite */
  VSC_INSTAB_WRINKLING = 2, /**< shape = circular: a principal nominal stress reached zero (the membrane slackens) */
  VSC_INSTAB_RUNAWAY = 3    /**< with [inertia]: the motion is unbounded, the stretch passed the runaway bound
                                 VSC_RUNAWAY_RATIO x lambda_p (a law without a lock past its fold;
                                 docs/dynamics.md) */
} vsc_instability_kind;

/** With [inertia], the stretch beyond which the motion counts as unbounded
 *  (VSC_INSTAB_RUNAWAY): this multiple of the prestretch, an areal stretch
 *  of 10^4 over the prestretched membrane (as VSC_FOLD_SCAN_RATIO). A law
 *  that locks (Gent, Arruda-Boyce) never reaches it. */
#define VSC_RUNAWAY_RATIO 100.0

/** Where the run stopped at an instability (pull-in or wrinkling). */
typedef struct vsc_instability {
  int occurred;              /**< 0: none */
  double time_s;             /**< time of the event, s */
  double voltage_V;          /**< voltage at the event, V */
  double stretch;            /**< lambda at the event (circular: r(A)/A at the electrode edge) */
  double strain;             /**< areal strain at the event */
  int cycle;                 /**< 1-based cycle in which it happened */
  vsc_instability_kind kind; /**< pull-in or wrinkling */
  double radius_m;           /**< shape = circular: where, as a radius in the prestretched state
                         (the frame of geometry.electrode_radius), m: for pull-in the largest
                         amplitude of the critical mode, for wrinkling the slack point; NaN for
                         the homogeneous model */
  double deformed_radius_m;  /**< the same point's current radius r, m (NaN for homogeneous) */
  int direction;             /**< wrinkling: 1 the radial, 2 the hoop stress reached zero; 0 otherwise */
} vsc_instability;

/** A snap-through of an inertial model ([inertia]): the stretch entered the
 *  softening region of the force balance at frozen dashpots (the stiffness
 *  lambda f'(lambda) turned negative, docs/dynamics.md), outward past the
 *  fold of the lower branch or inward past the minimum of the stiffened
 *  one. The run goes on. In the slow limit it is the quasi-static pull-in. */
typedef struct vsc_snap_through {
  double time_s;    /**< time, s */
  double voltage_V; /**< supply voltage then, V */
  double stretch;   /**< lambda then (circular: r(A)/A at the electrode edge) */
  double strain;    /**< areal strain then */
  int cycle;        /**< 1-based cycle */
  int direction;    /**< 0 out of the lower branch's basin, 1 back into it (a snap-back) */
} vsc_snap_through;

/** The periodic steady state (limit cycle) of the cycle map. */
typedef struct vsc_steady {
  int found;                       /**< 1 when computed; 0 if it does not exist or failed */
  double max_strain;               /**< maximum areal strain over the limit cycle */
  double time_of_max_s;            /**< time of that maximum within the cycle, s from the cycle start */
  double residual_strain;          /**< areal strain at the end of the limit cycle */
  int iterations;                  /**< root-finder iterations */
  double map_residual;             /**< max_k |xi_k(T) - xi_k(0)| at the solution (over the free states: dashpot
                               stretches, finite-linear branches' internal tensors in the prestretched frame) */
  double dissipation_J_per_m3;     /**< viscous heat per limit cycle, J/m^3 of reference elastomer */
  double electrical_work_J_per_m3; /**< electrical work per limit cycle, J/m^3 (equals the heat there) */
  double resistor_heat_J_per_m3;   /**< series-resistance heat per limit cycle, J/m^3 */
  double film_peak_V;              /**< largest |film voltage| over the limit cycle, V */
  char note[160];                  /**< why it was not found, when found == 0 */
} vsc_steady;

/** Solver statistics summed over the whole run (steady state included). */
typedef struct vsc_stats {
  long steps;        /**< accepted steps of the integrator (rk8pd or CVODE) */
  long rhs_evals;    /**< right-hand-side evaluations */
  long jac_evals;    /**< Jacobian evaluations */
  long root_evals;   /**< event-function evaluations (step ends and their location) */
  long newton_iters; /**< Newton iterations of the equilibrium solve */
} vsc_stats;

/** Opaque result of vsc_run(): cycles, instability, steady state, history.
 *  Owned by the caller of vsc_run(), freed with vsc_result_free(). */
typedef struct vsc_result vsc_result;

/** Simulate cfg (validated first). On VSC_OK or VSC_INSTABILITY, *out holds
 *  a result the caller frees with vsc_result_free(). On failure (< 0) *out
 *  is NULL and err says why. opt may be NULL for defaults; err may be NULL. */
VSC_API int vsc_run(const vsc_config *cfg, const vsc_run_options *opt, vsc_result **out, vsc_error *err);

/** Free a result and everything its accessors returned; NULL is accepted. */
VSC_API void vsc_result_free(vsc_result *res);

/** Number of completed cycles (fewer than configured after an instability). */
VSC_API int vsc_result_n_cycles(const vsc_result *res);
/** Cycle i, 0-based; NULL when out of range. Owned by res. */
VSC_API const vsc_cycle *vsc_result_cycle(const vsc_result *res, int i);
/** The instability that ended the run (occurred = 0 if none). Owned by res. */
VSC_API const vsc_instability *vsc_result_instability(const vsc_result *res);
/** Number of snap-throughs of the run (0 without [inertia]). */
VSC_API size_t vsc_result_n_snap_throughs(const vsc_result *res);
/** Snap-through i, 0-based in time order; NULL out of range. Owned by res. */
VSC_API const vsc_snap_through *vsc_result_snap_through(const vsc_result *res, size_t i);
/** The periodic steady state (found = 0 if not computed). Owned by res. */
VSC_API const vsc_steady *vsc_result_steady(const vsc_result *res);
/** Solver statistics of the run. Owned by res. */
VSC_API const vsc_stats *vsc_result_stats(const vsc_result *res);
/** Maximum strain of the first cycle; NaN when no cycle completed. */
VSC_API double vsc_result_first_max_strain(const vsc_result *res);
/** Maximum strain of the last completed cycle; NaN when none completed. */
VSC_API double vsc_result_last_max_strain(const vsc_result *res);
/** steady max strain minus first-cycle max strain; NaN without both. */
VSC_API double vsc_result_shift(const vsc_result *res);

/** The run as a whole: the top level of `viscodea run --json`, one record
 *  of the schema's VSC_GROUP_SUMMARY (schema.h). A value that does not
 *  exist is NaN. */
typedef struct vsc_summary {
  double first_max_strain;       /**< maximum areal strain of cycle 1; NaN when no cycle completed */
  double last_max_strain;        /**< that of the last completed cycle */
  double steady_max_strain;      /**< of the periodic steady state; NaN when not found */
  double steady_residual_strain; /**< areal strain at the end of the steady cycle; NaN when not found */
  double shift;                  /**< steady_max_strain - first_max_strain; NaN without both */
  double last_residual_strain;   /**< areal strain at the end of the last completed cycle */
  int n_cycles;                  /**< completed cycles */
  int status;                    /**< VSC_OK, or VSC_INSTABILITY when the run ended at one */
  char version[16];              /**< vsc_version() of the library that computed it */
  double period_s;               /**< duration of one voltage cycle, s (vsc_config_period_s()) */
  double active_volume_m3;       /**< vsc_config_active_volume_m3(), m^3; NaN without geometry.electrode_radius */
  int planned_cycles;            /**< cycles the voltage waveform has: voltage.cycles (triangle, sine,
                                      trapezoid), 1 (step), the trace's (csv); 0 for res NULL */
  double nominal_field_V_per_m;  /**< largest |supply voltage| of the run / H0 (the reference thickness), V/m */
  double true_field_V_per_m;     /**< largest true field in the electroded elastomer, |film voltage|
                                      lambda1 lambda2 / H0, at the run's tracked states (piece ends, which
                                      hold every voltage peak, and strain maxima), V/m */
} vsc_summary;

/** Fill *out from a result (NaN-filled, status VSC_OK, for res NULL).
 *  Returns VSC_OK, or VSC_EINVAL when out is NULL. */
VSC_API int vsc_result_summary(const vsc_result *res, vsc_summary *out);

/** Time history, row-major: rows x cols doubles, owned by res. Columns:
 *  time_s, voltage_V (the supply), stretch, one xi per branch (xi_NAME;
 *  a finite-linear branch has two, xi_NAME and xi3_NAME: the in-plane and
 *  thickness stretches of its intermediate configuration A^-1),
 *  areal_strain; with circuit.resistance > 0 also film_voltage_V (across
 *  the elastomer) and charge_C (on the electrodes).
 *  shape = circular: stretch is r(A)/A at the electrode edge, and xi is the
 *  (equibiaxial) dashpot stretch at the centre of the disc.
 *  Empty (rows = 0) when record_history was 0. */
VSC_API size_t vsc_result_history_rows(const vsc_result *res);
/** Number of history columns (see vsc_result_history_rows()). */
VSC_API size_t vsc_result_history_cols(const vsc_result *res);
/** The history, rows x cols doubles in row-major order. Owned by res. */
VSC_API const double *vsc_result_history_data(const vsc_result *res);
/** Column name with its unit, e.g. "time_s", "xi_beta"; NULL out of range.
 *  Every name is a column of the schema's VSC_GROUP_HISTORY
 *  (vsc_schema_match()). */
VSC_API const char *vsc_result_history_name(const vsc_result *res, size_t col);
/** The history column named column ("areal_strain", "film_voltage_V"), or
 *  (size_t)-1 when the history has none. */
VSC_API size_t vsc_result_history_column(const vsc_result *res, const char *column);

/** The solution at the requested vsc_run_options.sample_times_s, row-major
 *  rows x vsc_result_history_cols() doubles with the history's columns,
 *  owned by res. rows equals n_sample_times, or fewer when the run ended in
 *  an instability before the later times (those rows are absent). */
VSC_API size_t vsc_result_sample_rows(const vsc_result *res);
/** The sample rows themselves (see vsc_result_sample_rows()); NULL when
 *  none were requested. */
VSC_API const double *vsc_result_sample_data(const vsc_result *res);

/** A radial profile of the circular actuator (shape = circular). */
typedef struct vsc_profile {
  int cycle;          /**< 1-based cycle */
  int at_end;         /**< 0: at the cycle's strain maximum; 1: at the end of the cycle (V = 0);
                           2: at the instability that ended the run (VSC_PROFILE_AT_INSTABILITY) */
  double time_s;      /**< time of the snapshot, s */
  double voltage_V;   /**< voltage then, V */
  const double *data; /**< rows x cols, row-major (see vsc_result_profile_name); owned by the result */
} vsc_profile;

/** vsc_profile.at_end of the snapshot at the instability that ended a run. */
#define VSC_PROFILE_AT_INSTABILITY 2

/** Number of profile snapshots: two per completed cycle (maximum, end) for
 *  shape = circular with record_profiles, and one more at the instability
 *  when the run ended at one; 0 otherwise. */
VSC_API size_t vsc_result_n_profiles(const vsc_result *res);
/** Snapshot i, 0-based in time order; NULL out of range. Owned by res. */
VSC_API const vsc_profile *vsc_result_profile(const vsc_result *res, size_t i);
/** Rows per snapshot: one per radial element, centre to ring (element midpoints). */
VSC_API size_t vsc_result_profile_rows(const vsc_result *res);
/** Columns per profile row (6 + 2 per maxwell branch + 3 per finite-linear one; see vsc_result_profile_name()). */
VSC_API size_t vsc_result_profile_cols(const vsc_result *res);
/** Column name with unit: "R_m" (reference radius), "r_m" (current radius),
 *  "lambda1" (radial), "lambda2" (hoop), "xi1_NAME", "xi2_NAME" per branch
 *  (and "xi3_NAME" for a finite-linear one),
 *  "s1_Pa", "s2_Pa" (total nominal stresses, per unit reference area,
 *  electrostatic part included). NULL out of range. */
VSC_API const char *vsc_result_profile_name(const vsc_result *res, size_t col);
/** The profile column named column ("lambda1", "s1_Pa"), or (size_t)-1
 *  when the profiles have none. */
VSC_API size_t vsc_result_profile_column(const vsc_result *res, const char *column);

/* ------------------------------------------------------------------------
 * Quasi-static equilibrium (no time integration).
 * ------------------------------------------------------------------------ */

/** Which quasi-static limit of the viscoelastic model. */
typedef enum vsc_quasistatic {
  VSC_QS_INSTANTANEOUS = 0, /**< branches frozen as at rest: xi = lambda_p (a finite-linear branch's
                                 A = C^-1 of the prestretch: a neo-Hookean spring of modulus G at lambda/lambda_p) */
  VSC_QS_RELAXED = 1        /**< branches fully relaxed: xi = lambda, A = C^-1; they carry no stress */
} vsc_quasistatic;

/** Closed form of (1') solved for V: the voltage (V) that holds the
 *  membrane at stretch lambda. Returns VSC_EINVAL when lambda is outside
 *  the admissible range or no real voltage holds it (V^2 < 0). */
VSC_API int vsc_equilibrium_voltage(const vsc_config *cfg, vsc_quasistatic mode, double stretch, double *voltage_V,
                                    vsc_error *err);

/** Equilibrium stretch at voltage V on the branch continuous with V = 0.
 *  Returns VSC_OK, or VSC_ENOEQUIL past the fold of that branch.
 *  shape = circular: the radial boundary-value problem (dashpots frozen at
 *  lambda_p, or branches removed when relaxed); stretch = r(A)/A at the
 *  electrode edge, so the areal strain is (stretch/lambda_p)^2 - 1.
 *  vsc_equilibrium_voltage and vsc_critical_voltage are homogeneous-only
 *  and return VSC_EINVAL for shape = circular. */
VSC_API int vsc_equilibrium_stretch(const vsc_config *cfg, vsc_quasistatic mode, double voltage_V, double *stretch,
                                    vsc_error *err);

/** How far vsc_critical_voltage() looks for a fold when no spring locks:
 *  up to this multiple of the prestretch (an areal stretch of 10^4 over the
 *  prestretched membrane, beyond the breaking stretch of any elastomer). */
#define VSC_FOLD_SCAN_RATIO 100.0

/** Critical (pull-in) voltage of the branch: the fold of V(lambda).
 *  *exists = 0 when V(lambda) rises monotonically up to the strain-stiffening
 *  limit (no pull-in), or, when no spring has one (laws without a lock), up
 *  to stretch VSC_FOLD_SCAN_RATIO x lambda_p; voltage_V and stretch are then
 *  left untouched. */
VSC_API int vsc_critical_voltage(const vsc_config *cfg, vsc_quasistatic mode, int *exists, double *voltage_V,
                                 double *stretch, vsc_error *err);

/** One quasi-static limit of the voltage-stretch curves (schema group
 *  VSC_GROUP_STABILITY_CURVE). */
typedef struct vsc_stability_curve {
  int mode;                  /**< a vsc_quasistatic: VSC_QS_INSTANTANEOUS or VSC_QS_RELAXED */
  int exists;                /**< 1 when V(lambda) folds (pull-in) below stretch_limit */
  double critical_voltage_V; /**< the fold's voltage, V; NaN when none */
  double critical_stretch;   /**< lambda at the fold; NaN when none */
  double critical_strain;    /**< (lambda/lambda_p)^2 - 1 at the fold; NaN when none */
  double stretch_limit;      /**< supremum of the admissible stretch (the strain-stiffening limit);
                                  INFINITY when none is found below VSC_FOLD_SCAN_RATIO lambda_p */
} vsc_stability_curve;

/** One stretch of the curves (schema group VSC_GROUP_STABILITY_POINT). */
typedef struct vsc_stability_point {
  double stretch;                 /**< lambda */
  double areal_strain;            /**< (lambda/lambda_p)^2 - 1 */
  double voltage_instantaneous_V; /**< V holding lambda with xi = lambda_p, V; NaN where none does */
  double voltage_relaxed_V;       /**< V holding lambda with xi = lambda, V; NaN where none does */
} vsc_stability_point;

/** The quasi-static stability of a configuration (`viscodea stability`):
 *  both limits' curves on one grid and their folds. Opaque; freed with
 *  vsc_stability_free(). */
typedef struct vsc_stability vsc_stability;

/** Compute both curves of cfg (validated first; homogeneous model) on
 *  n_points >= 2 stretches from lambda_p up to (not including) the larger
 *  stiffening limit, or, without one, to the larger of twice the furthest
 *  fold and 3 lambda_p. VSC_OK and *out, or the failure (*out NULL). */
VSC_API int vsc_stability_compute(const vsc_config *cfg, size_t n_points, vsc_stability **out, vsc_error *err);
/** Free; NULL is accepted. */
VSC_API void vsc_stability_free(vsc_stability *s);
/** The curve of mode (VSC_QS_INSTANTANEOUS or VSC_QS_RELAXED); NULL out of
 *  range. Owned by s. */
VSC_API const vsc_stability_curve *vsc_stability_curve_of(const vsc_stability *s, int mode);
/** The grid: *n points (any pointer may be NULL), owned by s. */
VSC_API const vsc_stability_point *vsc_stability_points(const vsc_stability *s, size_t *n);
/** The upper end of the grid (not a point of it). */
VSC_API double vsc_stability_stretch_end(const vsc_stability *s);
/** The prestretch lambda_p the curves start from. */
VSC_API double vsc_stability_prestretch(const vsc_stability *s);

/* ------------------------------------------------------------------------
 * Parameter sweeps: the Cartesian product of the values of some keys, one
 * vsc_run per case, on several threads.
 *
 *   vsc_sweep *s; vsc_sweep_new(&cfg, &s, &err);
 *   vsc_sweep_add(s, "voltage.ramp=250:1000:4", &err);
 *   vsc_sweep_add(s, "electrode.model=gent,neo-hookean", &err);
 *   vsc_sweep_row *rows = calloc(vsc_sweep_n_cases(s), sizeof *rows);
 *   vsc_sweep_options o; vsc_sweep_options_default(&o); o.jobs = 4;
 *   vsc_sweep_run(s, &o, 0, 1, vsc_sweep_n_cases(s), rows, &err);
 *
 * Every case writes only its own row, so the rows do not depend on the
 * number of threads. A case that cannot be set up or run records its error
 * in its row; the sweep goes on. The threads are POSIX threads of the
 * library's own (docs/library.md).
 * ------------------------------------------------------------------------ */

#define VSC_SWEEP_MAX_AXES 16          /**< most keys one sweep varies */
#define VSC_SWEEP_MAX_CASES 100000000L /**< most cases of one sweep */
#define VSC_SWEEP_ERROR_MAX 512        /**< size of vsc_sweep_row.error */
#define VSC_SWEEP_VALUE_MAX 1024       /**< room for a value's text (vsc_sweep_axis_value()) */

/** What one case produced (schema group VSC_GROUP_SWEEP). Plain data of
 *  fixed size. */
typedef struct vsc_sweep_row {
  int status;                                  /**< vsc_run()'s: VSC_OK, VSC_INSTABILITY, or < 0 (failed) */
  vsc_summary summary;                         /**< the run as a whole; NaN-filled when the case failed */
  vsc_instability instability;                 /**< occurred 0 when none */
  vsc_cycle last_cycle;                        /**< the last completed cycle; cycle 0 and NaN values when none */
  char error[VSC_SWEEP_ERROR_MAX];             /**< the library's message (naming its key) when status < 0, else "" */
  vsc_stability_curve stability_instantaneous; /**< with vsc_sweep_options.compute_stability: the case's
                                                    quasi-static limit with the dashpots frozen (as
                                                    vsc_stability_compute() on 400 points); NaN otherwise */
  vsc_stability_curve stability_relaxed;       /**< the same, dashpots fully relaxed */
} vsc_sweep_row;

/** A sweep: a base configuration and the varied keys. Opaque; read only
 *  once built (distinct threads may then run it at once). */
typedef struct vsc_sweep vsc_sweep;

/** A sweep of base (copied) with no varied key yet (one case: base).
 *  VSC_OK or VSC_ENOMEM. */
VSC_API int vsc_sweep_new(const vsc_config *base, vsc_sweep **out, vsc_error *err);
/** Free; NULL is accepted. */
VSC_API void vsc_sweep_free(vsc_sweep *s);

/** Vary one key: "KEY=v1,v2,..." (values as text, numbers or names, as
 *  vsc_config_set() reads them: electrode.model=gent,neo-hookean) or
 *  "KEY=start:stop:count" (count >= 1 numbers evenly spaced from start to
 *  stop, both included). Every value is tried on the base now: an unknown
 *  key, a key of a [branch.NAME] the base lacks, or a value the key cannot
 *  take is refused (VSC_EINVAL, VSC_EUNKNOWN_KEY, ...: err names the key),
 *  but a number outside the key's admissible range is not (only its cases
 *  fail, each with its error). Added axes vary in nested-loop order, the
 *  last fastest. */
VSC_API int vsc_sweep_add(vsc_sweep *s, const char *spec, vsc_error *err);
/** The same from a key and n values as text. */
VSC_API int vsc_sweep_add_values(vsc_sweep *s, const char *key, const char *const *values, int n, vsc_error *err);

/** Number of cases (the product of the axes' sizes; 1 with no axis). */
VSC_API long vsc_sweep_n_cases(const vsc_sweep *s);
/** Number of varied keys. */
VSC_API int vsc_sweep_n_axes(const vsc_sweep *s);
/** The dotted key of axis a; NULL out of range. */
VSC_API const char *vsc_sweep_axis_key(const vsc_sweep *s, int a);
/** The number of values of axis a (0 out of range). */
VSC_API int vsc_sweep_axis_size(const vsc_sweep *s, int a);
/** Value i of axis a as the text applied (a list's as given, a range's
 *  number start + i (stop - start)/(count - 1), the last exactly stop, in
 *  the fewest digits that read back exactly), into buf (n bytes); NULL out
 *  of range. */
VSC_API const char *vsc_sweep_axis_value(const vsc_sweep *s, int a, int i, char *buf, size_t n);
/** Case c (0-based) as an index into each axis (idx[0 .. n_axes-1]). */
VSC_API void vsc_sweep_case_indices(const vsc_sweep *s, long c, int *idx);
/** Case c's configuration: the base with its values applied (not
 *  validated). VSC_OK, or the status of the first value that could not be
 *  set (err says which), VSC_ERANGE out of range. */
VSC_API int vsc_sweep_case_config(const vsc_sweep *s, long c, vsc_config *out, vsc_error *err);

/** Called after each finished case with the cases done so far and the
 *  total of the call, never concurrently; non-zero stops the sweep. */
typedef int (*vsc_sweep_callback)(long done, long total, void *user);

/** How a sweep runs. */
typedef struct vsc_sweep_options {
  int jobs;                    /**< threads (default 1; at most 4096) */
  int compute_energy;          /**< energy accounting, as vsc_run_options (default 0: the last cycle's
                                    energies are NaN, at about 1/1.75 of the cost) */
  vsc_sweep_callback progress; /**< default NULL */
  void *user;                  /**< passed to progress */
  int compute_stability;       /**< also each case's critical (pull-in) voltages (default 0; the
                                    homogeneous membrane only, NaN for a circular one) */
} vsc_sweep_options;

/** Fill o with the defaults. */
VSC_API void vsc_sweep_options_default(vsc_sweep_options *o);

/** Run cases first + k stride into rows[k], k = 0 .. count - 1 (stride > 1:
 *  the share of one process of several), each as vsc_run() with no history
 *  and the limit cycle computed. VSC_OK when every case ran (whatever its
 *  outcome); VSC_ESTOPPED when the callback stopped it (the cases not run
 *  have that status); VSC_EINVAL for bad arguments; VSC_ENOMEM. */
VSC_API int vsc_sweep_run(const vsc_sweep *s, const vsc_sweep_options *opt, long first, long stride, long count,
                          vsc_sweep_row *rows, vsc_error *err);

/* ------------------------------------------------------------------------
 * Frequency response: the periodic steady state at each frequency of a
 * sine (docs/dynamics.md).
 *
 * For every frequency the configuration's sine (either form) is driven at
 * that frequency and its periodic steady state is found directly, by
 * Newton's method on the one-period map of the whole state (shooting; the
 * monodromy matrix by differences of the map), each frequency starting
 * from the previous one's orbit: the cost does not grow with tau f. The
 * Floquet multipliers are the eigenvalues of the monodromy matrix at the
 * orbit. Harmonics are quadratures over the period on the integrator's
 * dense solution. With [inertia], frequencies below the membrane's natural
 * frequency / VSC_RESPONSE_QS_RATIO use the quasi-static model, which is
 * its limit there to (f/f0)^2 <= 1e-6 (docs/dynamics.md).
 *
 *   vsc_response_point *pts = calloc(n, sizeof *pts);
 *   vsc_response_options o; vsc_response_options_default(&o);
 *   rc = vsc_response_run(&cfg, freqs_Hz, n, &o, pts, &err);
 *
 * Plain data in, plain structs out: a binding passes an array of
 * frequencies and reads the points (schema-free fields below).
 * ------------------------------------------------------------------------ */

/** Below f0 / VSC_RESPONSE_QS_RATIO the response of the homogeneous
 *  membrane with [inertia] is the quasi-static model's (the inertial force
 *  is (f/f0)^2 of the elastic one: 1e-6 here). */
#define VSC_RESPONSE_QS_RATIO 1000.0
/** The same for shape = circular, f0 its lowest radial mode: the explicit
 *  method resolves the mesh's highest mode, whose period is ~1/40 of the
 *  lowest one's, so that an inertial period costs ~f0/f times more steps at
 *  low frequency; below f0/30 the quasi-static model, (f/f0)^2 <= 1.1e-3
 *  (those points say so in their note). vsc_response_options.qs_ratio
 *  changes either. */
#define VSC_RESPONSE_QS_RATIO_CIRCULAR 30.0
/** Multipliers kept per point (the largest by modulus). */
#define VSC_RESPONSE_MULTIPLIERS 8
/** Size of vsc_response_point.note. */
#define VSC_RESPONSE_NOTE_MAX 256

/** Outcome at one frequency. */
typedef enum vsc_response_status {
  VSC_RESPONSE_OK = 0,           /**< the periodic orbit of the drive's period was found and is stable */
  VSC_RESPONSE_INSTABILITY = 1,  /**< the orbit reaches an instability (pull-in of the quasi-static model,
                                      wrinkling, a runaway): note says which */
  VSC_RESPONSE_NOT_PERIODIC = 2, /**< the orbit of the drive's period exists but is unstable (a multiplier
                                      outside the unit circle: period doubling, a fold): the response is not
                                      periodic; the strain and energy fields are NaN, the multipliers set */
  VSC_RESPONSE_FAILED = 3,       /**< the orbit was not determined (no convergence, an integration failure):
                                      note says why; the fields are NaN */
  VSC_RESPONSE_NOT_RUN = 4       /**< not computed (the run was stopped by the progress callback) */
} vsc_response_status;

/** Short name of a status: "ok", "instability", "not periodic", "failed",
 *  "not run"; never NULL. */
VSC_API const char *vsc_response_status_name(int status);

/** The periodic steady state at one frequency. Strains are areal strains
 *  (relative to the prestretched state); over one period from t = 0, the
 *  start of the sine, strain(t) ~ strain_mean + sum_k A_k sin(2 pi k f t +
 *  phi_k). Energies per cycle per unit reference volume of elastomer (as
 *  the cycle energies of vsc_cycle). */
typedef struct vsc_response_point {
  double frequency_Hz;                       /**< the drive's frequency, Hz */
  int status;                                /**< a vsc_response_status */
  double strain_mean;                        /**< time average of the strain over the period */
  double strain_amplitude;                   /**< (strain_max - strain_min) / 2 */
  double strain_max;                         /**< largest strain over the period (of the continuous solution) */
  double strain_min;                         /**< smallest strain over the period */
  double h1_amplitude;                       /**< A_1, the first harmonic's amplitude (strain) */
  double h1_phase_deg;                       /**< phi_1, degrees in (-180, 180] */
  double h2_amplitude;                       /**< A_2 */
  double h2_phase_deg;                       /**< phi_2, degrees in (-180, 180] */
  double heat_per_cycle_J_per_m3;            /**< viscous dissipation over the period, J/m^3 */
  double electrical_work_per_cycle_J_per_m3; /**< electrical work into the film over the period, J/m^3 (equals
                                                  the heat in the steady state) */
  double floquet_max; /**< largest |multiplier| of the one-period map at the orbit (< 1: stable) */
  int n_multipliers;  /**< multipliers stored below (at most VSC_RESPONSE_MULTIPLIERS, the largest by
                                   modulus, in decreasing modulus) */
  double multiplier_re[VSC_RESPONSE_MULTIPLIERS]; /**< their real parts */
  double multiplier_im[VSC_RESPONSE_MULTIPLIERS]; /**< their imaginary parts */
  int inertial;                                   /**< 1: computed with the inertial model, 0: the quasi-static one */
  int periods;                                    /**< one-period maps integrated for this point (the cost) */
  long steps;                                     /**< integrator steps for this point */
  double map_residual;              /**< largest |P(x) - x| of the free states at the orbit (scaled, dimensionless) */
  char note[VSC_RESPONSE_NOTE_MAX]; /**< why the status is not ok; for an ok point what the reader should know
                                         (a quasi-static limit above (f/f0)^2 = 1e-6, snap-throughs per
                                         period), else "" */
} vsc_response_point;

/** Called after each frequency with the points done and the total, never
 *  concurrently; non-zero stops (the rest are VSC_RESPONSE_NOT_RUN). */
typedef int (*vsc_response_callback)(size_t done, size_t total, void *user);

/** How a response runs. */
typedef struct vsc_response_options {
  int jobs;                       /**< threads for the monodromy matrix's columns (default 1, at most 256); the
                                       points are the same bit for bit for any number */
  vsc_response_callback progress; /**< default NULL */
  void *user;                     /**< passed to progress */
  double qs_ratio;                /**< with [inertia], the quasi-static model below f0 / qs_ratio (default 0:
                                       VSC_RESPONSE_QS_RATIO, VSC_RESPONSE_QS_RATIO_CIRCULAR for shape =
                                       circular) */
} vsc_response_options;

/** Fill o with the defaults. */
VSC_API void vsc_response_options_default(vsc_response_options *o);

/** The periodic steady state of cfg (validated; its voltage a sine, in
 *  either form) at each of the n frequencies (Hz, > 0), in the order given
 *  (each starts from the previous one's orbit), into out[0 .. n). A point
 *  that cannot be computed says so in its status, and the call still
 *  returns VSC_OK (also when the callback stopped it: the points not
 *  computed are VSC_RESPONSE_NOT_RUN). VSC_EINVAL for an unusable
 *  configuration (not a sine, a frequency not > 0), VSC_ENOMEM. */
VSC_API int vsc_response_run(const vsc_config *cfg, const double *frequencies_Hz, size_t n,
                             const vsc_response_options *opt, vsc_response_point *out, vsc_error *err);

/** Undamped natural frequency of the configuration with [inertia], Hz:
 *  the membrane linearised about the equilibrium at the sine's offset
 *  (peak form: its mean, peak/2 unipolar, 0 bipolar; another waveform: 0 V) with the dashpots
 *  frozen at lambda_p, voltage controlled; shape = circular: the lowest
 *  radial mode. NaN (and VSC_OK) without [inertia]; VSC_ENOEQUIL when there
 *  is no stable equilibrium at the offset. */
VSC_API int vsc_response_natural_frequency(const vsc_config *cfg, double *f0_Hz, vsc_error *err);

/* ------------------------------------------------------------------------
 * Parameter identification: fit config keys to measured areal strain.
 *
 * A vsc_fit holds one or more datasets, each a complete configuration (a
 * base configuration with that experiment's overrides already applied)
 * plus measured points, and the free parameters: numeric configuration
 * keys by dotted name ("equilibrium.mu", "branch.beta.tau"), shared by all
 * datasets. vsc_fit_run() minimises the sum over all points of
 * (simulated - measured areal strain)^2 with GSL's trust-region
 * Levenberg-Marquardt (gsl_multifit_nlinear), each residual evaluation
 * being one vsc_run() per dataset. Typical use:
 *
 *   vsc_fit *f; vsc_fit_new(&f, &err);
 *   vsc_fit_add_dataset(f, "grease", &cfg, VSC_FIT_HISTORY, t_s, strain, n, &err);
 *   vsc_fit_add_parameter(f, "equilibrium.mu", VSC_FIT_AUTO, NAN, NAN, &err);
 *   rc = vsc_fit_run(f, &err);   // VSC_OK converged, VSC_ENOCONV not
 *   const vsc_fit_report *r = vsc_fit_get_report(f);
 *   vsc_fit_free(f);
 *
 * A vsc_fit is used by one thread at a time; distinct ones are independent.
 * ------------------------------------------------------------------------ */

/** Most free parameters of one fit (sizes the arrays of vsc_fit_report). */
#define VSC_FIT_MAX_PARAMS 16

/** What a dataset's points are. */
typedef enum vsc_fit_data_kind {
  VSC_FIT_HISTORY = 0, /**< x = time, s from the start of the run (strictly increasing); y = areal strain then */
  VSC_FIT_CYCLE_MAX =
      1 /**< x = cycle number, 1-based whole numbers (strictly increasing); y = that cycle's maximum areal strain */
} vsc_fit_data_kind;

/** The space a parameter is fitted in (before its bounds transform). */
typedef enum vsc_fit_space {
  VSC_FIT_AUTO = 0,  /**< log when the starting value is > 0, else linear */
  VSC_FIT_LOG = 1,   /**< g = ln p: p stays positive, steps are relative */
  VSC_FIT_LINEAR = 2 /**< g = p / |p0| (p0 the starting value, 1 when it is 0) */
} vsc_fit_space;

/** Every reason a fit stops, once, as X(name, outcome, detail): the enum
 *  vsc_fit_reason and vsc_fit_reason_string() (outcome followed by detail:
 *  "converged: the step became smaller than xtol") are generated from it. */
#define VSC_FIT_REASON_TABLE(X)                                                                      \
  X(VSC_FIT_NOT_RUN, "", "not run")                                                                  \
  X(VSC_FIT_SMALL_STEP, "converged: ", "the step became smaller than xtol")                          \
  X(VSC_FIT_SMALL_GRADIENT, "converged: ", "the gradient became smaller than gtol")                  \
  X(VSC_FIT_MAX_ITERATIONS, "not converged: ", "max_iterations reached")                             \
  X(VSC_FIT_NO_PROGRESS, "not converged: ", "no step reduces the residual (trust region collapsed)") \
  X(VSC_FIT_STOPPED, "", "stopped by the progress callback")                                         \
  X(VSC_FIT_FAILED, "failed: ", "the simulation cannot be evaluated")

/** @cond VSC_INTERNAL */
#define VSC_FIT_REASON_ENUM_(name, outcome, detail) name,
/** @endcond */
/** Why the best start of a fit stopped; names and texts:
 *  VSC_FIT_REASON_TABLE. */
typedef enum vsc_fit_reason { VSC_FIT_REASON_TABLE(VSC_FIT_REASON_ENUM_) } vsc_fit_reason;
#undef VSC_FIT_REASON_ENUM_

/** Static text for a reason; never NULL. */
VSC_API const char *vsc_fit_reason_string(vsc_fit_reason reason);

/** Options of the minimiser, by value; fill with vsc_fit_params_default(). */
typedef struct vsc_fit_params {
  int max_iterations; /**< accepted LM iterations per start (default 100) */
  double xtol;        /**< small-step test of gsl_multifit_nlinear_test on the transformed parameters (default 1e-8) */
  double gtol;        /**< small-gradient test, ditto (default 1e-10; the residuals are strains, O(0.01-1)) */
  double fd_step;     /**< central-difference step of the Jacobian in the transformed parameter u, times max(1, |u|), or
                            itself for a log-space parameter without bounds (u = ln p; default 1e-4) */
  int starts; /**< number of starts (default 1): start 0 is the configured values, the others random (see start_spread) */
  double
      start_spread; /**< random starts: the transformed value g plus start_spread * N(0,1) (default 0.5: a factor e^0.5 in log space), or uniform inside two bounds */
  unsigned long seed; /**< seed of the random starts (default 1): the fit is deterministic */
  int jobs;           /**< threads for the simulations of a residual or Jacobian evaluation (default 1, at most
                            4096): the Jacobian's 2 x parameters x datasets runs, a residual's datasets; every
                            number of the report is the same, bit for bit, for any jobs */
} vsc_fit_params;

/** Fill p with the documented defaults. */
VSC_API void vsc_fit_params_default(vsc_fit_params *p);

/** Passed to the progress callback once per iteration of every start. */
typedef struct vsc_fit_progress {
  int start;               /**< 0-based start */
  int iteration;           /**< 0 for the starting point */
  double rms;              /**< residual RMS at the current point (areal strain) */
  int n_params;            /**< number of free parameters */
  const double *values;    /**< current parameter values, physical units, n_params */
  const char *const *keys; /**< their dotted keys */
} vsc_fit_progress;

/** Return 0 to continue, non-zero to stop the fit (reason VSC_FIT_STOPPED). */
typedef int (*vsc_fit_callback)(const vsc_fit_progress *progress, void *user);

/** How well the data determine one free parameter (vsc_fit_report.determination).
 *  The verdict comes from the singular values of the Jacobian in the fitted
 *  spaces g (ln p, or p / |p0|), scaled by the noise level sigma:
 *  docs/fit.md, "Identifiability". */
typedef enum vsc_fit_determination {
  VSC_FIT_DETERMINED = 0,        /**< its 95 % interval has a half-width in g of at most VSC_FIT_HALFWIDTH_MAX */
  VSC_FIT_NO_EFFECT = 1,         /**< the data do not depend on it at all (its Jacobian column is zero) */
  VSC_FIT_COMBINATION = 2,       /**< the data depend on it only through a combination with other free
                                 parameters (rank-deficient Jacobian): see vsc_fit_report.combination */
  VSC_FIT_POORLY_DETERMINED = 3, /**< determined in principle, but its 95 % interval is wider than
                                 VSC_FIT_HALFWIDTH_MAX in g (near-degenerate) */
  VSC_FIT_AT_BOUND = 4,          /**< the fit ended on one of its --bound values */
  VSC_FIT_NO_ERRORS = 5          /**< no Jacobian at the solution (the fit failed): nothing is known */
} vsc_fit_determination;

/** Short name of a determination, for machine-readable output: "determined",
 *  "no_effect", "combination_only", "poorly_determined", "at_bound",
 *  "no_errors"; never NULL. */
VSC_API const char *vsc_fit_determination_name(vsc_fit_determination d);

/** Largest 95 % half-width, in the fitted space g, of a parameter (or a
 *  combination) that counts as determined: a factor e = 2.72 either way in
 *  log space (the interval [p/e, p e] is wider than p itself), +-|p0| in
 *  linear space. */
#define VSC_FIT_HALFWIDTH_MAX 1.0
/** Singular values of the scaled Jacobian below this fraction of the
 *  largest are taken as zero (rank deficiency): above the accuracy of the
 *  central-difference Jacobian (~1e-6 relative, see docs/fit.md). */
#define VSC_FIT_RANK_RTOL 1e-5

/** Outcome of vsc_fit_run(), for the best start (lowest residual). */
typedef struct vsc_fit_report {
  int converged;           /**< 1 when the best start passed a convergence test */
  vsc_fit_reason reason;   /**< why the best start stopped */
  char note[384];          /**< details: a failed simulation's message, a rank-deficient Jacobian, ... ("" if none) */
  int iterations;          /**< LM iterations of the best start */
  long evaluations;        /**< residual evaluations over all starts (each one vsc_run per dataset) */
  long failed_evaluations; /**< evaluations where a simulation failed or ended in an instability (penalised) */
  int starts;              /**< starts run */
  int starts_converged;    /**< of which converged */
  int best_start;          /**< 0-based */
  size_t n_points;         /**< data points, all datasets */
  int n_params;            /**< free parameters */
  int dof;                 /**< n_points - n_params */
  double ssr;              /**< sum of squared residuals at the best point (strain^2) */
  double rms;              /**< sqrt(ssr / n_points), areal strain */
  double sigma;            /**< sqrt(ssr / dof): the noise level the errors are scaled by */
  double t_quantile;       /**< Student t quantile 0.975 at dof: half-width = t * standard error in g */
  double value[VSC_FIT_MAX_PARAMS]; /**< fitted values, physical units of each key */
  double std_error
      [VSC_FIT_MAX_PARAMS]; /**< linearised standard errors, physical units (delta method); NaN when not identifiable */
  double ci_low[VSC_FIT_MAX_PARAMS];    /**< 95 % interval: g +- t sigma_g mapped back (asymmetric in log space), inside
                                             the key's admissible range and the bounds (ci_clipped); NaN when not identifiable */
  double ci_high[VSC_FIT_MAX_PARAMS];   /**< upper end of the 95 % interval */
  int identifiable[VSC_FIT_MAX_PARAMS]; /**< 1 when the data determine it (determination[j] == VSC_FIT_DETERMINED);
                                             0: not determined alone, too wide, or at a bound (see determination) */
  vsc_fit_space space[VSC_FIT_MAX_PARAMS]; /**< resolved space (never AUTO) */
  double correlation
      [VSC_FIT_MAX_PARAMS *
       VSC_FIT_MAX_PARAMS]; /**< row-major n_params x n_params, in g space; NaN rows for non-identifiable ones */
  /* Identifiability (docs/fit.md, "Identifiability"). J_g is the Jacobian of
   * the residuals with respect to the fitted-space values g (ln p, or
   * p / |p0|) of the parameters not at a bound: strain per unit of g. */
  int identified; /**< 1 when every free parameter is VSC_FIT_DETERMINED (identifiable[] all 1) */
  vsc_fit_determination determination
      [VSC_FIT_MAX_PARAMS]; /**< per parameter; identifiable[j] == (determination[j] == VSC_FIT_DETERMINED) */
  double halfwidth_g[VSC_FIT_MAX_PARAMS]; /**< 95 % half-width of g_j, t sigma sqrt(((J_g^T J_g)^+)_jj), also when
                                               it is too wide to be a result; +inf when the parameter lies in
                                               a null direction of J_g; NaN at a bound or without a Jacobian */
  int ci_clipped[VSC_FIT_MAX_PARAMS];     /**< bit 0: ci_low, bit 1: ci_high was moved in to the end of the
                                               key's admissible range (or of its bounds) */
  int n_singular; /**< singular values of J_g: the parameters not at a bound (0 without a Jacobian) */
  int rank;       /**< of them, those above VSC_FIT_RANK_RTOL times the largest */
  double singular_value[VSC_FIT_MAX_PARAMS];                       /**< of J_g, descending, strain per unit of g */
  double singular_vector[VSC_FIT_MAX_PARAMS * VSC_FIT_MAX_PARAMS]; /**< row k (k < n_singular): the right
                                               singular vector of singular_value[k], n_params components
                                               on the g of each parameter (0 for those at a bound) */
  int n_undetermined; /**< the last n_undetermined singular vectors are the undetermined directions:
                               a singular value below the rank threshold, or a 95 % half-width
                               t sigma / singular_value above VSC_FIT_HALFWIDTH_MAX */
  int n_combinations; /**< combinations of the parameters that are not determined alone which
                               are determined: orthogonal to every undetermined direction */
  double combination[VSC_FIT_MAX_PARAMS * VSC_FIT_MAX_PARAMS]; /**< row i: n_params coefficients on g
                                               (0 for the parameters not involved); scaled so that the
                                               smallest non-zero |coefficient| is 1 and the first is > 0 */
  double combination_value[VSC_FIT_MAX_PARAMS];                /**< sum_j combination[i][j] g_j at the fit */
  double combination_halfwidth[VSC_FIT_MAX_PARAMS];            /**< its 95 % half-width (same units) */
} vsc_fit_report;

/** Opaque fit: datasets, free parameters, options, and after
 *  vsc_fit_run() the report. Created by vsc_fit_new(), freed with
 *  vsc_fit_free(). */
typedef struct vsc_fit vsc_fit;

/** A new, empty fit; free with vsc_fit_free(). VSC_OK or VSC_ENOMEM. */
VSC_API int vsc_fit_new(vsc_fit **out, vsc_error *err);
/** Free a fit and everything it holds; NULL is accepted. */
VSC_API void vsc_fit_free(vsc_fit *fit);

/** Add a dataset: cfg (copied; validated here) with its overrides already
 *  applied, and n points (x[i], y[i]) as described by kind (both arrays
 *  copied). name (1 .. VSC_NAME_MAX-1 characters) appears in messages.
 *  Points must be finite; history times strictly increasing inside
 *  [0, cycles * period]; cycle numbers whole, strictly increasing, in
 *  1 .. voltage.cycles. VSC_EINVAL with the index of the offending point. */
VSC_API int vsc_fit_add_dataset(vsc_fit *fit, const char *name, const vsc_config *cfg, vsc_fit_data_kind kind,
                                const double *x, const double *y, size_t n, vsc_error *err);

/** Free a parameter: a real-valued numeric key (not an enum, not an
 *  integer such as voltage.cycles) present in every dataset's
 *  configuration; its starting value is the first dataset's. lower/upper
 *  are optional bounds (NaN or +-inf for none), strictly around the start.
 *  VSC_FIT_LOG needs a positive start. Datasets added later are checked by
 *  vsc_fit_run(). */
VSC_API int vsc_fit_add_parameter(vsc_fit *fit, const char *dotted_key, vsc_fit_space space, double lower, double upper,
                                  vsc_error *err);

/** Replace the minimiser's options (checked: VSC_EINVAL naming the field). */
VSC_API int vsc_fit_set_params(vsc_fit *fit, const vsc_fit_params *params, vsc_error *err);

/** Called after every iteration (cb NULL: none). */
VSC_API void vsc_fit_set_callback(vsc_fit *fit, vsc_fit_callback cb, void *user);

/** Run the fit. VSC_OK when the best start converged; VSC_ENOCONV when it
 *  did not (the report and the best point so far are still available);
 *  VSC_EINVAL for an unusable set-up (no dataset, no parameter, fewer points
 *  than parameters + 1, a key missing from a dataset, a starting value at
 *  which the simulation fails); other negative codes on failure. */
VSC_API int vsc_fit_run(vsc_fit *fit, vsc_error *err);

/** The report of the last vsc_fit_run(); reason VSC_FIT_NOT_RUN before. */
VSC_API const vsc_fit_report *vsc_fit_get_report(const vsc_fit *fit);

/** Number of free parameters added. */
VSC_API int vsc_fit_n_params(const vsc_fit *fit);
/** Dotted key of parameter i (0-based); NULL out of range. */
VSC_API const char *vsc_fit_param_key(const vsc_fit *fit, int i);
/** Number of datasets added. */
VSC_API int vsc_fit_n_datasets(const vsc_fit *fit);
/** Name of dataset d (0-based, in the order added); NULL out of range. */
VSC_API const char *vsc_fit_dataset_name(const vsc_fit *fit, int d);

/** Set the fitted values into cfg (any configuration having the keys). */
VSC_API int vsc_fit_apply(const vsc_fit *fit, vsc_config *cfg, vsc_error *err);

/** Writes sum_j coef[j] * term_j, coef[] being n_params coefficients on
 *  the fitted-space values g (a row of vsc_fit_report.combination or
 *  .singular_vector), into buf: "ln(equilibrium.mu) - 2 ln(elastomer.thickness)";
 *  a linear-space parameter contributes (coef / |p0|) key. Coefficients
 *  below 1e-3 of the largest are left out. Returns the length it needed
 *  (as snprintf), or -1 for a NULL argument. */
VSC_API int vsc_fit_combination_string(const vsc_fit *fit, const double *coef, char *buf, size_t n);

/** Dataset d's configuration as the fit simulates it at the fitted values
 *  (the values written in, the run cut to the cycles the data need): run it
 *  with a history for the continuous model between the data points.
 *  VSC_EINVAL before a run or out of range. */
VSC_API int vsc_fit_dataset_config(const vsc_fit *fit, int d, vsc_config *out, vsc_error *err);

/** Simulated values at dataset d's points at the fitted values (n points,
 *  owned by fit; NaN where the simulation ended early); NULL before a run
 *  or out of range. */
VSC_API const double *vsc_fit_dataset_model(const vsc_fit *fit, int d, size_t *n);

/* ---- the fit's results as schema records ------------------------------------
 *
 * What vsc_fit_run() found, as records of the result schema (schema.h:
 * VSC_GROUP_FIT, _FIT_PARAMETER, _FIT_DIRECTION, _FIT_COMBINATION,
 * _FIT_DATASET), from which `viscodea fit --json` and the Python binding's
 * fit result are written. They restate vsc_fit_report per parameter, per
 * undetermined direction, per determined combination and per dataset, with
 * the texts the report prints. Each getter fills *out (NaN and "" for what
 * does not exist) and returns VSC_OK, or VSC_EINVAL before a run, out of
 * range or for a NULL argument.
 * ------------------------------------------------------------------------ */

/** The fit as a whole (schema group VSC_GROUP_FIT): the top level of
 *  `viscodea fit --json`. */
typedef struct vsc_fit_summary {
  int converged;           /**< 1 when the best start passed a convergence test */
  char reason[96];         /**< vsc_fit_reason_string() of the best start's reason */
  int identified;          /**< 1 when the data determine every free parameter */
  char note[384];          /**< vsc_fit_report.note */
  int iterations;          /**< LM iterations of the best start */
  long evaluations;        /**< residual evaluations over all starts */
  long failed_evaluations; /**< of which a simulation failed or ended at an instability */
  int starts;              /**< starts run */
  int starts_converged;    /**< of which converged */
  int best_start;          /**< the best start, 1-based (vsc_fit_report.best_start + 1) */
  long points;             /**< data points of all datasets */
  int dof;                 /**< points - free parameters */
  double rms;              /**< residual RMS, areal strain */
  double sigma;            /**< sqrt(ssr / dof) */
  double t_quantile;       /**< Student t quantile 0.975 at dof */
  int rank;                /**< rank of the scaled Jacobian J_g */
  double rank_rtol;        /**< VSC_FIT_RANK_RTOL */
  double halfwidth_max;    /**< VSC_FIT_HALFWIDTH_MAX */
} vsc_fit_summary;

/** One free parameter's outcome (schema group VSC_GROUP_FIT_PARAMETER). */
typedef struct vsc_fit_parameter {
  char key[96];        /**< its dotted key */
  int space;           /**< a vsc_fit_space, resolved (log or linear) after a run */
  double start;        /**< starting value (the first dataset's), physical units */
  double value;        /**< fitted value */
  double std_error;    /**< linearised standard error; NaN when not identifiable */
  double ci_low;       /**< 95 % interval, low end; NaN when not identifiable */
  double ci_high;      /**< 95 % interval, high end */
  int ci_low_clipped;  /**< 1: ci_low was moved in to the admissible range (or a bound) */
  int ci_high_clipped; /**< 1: ci_high was */
  int identifiable;    /**< 1 when determination is VSC_FIT_DETERMINED */
  int determination;   /**< a vsc_fit_determination */
  double halfwidth_g;  /**< 95 % half-width in the fitted space g */
  double lower_bound;  /**< the bound it was given; NaN for none */
  double upper_bound;  /**< the bound it was given; NaN for none */
} vsc_fit_parameter;

/** An undetermined direction of the parameters (schema group
 *  VSC_GROUP_FIT_DIRECTION): a right singular vector of J_g whose singular
 *  value is below the rank threshold or too small for a 95 % half-width
 *  within VSC_FIT_HALFWIDTH_MAX. */
typedef struct vsc_fit_direction {
  double singular_value; /**< of J_g, strain per unit of g */
  int rank_deficient;    /**< 1 when the singular value is at most VSC_FIT_RANK_RTOL times the largest */
  double halfwidth;      /**< t sigma / singular value (+inf for a zero one) */
  double coefficients[VSC_FIT_MAX_PARAMS]; /**< on each parameter's g, in the order of the parameters; those
                                                below 1e-3 of the largest are 0 */
  char text[1024];                         /**< vsc_fit_combination_string() of the coefficients */
} vsc_fit_direction;

/** A combination of parameters the data determine although its terms are
 *  not determined alone (schema group VSC_GROUP_FIT_COMBINATION). */
typedef struct vsc_fit_combination {
  double coefficients[VSC_FIT_MAX_PARAMS]; /**< on each parameter's g (as vsc_fit_direction's) */
  char text[1024];                         /**< vsc_fit_combination_string() */
  double value;                            /**< sum_j coefficients[j] g_j at the fit */
  double halfwidth;                        /**< its 95 % half-width */
  int has_product;        /**< 1 when every term is a log-space parameter: the combination is a product */
  char product_text[512]; /**< the product prod_j p_j^c_j ("equilibrium.mu * elastomer.thickness^-2") */
  double product_value;   /**< exp(value) */
  double product_low;     /**< exp(value - halfwidth) */
  double product_high;    /**< exp(value + halfwidth) */
} vsc_fit_combination;

/** One dataset's fit (schema group VSC_GROUP_FIT_DATASET). */
typedef struct vsc_fit_dataset_result {
  char name[VSC_NAME_MAX]; /**< its name */
  int kind;                /**< a vsc_fit_data_kind */
  long points;             /**< its data points */
  double rms;              /**< RMS of model - data at the fitted values (NaN without a model) */
} vsc_fit_dataset_result;

/** The fit as a whole. */
VSC_API int vsc_fit_get_summary(const vsc_fit *fit, vsc_fit_summary *out);
/** Free parameter j (0-based, in the order added). */
VSC_API int vsc_fit_get_parameter(const vsc_fit *fit, int j, vsc_fit_parameter *out);
/** Number of undetermined directions (vsc_fit_report.n_undetermined). */
VSC_API int vsc_fit_n_directions(const vsc_fit *fit);
/** Undetermined direction k (0-based: the singular vector of the
 *  (n_singular - n_undetermined + k)-th singular value). */
VSC_API int vsc_fit_get_direction(const vsc_fit *fit, int k, vsc_fit_direction *out);
/** Number of determined combinations (vsc_fit_report.n_combinations). */
VSC_API int vsc_fit_n_combinations(const vsc_fit *fit);
/** Determined combination i (0-based). */
VSC_API int vsc_fit_get_combination(const vsc_fit *fit, int i, vsc_fit_combination *out);
/** Dataset d (0-based, in the order added). */
VSC_API int vsc_fit_get_dataset(const vsc_fit *fit, int d, vsc_fit_dataset_result *out);

/* ------------------------------------------------------------------------
 * Input: INI configuration files and CSV tables.
 *
 * The library reads every input file the project has, from bytes, so that
 * the CLI, the Python binding and a C program understand the same text the
 * same way and report it with the same FILE:LINE messages. Every reader has
 * a bytes-in form (..._parse: text, length, the file name to use in
 * messages) and a file-reading convenience (..._read).
 *
 * INI grammar (vsc_ini_parse):
 *   - UTF-8 text (an optional byte-order mark), LF or CRLF line ends, at
 *     most VSC_INI_MAX_BYTES; a NUL byte or bytes that are not UTF-8 are
 *     refused with their line.
 *   - A comment starts with ';' or '#' at the start of a line (after
 *     blanks) or after a blank, and runs to the end of the line:
 *     "mu = 24.5e3 ; Pa". A ';' or '#' right after other text is part of
 *     it ("tau = 400;s" is the value "400;s").
 *   - Blanks (space, tab, CR, FF, VT) around a line, a name or a value are
 *     ignored; blank lines are skipped; indentation means nothing (a value
 *     never continues on the next line).
 *   - "[NAME]" opens a section (blanks inside the brackets ignored; NAME 1
 *     to 95 characters, no '[' or ']', nothing after the ']'). A section may
 *     be opened again; its keys add up.
 *   - "KEY = VALUE": the first '=' separates; KEY is 1 to 95 characters,
 *     case-sensitive; VALUE is the rest up to a comment (it may be empty; no
 *     quotes, no escapes). A key before the first section, or the same key
 *     twice in a section, is an error.
 *   - Any other line is an error (VSC_EFORMAT), e.g. "key: value".
 * What the sections and keys mean is vsc_config_set()'s, applied by
 * vsc_ini_config() in the order of the lines, so that the first error in
 * the file is the one reported.
 *
 * A fit's configuration may also hold [dataset.NAME] sections (with
 * VSC_INI_DATASETS): one experiment each, "file = DATA.csv" (relative to
 * the INI file's folder) and the keys in which it differs, written
 * "SECTION.KEY = VALUE" (electrode.thickness = 0).
 *
 * Relative paths (voltage.file, a dataset's file) written in an INI file
 * name a file beside it: they are joined to the base folder given to
 * vsc_ini_parse() (vsc_ini_read(): the folder of the file). A path given by
 * an override stays relative to the working directory, as on a command
 * line.
 * ------------------------------------------------------------------------ */

/** Largest INI text read: far above any real configuration, small enough
 *  that a wrong file (a log, a binary) is refused at once. */
#define VSC_INI_MAX_BYTES (1024 * 1024)

/** A parsed INI text: its sections and keys with their lines, the
 *  overrides added to it, and where relative paths start. Opaque; created
 *  by vsc_ini_parse() or vsc_ini_read(), freed with vsc_ini_free(). Read
 *  only after creation (but for vsc_ini_override()): distinct threads may
 *  use one at once for reading. */
typedef struct vsc_ini vsc_ini;

/** Parse len bytes of text (not necessarily NUL-terminated) by the grammar
 *  above. file_name names it in messages (NULL: "(input)"); base_dir is the
 *  folder relative paths in it start from (NULL or "": the working
 *  directory). Syntax only: the keys are checked by vsc_ini_config().
 *  VSC_OK and *out; VSC_EFORMAT (err: "FILE:LINE: reason") or VSC_ENOMEM,
 *  *out NULL. */
VSC_API int vsc_ini_parse(const char *text, size_t len, const char *file_name, const char *base_dir, vsc_ini **out,
                          vsc_error *err);

/** vsc_ini_parse() of the file at path (a pipe works too), named path in
 *  messages, base folder that of path. VSC_EIO when it cannot be read
 *  ("cannot read configuration 'PATH': reason"), VSC_EFORMAT when it is
 *  larger than VSC_INI_MAX_BYTES. */
VSC_API int vsc_ini_read(const char *path, vsc_ini **out, vsc_error *err);

/** Free an INI document; NULL is accepted. */
VSC_API void vsc_ini_free(vsc_ini *ini);

/** Add an override "SECTION.KEY=VALUE" (the first '=' ends the key, its
 *  last dot separates the section; blanks around the parts ignored),
 *  applied by vsc_ini_config() after the file, a later one of the same key
 *  winning. label names it in messages (NULL: "--set ASSIGNMENT", the
 *  CLI's); it is copied. Checks the syntax and the key and value (a scratch
 *  vsc_config_set()) now, for an immediate message "LABEL: reason".
 *  VSC_OK, VSC_EINVAL, VSC_EUNKNOWN_SECTION, VSC_EUNKNOWN_KEY, VSC_ENOMEM. */
VSC_API int vsc_ini_override(vsc_ini *ini, const char *assignment, const char *label, vsc_error *err);

/** Drops part of the file (the CLI's --unset NAME): the section [NAME]
 *  with all its keys when the file has one (blanks around NAME ignored:
 *  "branch.beta", "dataset.grease", "electrode"), else the key KEY of
 *  section SECTION for NAME = SECTION.KEY (the last dot separates them), as
 *  if those lines were not in the file; the overrides are not touched.
 *  What is then missing is reported by vsc_ini_config() or validation as
 *  usual. label names it in messages (NULL: "--unset NAME"). VSC_OK, or
 *  VSC_EINVAL when the file has neither (the message lists its sections). */
VSC_API int vsc_ini_unset(vsc_ini *ini, const char *name, const char *label, vsc_error *err);

/** The same override applied to a configuration at once (no INI file:
 *  the Python binding's run_config(set=...)): vsc_config_set() of the
 *  assignment's key and value; messages "LABEL: reason". */
VSC_API int vsc_config_override(vsc_config *cfg, const char *assignment, const char *label, vsc_error *err);

/** vsc_ini_config() flag: read [dataset.NAME] sections (a fit's
 *  configuration) instead of refusing them. */
#define VSC_INI_DATASETS 1

/** The configuration the INI text describes: vsc_config_init(), then every
 *  section and key in the order of the lines (vsc_config_declare_section(),
 *  vsc_config_set()), then the overrides, then relative paths resolved.
 *  Does not validate (a caller may still change keys): call
 *  vsc_config_validate() and vsc_ini_locate(). flags: 0 or
 *  VSC_INI_DATASETS (then each dataset's name, its "file = " and its
 *  overrides' keys and values are checked too). Errors name the place:
 *  "FILE:LINE: [section] key: reason", "FILE:LINE: [section]: reason", or
 *  "LABEL: reason" for an override. VSC_OK or the status of the first
 *  error. */
VSC_API int vsc_ini_config(const vsc_ini *ini, vsc_config *cfg, int flags, vsc_error *err);

/** Point an error about a key (from vsc_config_validate(), vsc_run(), ...)
 *  at the place that set the key: err->message becomes
 *  "FILE:LINE: [section] key: message" for a key of the file,
 *  "LABEL: message" for one set by an override, "FILE: [section] key:
 *  message" for a default; a missing key points at its section ("...
 *  (add it to the [section] section that starts on line N)", or "(the file
 *  has no [section] section)"); an error without a key gets "FILE: ". An
 *  error that already names a file (err->file not empty: a bad line of a
 *  voltage trace) is left as it is. Returns err->status. */
VSC_API int vsc_ini_locate(const vsc_ini *ini, vsc_error *err);

/** Read the INI file at path into cfg and validate it, every error pointing
 *  at its line (vsc_ini_read, vsc_ini_config with flags 0,
 *  vsc_config_validate, vsc_ini_locate): the one call for a configuration
 *  to run as it is. VSC_OK or the first error's status. */
VSC_API int vsc_config_read_ini(vsc_config *cfg, const char *path, vsc_error *err);

/** The same from bytes (see vsc_ini_parse() for file_name and base_dir). */
VSC_API int vsc_config_parse_ini(vsc_config *cfg, const char *text, size_t len, const char *file_name,
                                 const char *base_dir, vsc_error *err);

/** The name the document's messages use for it. */
VSC_API const char *vsc_ini_file_name(const vsc_ini *ini);
/** The bytes it was parsed from (*len bytes, NUL-terminated); owned by ini.
 *  For a program that rewrites the file (viscodea fit -o). */
VSC_API const char *vsc_ini_text(const vsc_ini *ini, size_t *len);

/** Number of entries: every section header and every "key = value" line,
 *  in the order of the file (overrides are not entries). */
VSC_API size_t vsc_ini_n_entries(const vsc_ini *ini);
/** Entry i (0-based): its section, its key and value (NULL for a section
 *  header) and its 1-based line; any pointer may be NULL. Strings owned by
 *  ini. VSC_OK, or VSC_ERANGE out of range. */
VSC_API int vsc_ini_entry(const vsc_ini *ini, size_t i, const char **section, const char **key, const char **value,
                          int *line);
/** The line of "key = value" in [section] (key NULL: of the section's first
 *  header), 0 when the file has none. */
VSC_API int vsc_ini_line(const vsc_ini *ini, const char *section, const char *key);

/** Number of [dataset.NAME] sections, in the order of their first header. */
VSC_API int vsc_ini_n_datasets(const vsc_ini *ini);
/** NAME of dataset d (0-based); NULL out of range. Owned by ini. */
VSC_API const char *vsc_ini_dataset_name(const vsc_ini *ini, int d);
/** Its data file, joined to the base folder when relative; NULL when the
 *  section has no "file = " (vsc_ini_config() with VSC_INI_DATASETS refuses
 *  that) or out of range. Owned by ini. */
VSC_API const char *vsc_ini_dataset_file(const vsc_ini *ini, int d);
/** Dataset d's configuration: base (the configuration the file and its
 *  overrides describe, vsc_ini_config()) with the dataset's
 *  "SECTION.KEY = VALUE" lines applied in order, validated. Errors name the
 *  line: "FILE:LINE: [dataset.NAME] SECTION.KEY: reason" for a key the
 *  dataset sets, "FILE:LINE: [dataset.NAME]: reason" (its header) for any
 *  other. VSC_OK or the error's status. */
VSC_API int vsc_ini_dataset_config(const vsc_ini *ini, int d, const vsc_config *base, vsc_config *cfg, vsc_error *err);

/** One value for vsc_ini_rewrite(). */
typedef struct vsc_ini_value {
  const char *section; /**< "branch.beta" */
  const char *key;     /**< "tau" */
  const char *value;   /**< the new text of the value */
  const char *comment; /**< written after it as "; comment", or NULL */
} vsc_ini_value;

/** The text of ini (its bytes as read) with new values written in: each
 *  of the n_vals values replaces the line of its key, keeping the
 *  indentation, or, when the key is absent, is added after the last key of
 *  its section, or in a new section at the end; sections whose name starts
 *  with drop_prefix (if not NULL) are left out, header and keys; every
 *  other line is kept byte for byte; preamble (if not NULL) comes first,
 *  each of its lines as a "; " comment. The lines are classified by this
 *  library's INI reader. The writer of `viscodea fit -o` and of the Python
 *  binding's Config.write(). VSC_OK and *out (NUL-terminated; free it with
 *  vsc_free()), VSC_EINVAL or VSC_ENOMEM. */
VSC_API int vsc_ini_rewrite(const vsc_ini *ini, const char *drop_prefix, const vsc_ini_value *vals, size_t n_vals,
                            const char *preamble, char **out, vsc_error *err);

/** Free memory the library allocated for the caller (vsc_ini_rewrite());
 *  NULL is accepted. */
VSC_API void vsc_free(void *p);

/* ---- CSV tables ------------------------------------------------------------
 *
 * One grammar for every table the project reads: a voltage trace
 * (waveform = csv), a fit's measured data, `viscodea run --data`
 * (vsc_table_parse):
 *   - UTF-8 text, an optional byte-order mark, LF or CRLF line ends;
 *   - blank lines and lines whose first non-blank character is '#' are
 *     skipped anywhere (exported data often carry such notes);
 *   - the first other line is the header: comma-separated column names,
 *     each optionally in double quotes (no quotes or commas inside), blanks
 *     around names ignored; names non-empty and distinct;
 *   - every following line has exactly as many comma-separated cells, each
 *     a finite number in C syntax (strtod; "nan", "inf" and empty cells are
 *     refused), blanks around a cell ignored; at least one data row.
 * Anything else is refused (VSC_EFORMAT) with "FILE:LINE: reason".
 *
 * Column names. A header cell is NAME, NAME_UNIT, "NAME (UNIT)" or
 * "NAME [UNIT]". NAME is compared without regard to case, blanks and '-'
 * read as '_' ("Areal Strain" is areal_strain). The quantities the library
 * reads, and the units it understands for each (case aside):
 *   time          none (s), s, ms, min, h   (converted to s)
 *   voltage       none (V), V, kV           (converted to V)
 *   areal_strain  none, -, 1, %             (a fraction; % divided by 100),
 *                 relative to the prestretched state, as the model's
 *   max_strain    none, -, 1, %             (a cycle's maximum areal strain)
 *   cycle         none, -                   (1-based cycle number)
 * "_UNIT" is read as a unit only when UNIT is one of these words, so that
 * time_of_max_s or xi_beta stay names of their own. A column of one of
 * these quantities in another unit ("time (hours)", "voltage [mV]") is
 * refused, naming the units it may have; so are two columns of the same
 * quantity ("time_s" and "time_ms"). Any other column is kept as written
 * and is ignored by the readers that do not need it ("area strain (%)" is
 * not an areal strain: a reader that needs one says so, with a
 * did-you-mean).
 * ------------------------------------------------------------------------ */

/** Largest CSV table read (a 30-cycle history sampled at 1 kHz is ~1 MB). */
#define VSC_TABLE_MAX_BYTES (256L * 1024 * 1024)

/** A parsed CSV table. Opaque; vsc_table_free(). */
typedef struct vsc_table vsc_table;

/** Parse len bytes of text by the grammar above; file_name names it in
 *  messages (NULL: "(input)"). VSC_OK and *out; VSC_EFORMAT (err:
 *  "FILE:LINE: reason" or "FILE: reason") or VSC_ENOMEM, *out NULL. */
VSC_API int vsc_table_parse(const char *text, size_t len, const char *file_name, vsc_table **out, vsc_error *err);
/** vsc_table_parse() of the file at path; VSC_EIO ("cannot read 'PATH':
 *  reason", err->key "") when it cannot be read, VSC_EFORMAT when it is
 *  larger than VSC_TABLE_MAX_BYTES. */
VSC_API int vsc_table_read(const char *path, vsc_table **out, vsc_error *err);
/** Free a table; NULL is accepted. */
VSC_API void vsc_table_free(vsc_table *t);

/** Data rows. */
VSC_API size_t vsc_table_rows(const vsc_table *t);
/** Columns. */
VSC_API size_t vsc_table_cols(const vsc_table *t);
/** The values, rows x cols row-major, owned by t: the columns of the
 *  quantities above in SI (time in s, voltage in V, strains as fractions),
 *  every other column as written. */
VSC_API const double *vsc_table_data(const vsc_table *t);
/** Column col's name as written in the header (quotes and surrounding
 *  blanks removed); NULL out of range. */
VSC_API const char *vsc_table_column_name(const vsc_table *t, size_t col);
/** Column col's unit as written ("" for none); NULL out of range. */
VSC_API const char *vsc_table_column_unit(const vsc_table *t, size_t col);
/** 1-based line of data row r in the file (row (size_t)-1: of the header);
 *  0 out of range. */
VSC_API int vsc_table_line(const vsc_table *t, size_t row);
/** The name the table's messages use for its file. */
VSC_API const char *vsc_table_file_name(const vsc_table *t);

/** The column of quantity ("time", "voltage", "areal_strain", "max_strain",
 *  "cycle"). VSC_OK and *col; VSC_EMISSING when the table has none (err:
 *  "FILE:LINE: no 'time' column ...; found: NAMES", with a did-you-mean),
 *  VSC_EINVAL for another quantity. */
VSC_API int vsc_table_find(const vsc_table *t, const char *quantity, size_t *col, vsc_error *err);

/** The one rule for measured areal strain (a fit's data, `run --data`):
 *  columns time and areal_strain are a time history (VSC_FIT_HISTORY, x
 *  the time in s), cycle and max_strain per-cycle maxima
 *  (VSC_FIT_CYCLE_MAX, x the cycle number); y the strain as a fraction.
 *  *voltage_col is the voltage column of a history (or (size_t)-1 when
 *  none, or for maxima); any output pointer may be NULL. VSC_OK, or
 *  VSC_EFORMAT "FILE:LINE: ..." (the header's line) when the columns are
 *  neither, incomplete, or both. */
VSC_API int vsc_table_strain_columns(const vsc_table *t, vsc_fit_data_kind *kind, size_t *x_col, size_t *y_col,
                                     size_t *voltage_col, vsc_error *err);

/** A history's voltage column must follow the configured waveform to this
 *  fraction of the peak voltage (a measured ramp is not perfectly linear):
 *  vsc_fit_table_points(). */
#define VSC_FIT_VOLTAGE_TOLERANCE 0.02

/** A fit's measured points from table t (the rule of
 *  vsc_table_strain_columns()) into x[0 .. rows), y[0 .. rows) (the
 *  caller's, rows = vsc_table_rows(t)) and *kind, checked against cfg (the
 *  dataset's configuration) as `viscodea fit` checks them, every error
 *  naming the table's "FILE:LINE: ...": times strictly increasing inside
 *  the configured run [0, cycles * period], cycle numbers whole and
 *  increasing in 1 .. voltage.cycles; a history's voltage column within
 *  VSC_FIT_VOLTAGE_TOLERANCE of the peak of the waveform a run at cfg's
 *  values gives at the data times. name names the dataset in the other
 *  messages ("dataset 'NAME': ..."). VSC_OK; VSC_EFORMAT for the columns;
 *  VSC_EINVAL for a point, the voltage, or a simulation that fails. Then
 *  vsc_fit_add_dataset(fit, name, cfg, *kind, x, y, rows, err). */
VSC_API int vsc_fit_table_points(const vsc_table *t, const char *name, const vsc_config *cfg, vsc_fit_data_kind *kind,
                                 double *x, double *y, vsc_error *err);

/* ------------------------------------------------------------------------
 * The seed paper's study (`viscodea paper`, docs/paper.md).
 *
 * The cases of the seed (its Fig. 2 and 3, and the circular actuator on
 * the same parameters), each run as `viscodea run PRESET --json` runs it,
 * and the "what it would take" studies: bisections on the hydrogel's
 * modulus and thickness, and grids on the library's sweep (relaxation
 * time, prestretch, a published multi-branch model, a slow branch). The
 * results are read with the accessors below; the report (report.md) and
 * the CSV of each figure's data are produced here as text, so that every
 * caller (the CLI, the Python binding) writes the same bytes. Drawing the
 * figures is the caller's (the CLI with PLplot, Python with matplotlib):
 * a figure's series are its CSV's data.
 * ------------------------------------------------------------------------ */

/** A study (vsc_paper_run()). Opaque; vsc_paper_free(). */
typedef struct vsc_paper vsc_paper;

/** One case of the study (static data of the library). */
typedef struct vsc_paper_case {
  const char *id;        /**< names it in the tables and the CSVs ("hydrogel-4kV-250") */
  const char *electrode; /**< "hydrogel" or "carbon grease" */
  int seed;              /**< the seed preset it starts from (vsc_seed_case) */
  double peak_V;         /**< voltage.peak, V */
  double ramp_V_per_s;   /**< voltage.ramp, V/s */
  int circular;          /**< 1: geometry.shape = circular (vsc_paper_case_config() has the radii) */
} vsc_paper_case;

/** The kinds of figure of the study. */
typedef enum vsc_paper_figure_kind {
  VSC_PAPER_FIG_STRAIN_VOLTAGE = 0, /**< strain against voltage over the listed cycles of one case */
  VSC_PAPER_FIG_STRAIN_TIME = 1,    /**< strain against time over the whole run of one case */
  VSC_PAPER_FIG_MAXIMA = 2,         /**< per-cycle maximum strain against cycle number, a series per case */
  VSC_PAPER_FIG_SHIFTS = 3          /**< the carbon-grease 30-cycle shift against the ramp rate, a series
                                         per model (vsc_paper_shift_series()) */
} vsc_paper_figure_kind;

#define VSC_PAPER_FIG_MAX_CASES 4 /**< cases of one figure, at most */

/** One figure of the study (static data of the library). */
typedef struct vsc_paper_figure {
  const char *name;                              /**< file stem: NAME.png, NAME.svg, NAME.csv */
  const char *title;                             /**< its first title line ("Fig. 2(a): ...") */
  const char *what;                              /**< one sentence for the report */
  int kind;                                      /**< a vsc_paper_figure_kind */
  const char *case_ids[VSC_PAPER_FIG_MAX_CASES]; /**< its cases, NULL-terminated when fewer */
  int cycles[4];                                 /**< VSC_PAPER_FIG_STRAIN_VOLTAGE: the cycles drawn, 0-terminated */
} vsc_paper_figure;

/** Number of cases of the study. */
VSC_API int vsc_paper_n_cases(void);
/** Case i's description (0-based, in the report's order); NULL out of range. */
VSC_API const vsc_paper_case *vsc_paper_case_info(int i);
/** The index of the case named id; -1 when none. */
VSC_API int vsc_paper_case_find(const char *id);
/** Number of figures of the study. */
VSC_API int vsc_paper_n_figures(void);
/** Figure i's description; NULL out of range. */
VSC_API const vsc_paper_figure *vsc_paper_figure_info(int i);
/** The legend label of case case_id in figure i, as `viscodea paper` draws
 *  it: only what varies between the figure's cases (electrode, shape, peak,
 *  ramp), e.g. "carbon grease, 3.5 kV"; into out (n bytes). VSC_OK, or
 *  VSC_ERANGE (out empty) for a figure or case that does not exist. */
VSC_API int vsc_paper_case_label(int i, const char *case_id, char *out, size_t n);

/** Called as each step of the study starts (a case, then each study),
 *  never concurrently: done steps of total, what names the step.
 *  Non-zero stops the study (VSC_ESTOPPED). */
typedef int (*vsc_paper_callback)(int done, int total, const char *what, void *user);

/** How the study runs. */
typedef struct vsc_paper_options {
  vsc_paper_callback progress; /**< default NULL */
  void *user;                  /**< passed to progress */
} vsc_paper_options;

/** Fill o with the defaults. */
VSC_API void vsc_paper_options_default(vsc_paper_options *o);

/** Run the study (opt may be NULL: the defaults). VSC_OK and *out; a case
 *  that fails is a numerical failure of its status (err: "case ID
 *  failed: ..."), VSC_ESTOPPED when the callback stopped it, VSC_ENOMEM;
 *  *out NULL then. A study run that fails is a result of the study (its
 *  row's status), not a failure. */
VSC_API int vsc_paper_run(const vsc_paper_options *opt, vsc_paper **out, vsc_error *err);
/** Free a study; NULL is accepted. */
VSC_API void vsc_paper_free(vsc_paper *p);

/** Case i's configuration, as run; NULL out of range. */
VSC_API const vsc_config *vsc_paper_case_config(const vsc_paper *p, int i);
/** Case i's result exactly as `viscodea run PRESET --json` (energy
 *  accounted, no history); NULL out of range. */
VSC_API const vsc_result *vsc_paper_case_result(const vsc_paper *p, int i);
/** Case i's result with its history, exactly as `viscodea run PRESET
 *  --json -o FILE` (recording a history moves the results within the
 *  solver's tolerance, so the study runs each case twice); NULL out of
 *  range. */
VSC_API const vsc_result *vsc_paper_case_history(const vsc_paper *p, int i);
/** Every vsc_run() of the study (cases and studies). */
VSC_API int vsc_paper_n_runs(const vsc_paper *p);

/** A parameter of the hydrogel case found by bisection (vsc_paper_bisection_of()). */
typedef struct vsc_paper_bisection {
  char name[32];              /**< "electrode_mu_half", "electrode_mu_35", "electrode_thickness_half",
                                     "electrode_thickness_35" */
  char parameter[32];         /**< its key: "electrode.mu" or "electrode.thickness" */
  double target_max_strain;   /**< the steady max strain sought: half of carbon grease at 4 kV (_half), or
                                     carbon grease at 3.5 kV (_35), 250 V/s */
  double value;               /**< the parameter's value (Pa or m) that gives it; NaN when not found */
  double achieved_max_strain; /**< the steady max strain at value */
  int runs;                   /**< runs of the bisection */
  char note[160];             /**< why it was not found (empty when it was) */
} vsc_paper_bisection;

/** Number of bisections of the study (4). */
VSC_API int vsc_paper_n_bisections(void);
/** Bisection i of p (a record of the schema group VSC_GROUP_PAPER_BISECTION); NULL out of range. */
VSC_API const vsc_paper_bisection *vsc_paper_bisection_of(const vsc_paper *p, int i);

/** One grid of the study, a sweep of the library (static data). Its rows
 *  are the product of its axes, the last axis fastest, as vsc_sweep_run()
 *  orders them. */
typedef struct vsc_paper_grid {
  const char *name;        /**< "relaxation_time", "prestretch", "wang2016", "slow_branch" */
  const char *what;        /**< one sentence */
  int n_axes;              /**< its axes (at most 3) */
  const char *keys[3];     /**< each axis's key */
  int counts[3];           /**< each axis's number of values */
  const double *values[3]; /**< each axis's values */
} vsc_paper_grid;

/** Number of grids of the study. */
VSC_API int vsc_paper_n_grids(void);
/** Grid g's description; NULL out of range. */
VSC_API const vsc_paper_grid *vsc_paper_grid_info(int g);
/** Grid g's rows in p (records of VSC_GROUP_SWEEP, owned by p), *n_rows
 *  (may be NULL) their number; NULL out of range. */
VSC_API const vsc_sweep_row *vsc_paper_grid_rows(const vsc_paper *p, int g, long *n_rows);

/** Number of fig5's series (VSC_PAPER_FIG_SHIFTS). */
VSC_API int vsc_paper_n_shift_series(void);
/** fig5's series k: its id (the CSV's) and legend label (n bytes each),
 *  its 30-cycle shifts (cycle-30 max - first max) and its shifts (steady -
 *  first) at the ramp rates of vsc_paper_ramps() (NaN where none: the
 *  measured series has no steady shift; a failed run). VSC_OK or
 *  VSC_ERANGE. */
VSC_API int vsc_paper_shift_series(const vsc_paper *p, int k, char *id, char *label, size_t n, double s30[3],
                                   double shift[3]);
/** The study's three ramp rates, V/s (250, 500, 1000). */
VSC_API const double *vsc_paper_ramps(void);

/** report.md: VSC_OK and *out (NUL-terminated, free it with vsc_free()),
 *  or VSC_ENOMEM. */
VSC_API int vsc_paper_report(const vsc_paper *p, char **out, vsc_error *err);
/** The CSV of figure i's data (the series it draws; its columns are the
 *  result schema's): VSC_OK and *out (vsc_free()), VSC_ERANGE for no such
 *  figure, VSC_EINVAL when a case's history lacks a cycle, VSC_ENOMEM. */
VSC_API int vsc_paper_figure_csv(const vsc_paper *p, int i, char **out, vsc_error *err);

/** The rows [*first, *last] of res's history in cycle c (1-based) of a
 *  waveform of period period_s, both boundary samples included (a
 *  relative slack of 1e-9 periods absorbs their rounding). 0, or -1 when
 *  the history does not cover the cycle. */
VSC_API int vsc_result_history_cycle_rows(const vsc_result *res, double period_s, int c, size_t *first, size_t *last);

/* ------------------------------------------------------------------------
 * Language bindings: heap configurations and struct layouts.
 *
 * For callers that cannot embed the structs above (Python's ctypes): the
 * structs grow between versions, so a binding allocates the configuration
 * here and reads result fields at the offsets the library reports.
 * ------------------------------------------------------------------------ */

/** A configuration on the heap, initialised with vsc_config_init().
 *  The caller owns it and frees it with vsc_config_free(). NULL when out of
 *  memory. */
VSC_API vsc_config *vsc_config_new(void);

/** Free a configuration from vsc_config_new(); NULL is accepted. */
VSC_API void vsc_config_free(vsc_config *cfg);

/** sizeof(vsc_config) in bytes in the linked library. */
VSC_API size_t vsc_config_sizeof(void);

/** How a field reported by vsc_struct_field() is stored. */
typedef enum vsc_field_kind {
  VSC_FIELD_INT = 0,    /**< int */
  VSC_FIELD_LONG = 1,   /**< long */
  VSC_FIELD_DOUBLE = 2, /**< double */
  VSC_FIELD_CHARS = 3,  /**< NUL-terminated char array of the reported size */
  VSC_FIELD_STRING = 4, /**< const char *: a NUL-terminated string or NULL (vsc_field_desc) */
  VSC_FIELD_SIZE = 5,   /**< size_t */
  VSC_FIELD_POINTER = 6 /**< a pointer (data or function), sizeof(void *) (vsc_struct_field() only) */
} vsc_field_kind;

/** sizeof a public struct given by its C name: every struct of a schema
 *  group (vsc_group_desc.type: "vsc_summary", "vsc_cycle", ...) and
 *  "vsc_config", "vsc_error", "vsc_run_options", "vsc_sweep_options",
 *  "vsc_response_options", "vsc_field_desc", "vsc_group_desc", "vsc_fit_params",
 *  "vsc_fit_progress", "vsc_fit_report", "vsc_ini_value", "vsc_paper_options", "vsc_paper_case",
 *  "vsc_paper_figure", "vsc_paper_grid"; in bytes; 0 for any other name or
 *  NULL. */
VSC_API size_t vsc_struct_size(const char *type);

/** Layout of one field of a public struct: type is its C name (as for
 *  vsc_struct_size()), field the member name ("max_strain"). The fields of
 *  the schema groups' structs are those of the schema (vsc_schema_field(),
 *  by member); the others those a binding needs (and of
 *  vsc_response_point, which is a group, its multipliers: n_multipliers,
 *  and multiplier_re, multiplier_im, arrays of doubles of the reported
 *  size).
 *  Fills *offset (bytes from the start of the struct), *kind (a
 *  vsc_field_kind) and *size (bytes); any of them may be NULL.
 *  Returns VSC_OK, or VSC_EINVAL for an unknown type or field. */
VSC_API int vsc_struct_field(const char *type, const char *field, size_t *offset, int *kind, size_t *size);

#ifdef __cplusplus
}
#endif

/* The result schema: every output field with its name, unit and meaning. */
#include "viscodea/schema.h"

#endif /* VISCODEA_VISCODEA_H */
