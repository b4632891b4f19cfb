/* The stable C boundary between hbird and a learning-law plugin (a shared
 * library loaded at run time). Pure C: only plain numbers, arrays with their
 * sizes, strings and function pointers cross it; never C++ types or
 * exceptions. Modelled on MuJoCo's mjpPlugin: a table of callbacks per law,
 * started from defaults (mjp_defaultPlugin there, hbird_default_law here).
 *
 * A plugin exports one function,
 *
 *   int hbird_register_laws(const hbird_law_registrar* registrar);
 *
 * which calls hbird_add_law(registrar, &law) once per law and returns 0 (any
 * other value: the plugin failed, see registrar->fail). Authors in C++ use
 * plugin_adapter.h instead of writing the table by hand; authors in C fill
 * each table after hbird_default_law / hbird_default_setting.
 *
 * Versioning (docs/plugins.md): HBIRD_PLUGIN_ABI_VERSION is the version of
 * this header. It changes when a struct or callback changes; a new field is
 * only ever appended, so that
 *   - structs the plugin fills (hbird_law, hbird_law_setting) start with
 *     struct_size, the size the plugin was compiled with: hbird starts from
 *     its own defaults and reads only those bytes, so a plugin built against
 *     an older version 2+ header still loads, its missing fields at their
 *     defaults;
 *   - structs hbird fills (hbird_law_registrar, hbird_law_config,
 *     hbird_lifted_model) only grow at their end: a field added in version N
 *     exists when registrar->abi_version >= N.
 * hbird loads plugins of its own version and of every older version it
 * lists in docs/plugins.md (version 1 too); a plugin of a newer version is
 * refused with a one-line message naming both versions.
 *
 * Threads: hbird may create and run several instances of one law at once on
 * different threads (a sweep); calls on one instance are never concurrent.
 */
#ifndef HBIRD_LAWS_PLUGIN_ABI_H_
#define HBIRD_LAWS_PLUGIN_ABI_H_

#include <stddef.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HBIRD_PLUGIN_ABI_VERSION 2
#define HBIRD_PLUGIN_REGISTER_SYMBOL "hbird_register_laws"
#define HBIRD_PLUGIN_EXPORT __attribute__((visibility("default")))

/* Largest dense G (bytes, 8 per element) hbird hands a law that asks for it;
 * above it `dense_column_major` is NULL and only the operators are given. */
#define HBIRD_PLUGIN_MAX_DENSE_MODEL_BYTES ((size_t)128 * 1024 * 1024)

/* What a law's update is, for the predictions hbird makes before trial 1
 * (`validate`, `run`, a sweep's predicted columns). */
#define HBIRD_LAW_FORM_OTHER 0 /* the default: never predicted as u + L e */
/* u_{k+1} = u_k + L e_k with one matrix L for every trial (hbird then finds
 * L e as update(u = 0, e)). Say so only if it is exactly true. */
#define HBIRD_LAW_FORM_FIXED_LINEAR 1

/* One setting a law accepts, shown by `hbird laws` and checked by hbird
 * before `create` sees it. Start from hbird_default_setting. */
typedef struct hbird_law_setting {
  size_t struct_size; /* sizeof(hbird_law_setting), set by the default */
  const char* key;
  const char* description; /* with units */
  /* num_default_values == 1: a scalar default (broadcast per channel);
   * 0: derived from the model in reset, absent unless the scenario sets it. */
  const double* default_values;
  int num_default_values;
  double min_exclusive; /* every value must be > this (default -1e300: any) */
  int per_channel;      /* nonzero: one value, or one per channel */
  /* Since version 2. A choice: the words a scenario writes (e.g. "dense",
   * "riccati"); create receives the chosen word's index (0, 1, ...) as the
   * number, and a default value is an index. NULL / 0: a number. */
  const char* const* choices;
  int num_choices;
} hbird_law_setting;

/* The validated settings handed to `create`: every key the scenario gave
 * plus every default, sorted by key. */
typedef struct hbird_law_config {
  int num_settings;
  const char* const* keys;
  const double* const* values; /* values[i] has sizes[i] numbers */
  const int* sizes;
  int num_channels;
} hbird_law_config;

/* The controller's lifted model G (lifted_model.h): N samples of m inputs
 * to N samples of p outputs, vectors stacked sample by sample (element
 * n*m + i is input i at sample n). Valid from `reset` until `destroy`. */
