# Deployment: the Docker image's runtime layout started and used without a Docker engine, and the
# compose, Envoy and Kubernetes manifests (docker/).
add_test(NAME deploy_staged_runtime
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/staging_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME deploy_manifests
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/manifests_test.py ${PROJECT_SOURCE_DIR}/docker)
set_tests_properties(deploy_staged_runtime deploy_manifests PROPERTIES LABELS deploy)
