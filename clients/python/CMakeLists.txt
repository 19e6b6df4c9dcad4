# The Python client (m3plan_client, examples/, tests/): its gRPC stubs are generated here at build
# time from the wire contract; the package itself runs from the source tree. It runs on Debian's
# interpreter with Debian's python3-grpcio, python3-protobuf and python3-yaml (scripts/install-deps.sh).
set(M3PLAN_PYTHON /usr/bin/python3 CACHE FILEPATH "Python of the Python client (Debian's, with python3-grpcio)")
execute_process(COMMAND ${M3PLAN_PYTHON} -c "import grpc, google.protobuf, yaml"
  RESULT_VARIABLE python_modules_missing OUTPUT_QUIET ERROR_VARIABLE python_import_error)
if(python_modules_missing)
  message(FATAL_ERROR "${M3PLAN_PYTHON} cannot import grpc, google.protobuf and yaml (scripts/install-deps.sh "
                      "installs them):\n${python_import_error}")
endif()
if(NOT M3PLAN_PROTO_FILES)
  message(FATAL_ERROR "M3PLAN_PROTO_FILES is empty: proto/ must be added before clients/")
endif()

# protoc and gRPC's Python plugin rather than `python3 -m grpc_tools.protoc`: Debian's grpc_tools
# (1.14) bundles a protoc that refuses proto3 `optional`, which the contract uses.
set(proto_root ${PROJECT_SOURCE_DIR}/proto)
set(python_out ${CMAKE_CURRENT_BINARY_DIR}/generated)
# grpc/health/v1/health.proto generated in place would make a `grpc` package in python_out that
# shadows grpcio itself, and Debian ships no grpc_health package to use instead. So it is compiled
# from a copy at m3plan_health/v1/health.proto: the Python module moves to m3plan_health.v1, while
# the proto package (grpc.health.v1), hence the service and message names on the wire, stay.
set(health_proto grpc/health/v1/health.proto)
set(health_root ${CMAKE_CURRENT_BINARY_DIR}/health_proto)
set(health_copy m3plan_health/v1/health.proto)

set(contract_protos "")
set(outputs "")
foreach(proto IN LISTS M3PLAN_PROTO_FILES)
  file(RELATIVE_PATH relative ${proto_root} ${proto})
  if(relative STREQUAL health_proto)
    set(health_source ${proto})
    set(relative ${health_copy})
  else()
    list(APPEND contract_protos ${proto})
  endif()
  string(REGEX REPLACE "\\.proto$" "" module ${relative})
  foreach(suffix IN ITEMS _pb2.py _pb2.pyi _pb2_grpc.py)
    list(APPEND outputs ${python_out}/${module}${suffix})
  endforeach()
endforeach()
if(NOT health_source)
  message(FATAL_ERROR "M3PLAN_PROTO_FILES has no ${health_proto}")
endif()

set(protoc_python_args
  --python_out=${python_out} --pyi_out=${python_out} --grpc_python_out=${python_out}
  --plugin=protoc-gen-grpc_python=$<TARGET_FILE:gRPC::grpc_python_plugin>)
add_custom_command(
  OUTPUT ${outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${python_out} ${health_root}/m3plan_health/v1
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${health_source} ${health_root}/${health_copy}
  COMMAND protobuf::protoc -I${proto_root} ${protoc_python_args} ${contract_protos}
  COMMAND protobuf::protoc -I${health_root} ${protoc_python_args} ${health_root}/${health_copy}
  DEPENDS ${M3PLAN_PROTO_FILES} $<TARGET_FILE:gRPC::grpc_python_plugin>
  COMMENT "Generating the Python gRPC stubs in ${python_out}"
  VERBATIM)
add_custom_target(m3plan_python_stubs ALL DEPENDS ${outputs})

if(M3PLAN_BUILD_TESTS)
  # Runs against a real m3plan-server that the tests start on a free port.
  add_test(NAME python_client
    COMMAND ${M3PLAN_PYTHON} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/tests -v)
  set(test_environment
    PYTHONPATH=${python_out}:${CMAKE_CURRENT_SOURCE_DIR}
    PYTHONPYCACHEPREFIX=${CMAKE_CURRENT_BINARY_DIR}/pycache  # bytecode in the build tree, not the sources
    M3PLAN_SERVER_BIN=$<TARGET_FILE:m3plan-server>
    M3PLAN_CONFIGS=${PROJECT_SOURCE_DIR}/configs)
  set_tests_properties(python_client PROPERTIES
    ENVIRONMENT "${test_environment}"
    LABELS python
    TIMEOUT 900)
endif()
