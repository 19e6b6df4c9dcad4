# Command-line programs: `m3plan` (offline tools and the server's client, in cli/) and m3plan-mkenv;
# the server's Python client (python/).
if(M3PLAN_BUILD_TESTS)
  enable_testing()  # the top level enables it only after adding this directory: python/ has a test
endif()
add_subdirectory(mkenv)
if(M3PLAN_BUILD_SERVER)
  add_subdirectory(cli)
  add_subdirectory(python)
endif()
