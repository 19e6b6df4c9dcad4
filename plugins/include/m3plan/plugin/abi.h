/* m3plan plugin ABI: the one entry point a plugin library exports and the descriptor it returns.
 *
 * Plain C so that the loader can read a descriptor before trusting anything else in the library:
 * it checks abi_version, struct_size and cxx_abi first, and only then calls create(). The
 * instance create() returns is a C++ object implementing m3plan::redundancy::RedundancyMetric
 * (kind METRIC) or m3plan::planning::AsrSampler (kind SAMPLER), so host and plugin must agree on
 * the C++ ABI and on m3plan's interface headers: both are what abi_version and cxx_abi pin.
 * Plugin authors do not fill this struct by hand: m3plan/plugin/plugin.hpp does it.
 */
#ifndef M3PLAN_PLUGIN_ABI_H
#define M3PLAN_PLUGIN_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever the descriptor or an interface a plugin implements (RedundancyMetric,
 * AsrSampler and the types they take) changes incompatibly. */
#define M3PLAN_PLUGIN_ABI_VERSION 5u

/* The symbol every plugin library exports. */
#define M3PLAN_PLUGIN_ENTRY_POINT "m3plan_plugin_entry"

typedef enum m3plan_plugin_kind {
  M3PLAN_PLUGIN_KIND_SAMPLER = 1, /* fCC: an m3plan::planning::AsrSampler */
  M3PLAN_PLUGIN_KIND_METRIC = 2   /* fRC: an m3plan::redundancy::RedundancyMetric */
} m3plan_plugin_kind;

typedef struct m3plan_plugin_descriptor {
  uint32_t abi_version; /* M3PLAN_PLUGIN_ABI_VERSION the plugin was built with */
  uint32_t struct_size; /* sizeof(m3plan_plugin_descriptor) the plugin was built with */
  uint32_t cxx_abi;     /* __GXX_ABI_VERSION of the plugin's compiler (0 if unknown) */
  uint32_t kind;        /* an m3plan_plugin_kind */
  const char* name;     /* unique per kind: [a-z0-9_]+ */
  const char* version;  /* the plugin's own version, free text */
  const char* build_id; /* what built it (compiler, m3plan version), free text */
  /* Creates an instance. context: for METRIC a const m3plan::redundancy::MetricContext*, for
   * SAMPLER null. config: NUL-terminated YAML or JSON text (may be empty). On failure returns
   * null and writes a NUL-terminated message of at most error_capacity bytes into error. Never
   * throws. */
  void* (*create)(const void* context, const char* config, char* error, size_t error_capacity);
  /* Destroys an instance create() returned. Never throws. */
  void (*destroy)(void* instance);
} m3plan_plugin_descriptor;

/* The entry point's type: returns a descriptor that lives as long as the library. */
typedef const m3plan_plugin_descriptor* (*m3plan_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* M3PLAN_PLUGIN_ABI_H */
