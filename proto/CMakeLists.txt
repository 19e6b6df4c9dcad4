# The wire contract: C++ messages and gRPC stubs generated from proto/m3plan/v1 at build time.
add_library(m3plan_proto STATIC)
add_library(m3plan::proto ALIAS m3plan_proto)
set(M3PLAN_PROTO_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/m3plan/v1/types.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/m3plan/v1/planner.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/m3plan/v1/call_log.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/grpc/health/v1/health.proto)
set(M3PLAN_PROTO_FILES ${M3PLAN_PROTO_FILES} PARENT_SCOPE)
target_sources(m3plan_proto PRIVATE ${M3PLAN_PROTO_FILES})
set_target_properties(m3plan_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
protobuf_generate(TARGET m3plan_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET m3plan_proto LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
# Generated code is not ours: no warnings flags, headers as system headers.
target_include_directories(m3plan_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_compile_features(m3plan_proto PUBLIC cxx_std_20)
target_link_libraries(m3plan_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
install(FILES ${M3PLAN_PROTO_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/m3plan/proto/m3plan/v1)
