// A shared library that is not an m3plan plugin (no entry point): refused, the others still load.

extern "C" __attribute__((visibility("default"))) int m3plan_not_a_plugin(void) { return 42; }
