// A library that claims a future plugin ABI: the loader must refuse it before calling anything.

#include "m3plan/plugin/abi.h"

namespace {

void* neverCreate(const void*, const char*, char*, size_t) { return nullptr; }
void neverDestroy(void*) {}

const m3plan_plugin_descriptor kDescriptor{M3PLAN_PLUGIN_ABI_VERSION + 98, sizeof(m3plan_plugin_descriptor), 0,
                                           M3PLAN_PLUGIN_KIND_METRIC, "from_the_future", "9.9.9", "test",
                                           &neverCreate, &neverDestroy};

}  // namespace

extern "C" __attribute__((visibility("default"))) const m3plan_plugin_descriptor* m3plan_plugin_entry(void) {
  return &kDescriptor;
}
