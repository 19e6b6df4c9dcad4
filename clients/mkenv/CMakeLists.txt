add_executable(m3plan-mkenv m3plan_mkenv.cpp)
target_link_libraries(m3plan-mkenv PRIVATE m3plan::core m3plan::build_options)
install(TARGETS m3plan-mkenv RUNTIME DESTINATION bin)
