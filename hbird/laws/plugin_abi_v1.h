// The law table of plugin ABI version 1, frozen, so that the loader can read
// what a version-1 plugin hands it (tests/laws/plugins/abi_v1/plugin_abi.h
// is that header as released; a fixture built against it is loaded by
// tests/laws/plugin_test.cc). Version 1's hbird_law_config,
// hbird_lifted_model and hbird_law_registrar are version 2's unchanged, and
// its callbacks have the same signatures. Not installed: only
// plugin_loader.cc reads it.
#ifndef HBIRD_LAWS_PLUGIN_ABI_V1_H_
#define HBIRD_LAWS_PLUGIN_ABI_V1_H_

#include <stddef.h>

#include "hbird/laws/plugin_abi.h"

namespace hbird::plugin_abi_v1 {

struct Setting {
  const char* key;
  const char* description;
  const double* default_values;
  int num_default_values;
  double min_exclusive;
  int per_channel;
};

struct Law {
  const char* name;
  const char* summary;
  const Setting* settings;
  int num_settings;
  int wants_dense_model;
  int gain_varies_per_trial;  // ignored: version 1 had no declared form
  void* (*create)(const hbird_law_config* config, char* error,
                  size_t error_size);
  int (*reset)(void* instance, const hbird_lifted_model* model, char* warnings,
               size_t warnings_size);
  int (*update)(void* instance, const double* input, int input_size,
                const double* error, int error_size, double* next_input,
                int next_input_capacity, int* next_input_size);
  double (*last_gain)(void* instance);
  const char* (*error_message)(void* instance);
  void (*destroy)(void* instance);
};

}  // namespace hbird::plugin_abi_v1

#endif  // HBIRD_LAWS_PLUGIN_ABI_V1_H_
