/* Test fixture: a version-2 table not started from hbird_default_law (its
 * struct_size is left at a stale 8). */
#include <string.h>

#include "hbird/laws/plugin_abi.h"

HBIRD_PLUGIN_EXPORT int hbird_register_laws(
    const hbird_law_registrar* registrar) {
  hbird_law law;
  memset(&law, 0, sizeof law);
  law.struct_size = 8;
  law.name = "bad-table";
  return hbird_add_law(registrar, &law);
}
