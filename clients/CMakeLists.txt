# Command-line programs: `m3plan` (offline tools and the server's client, in cli/) and m3plan-mkenv;
# the server's Python client (python/).
add_subdirectory(mkenv)
if(M3PLAN_BUILD_SERVER)
  add_subdirectory(cli)
  add_subdirectory(python)
endif()
