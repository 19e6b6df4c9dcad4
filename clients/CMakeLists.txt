# Command-line programs: `m3plan` (offline tools and the server's client, in cli/) and m3plan-mkenv.
add_subdirectory(mkenv)
if(M3PLAN_BUILD_SERVER)
  add_subdirectory(cli)
endif()
