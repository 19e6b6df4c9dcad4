# Command-line programs. mkenv and scene work in process on core; the gRPC client comes with the
# server.
add_subdirectory(mkenv)
add_subdirectory(scene)
