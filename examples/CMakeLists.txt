# Example programs, one per track scenario, written against the library API. Each opens with a
# comment on what it shows, prints a short summary, writes CSV and PNG, and takes its end time from
# the command line, so that ctest runs it briefly (label "example").
function(bogie_add_example name short_end)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE bogie_multibody bogie_core bogie_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  add_test(NAME example_${name}
           COMMAND ${name} ${short_end} ${CMAKE_BINARY_DIR}/example-output/${name})
  set_tests_properties(example_${name} PROPERTIES LABELS example TIMEOUT 600)
endfunction()

bogie_add_example(straight_track 1.0)
bogie_add_example(curve_alignment 1.0)
bogie_add_example(superelevation 0.5)
bogie_add_example(ramped_run 1.0)
bogie_add_example(hysteresis 1.0)
bogie_add_example(supercritical 1.0)
bogie_add_example(topology_variant 0.5)
