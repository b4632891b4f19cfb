/* Test fixture: a version-2 plugin written in C with the defaults of
 * plugin_abi.h, no adapter. "c-scale" (alias C-SCALE): u += k e, or 2 k e
 * with mode: doubled (a choice setting); declares the fixed linear form.
 * "c-bare": every optional field left at its default (no settings, no
 * aliases, no form callback, no last_gain). */
#include <stdlib.h>
#include <string.h>

#include "hbird/laws/plugin_abi.h"

typedef struct {
  double k;
} ScaleLaw;

static double Setting(const hbird_law_config* config, const char* key) {
  for (int i = 0; i < config->num_settings; ++i) {
    if (strcmp(config->keys[i], key) == 0) return config->values[i][0];
  }
  return 0.0;
}

static void* Create(const hbird_law_config* config, char* error,
                    size_t error_size) {
  ScaleLaw* law = malloc(sizeof *law);
  (void)error;
  (void)error_size;
  if (law == NULL) return NULL;
  /* mode is the index of the chosen word: 0 plain, 1 doubled. */
  law->k = Setting(config, "k") * (Setting(config, "mode") == 1.0 ? 2.0 : 1.0);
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
  return "c-scale: needs as many inputs as outputs";
}
static void Destroy(void* instance) { free(instance); }
static int FixedLinear(void* instance) {
  (void)instance;
  return HBIRD_LAW_FORM_FIXED_LINEAR;
}

HBIRD_PLUGIN_EXPORT int hbird_register_laws(
    const hbird_law_registrar* registrar) {
  static const double k_default = 0.5;
  static const double mode_default = 0.0;
  static const char* const modes[] = {"plain", "doubled"};
  static const char* const aliases[] = {"C-SCALE"};
  hbird_law_setting settings[2];
  hbird_default_setting(&settings[0]);
  settings[0].key = "k";
  settings[0].description = "learning gain, N m per rad";
  settings[0].default_values = &k_default;
  settings[0].num_default_values = 1;
  settings[0].min_exclusive = 0.0;
  hbird_default_setting(&settings[1]);
  settings[1].key = "mode";
  settings[1].description = "plain: u += k e; doubled: u += 2 k e";
  settings[1].default_values = &mode_default;
  settings[1].num_default_values = 1;
  settings[1].choices = modes;
  settings[1].num_choices = 2;

  hbird_law law;
  hbird_default_law(&law);
  law.name = "c-scale";
  law.summary = "u += k e from C, a choice and an alias";
  law.settings = settings;
  law.num_settings = 2;
  law.aliases = aliases;
  law.num_aliases = 1;
  law.create = Create;
  law.reset = Reset;
  law.update = Update;
  law.last_gain = LastGain;
  law.error_message = ErrorMessage;
  law.destroy = Destroy;
  law.form = FixedLinear;
  if (hbird_add_law(registrar, &law) != 0) return 1;

  hbird_law bare;
  hbird_default_law(&bare);
  bare.name = "c-bare";
  bare.create = Create;
  bare.reset = Reset;
  bare.update = Update;
  bare.error_message = ErrorMessage;
  bare.destroy = Destroy;
  return hbird_add_law(registrar, &bare);
}
