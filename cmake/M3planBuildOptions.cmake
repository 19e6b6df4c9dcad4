# m3plan_build_options: an INTERFACE target carrying the language level, warnings and (optionally)
# sanitizers for m3plan's own targets only. Nothing here touches global flags, so third-party
# headers and out-of-tree plugins are unaffected.
add_library(m3plan_build_options INTERFACE)
add_library(m3plan::build_options ALIAS m3plan_build_options)
target_compile_features(m3plan_build_options INTERFACE cxx_std_20)
target_compile_options(m3plan_build_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  $<$<BOOL:${M3PLAN_WARNINGS_AS_ERRORS}>:-Werror>)
if(M3PLAN_SANITIZE)
  target_compile_options(m3plan_build_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(m3plan_build_options INTERFACE -fsanitize=address,undefined)
endif()
if(M3PLAN_TSAN)
  target_compile_options(m3plan_build_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(m3plan_build_options INTERFACE -fsanitize=thread)
endif()
if(M3PLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "M3PLAN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for libFuzzer on every m3plan target; the fuzz executables add
  # -fsanitize=fuzzer (libFuzzer's main) themselves.
  target_compile_options(m3plan_build_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(m3plan_build_options INTERFACE -fsanitize=address,undefined)
endif()