typedef struct hbird_lifted_model {
  int num_samples;             /* N */
  int num_inputs;              /* m */
  int num_outputs;             /* p */
  const int* relative_degrees; /* p of them */
  void* context;               /* pass to apply / adjoint */
  /* y = G u: u has N m numbers, y receives N p. */
  void (*apply)(void* context, const double* u, double* y);
  /* v = G^T e: e has N p numbers, v receives N m. */
  void (*adjoint)(void* context, const double* e, double* v);
  /* The (N p) x (N m) matrix, column-major, if the law set
   * wants_dense_model and it fits HBIRD_PLUGIN_MAX_DENSE_MODEL_BYTES;
   * otherwise NULL. */
  const double* dense_column_major;
} hbird_lifted_model;

/* One law: its description and callbacks. Start from hbird_default_law.
 * hbird copies the strings and settings while hbird_add_law runs; the
 * callbacks must stay valid while the library is loaded. Status results: 0
 * ok, anything else failed (then `error_message` says why). */
typedef struct hbird_law {
  size_t struct_size;                /* sizeof(hbird_law), set by the default */
  const char* name;                  /* as written in scenarios; unique */
  const char* summary;               /* one line */
  const hbird_law_setting* settings; /* all of one struct_size */
  int num_settings;
  int wants_dense_model; /* nonzero: reset gets dense G if it fits */
  /* Since version 2: other names a scenario may use (the resolved scenario
   * writes `name`); NULL / 0: none. */
  const char* const* aliases;
  int num_aliases;

  /* A new instance, or NULL with a one-line reason in error (size
   * error_size, NUL-terminated), e.g. a setting it rejects. */
  void* (*create)(const hbird_law_config* config, char* error,
                  size_t error_size);
  /* Before trial 1, with the model. Warnings for the user (one per line,
   * may be empty) go to `warnings` (size warnings_size, NUL-terminated). */
  int (*reset)(void* instance, const hbird_lifted_model* model, char* warnings,
               size_t warnings_size);
  /* u_{k+1} from u_k (input_size = N m) and e_k (error_size = N p): writes
   * at most next_input_capacity numbers to next_input and the count it
   * produced to *next_input_size. */
  int (*update)(void* instance, const double* input, int input_size,
                const double* error, int error_size, double* next_input,
                int next_input_capacity, int* next_input_size);
  /* The gain used by the last update (NaN where it has no meaning); NULL:
   * always NaN. */
  double (*last_gain)(void* instance);
  /* Why the last reset / update failed; valid until the next call. */
  const char* (*error_message)(void* instance);
  void (*destroy)(void* instance);
  /* Since version 2: the instance's HBIRD_LAW_FORM_* (its settings may
   * decide it). NULL: HBIRD_LAW_FORM_OTHER. */
  int (*form)(void* instance);
} hbird_law;

/* What hbird hands the plugin's registration function. Its first four
 * fields are those of version 1 and never move. */
typedef struct hbird_law_registrar {
  int abi_version; /* hbird's HBIRD_PLUGIN_ABI_VERSION */
  void* context;
  /* Adds a law; `plugin_abi_version` is the version the plugin was built
   * with (hbird reads `law` as that version's table, or refuses a newer
   * one before reading it). */
  int (*add_law)(void* context, int plugin_abi_version, const hbird_law* law);
  /* Reports why registration failed (one line). */
  void (*fail)(void* context, const char* message);
} hbird_law_registrar;

typedef int (*hbird_register_laws_function)(
    const hbird_law_registrar* registrar);

/* Every field zero or NULL except struct_size and min_exclusive (-1e300). */
static inline void hbird_default_setting(hbird_law_setting* setting) {
  memset(setting, 0, sizeof *setting);
  setting->struct_size = sizeof *setting;
  setting->min_exclusive = -1e300;
}

/* Every field zero or NULL except struct_size: no settings, no aliases, form
 * HBIRD_LAW_FORM_OTHER. */
static inline void hbird_default_law(hbird_law* law) {
  memset(law, 0, sizeof *law);
  law->struct_size = sizeof *law;
}

/* Call this, not registrar->add_law: it passes the version compiled in. */
static inline int hbird_add_law(const hbird_law_registrar* registrar,
                                const hbird_law* law) {
  return registrar->add_law(registrar->context, HBIRD_PLUGIN_ABI_VERSION, law);
}

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* HBIRD_LAWS_PLUGIN_ABI_H_ */
