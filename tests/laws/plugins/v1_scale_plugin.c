/* Test fixture: a plugin of ABI version 1, in C, built against the frozen
 * version-1 header (abi_v1/plugin_abi.h), as a plugin compiled before
 * version 2 existed. One law, "v1-scale": u += k e (m = p), one setting k. */
#include <stdlib.h>

#include "abi_v1/plugin_abi.h"

typedef struct {
  double k;
} ScaleLaw;

static void* Create(const hbird_law_config* config, char* error,
                    size_t error_size) {
  ScaleLaw* law = malloc(sizeof *law);
  (void)error;
  (void)error_size;
  if (law == NULL) return NULL;
  law->k = 0.0;
  for (int i = 0; i < config->num_settings; ++i) {
    if (config->keys[i][0] == 'k' && config->keys[i][1] == '\0') {
      law->k = config->values[i][0];
    }
  }
  return law;
}

static int Reset(void* instance, const hbird_lifted_model* model,
                 char* warnings, size_t warnings_size) {
  (void)instance;
  (void)warnings_size;
  warnings[0] = '\0';
  return model->num_inputs == model->num_outputs ? 0 : 1;
}

static int Update(void* instance, const double* input, int input_size,
                  const double* error, int error_size, double* next_input,
                  int next_input_capacity, int* next_input_size) {
  const ScaleLaw* law = instance;
  if (input_size != error_size || input_size > next_input_capacity) return 1;
  for (int i = 0; i < input_size; ++i) {
    next_input[i] = input[i] + law->k * error[i];
  }
  *next_input_size = input_size;
  return 0;
}

static double LastGain(void* instance) { return ((ScaleLaw*)instance)->k; }
static const char* ErrorMessage(void* instance) {
  (void)instance;
  return "v1-scale: needs as many inputs as outputs";
}
static void Destroy(void* instance) { free(instance); }

HBIRD_PLUGIN_EXPORT int hbird_register_laws(
    const hbird_law_registrar* registrar) {
  static const double k_default = 0.5;
  static const hbird_law_setting settings[] = {
      {"k", "learning gain, N m per rad", &k_default, 1, 0.0, 0}};
  /* Built on the stack, as the v1 header allowed: hbird copies it. */
  const hbird_law law = {"v1-scale",
                         "u += k e, a version-1 plugin",
                         settings,
                         1,
                         0,
                         0,
                         Create,
                         Reset,
                         Update,
                         LastGain,
                         ErrorMessage,
                         Destroy};
  return hbird_add_law(registrar, &law);
}
