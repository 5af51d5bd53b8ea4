# One GoogleTest executable per module; ctest discovers every TEST.
function(bogie_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bogie_jobs bogie_warnings GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    BOGIE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    BOGIE_TEST_DIR="${PROJECT_SOURCE_DIR}/tests"
    BOGIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BOGIE_EXE="$<TARGET_FILE:bogie>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

bogie_add_test(test_rsgeo rsgeo/test_rsgeo_table.cpp rsgeo/test_table_summary.cpp)
bogie_add_test(test_scenario scenario/test_scenario.cpp)
bogie_add_test(test_reference reference/test_reference_model.cpp)
bogie_add_test(test_stability stability/test_stability.cpp)
# bogie's SUNDIALS vector, matrix and LU operations against Debian's (internal headers of src/)
bogie_add_test(test_solver_vectors models/test_serial_vector_ops.cpp
  models/test_dense_solver_ops.cpp models/test_explicit_solvers.cpp)
target_include_directories(test_solver_vectors PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_solver_vectors PRIVATE SUNDIALS::nvecserial_static
  SUNDIALS::sunlinsoldense_static SUNDIALS::sunmatrixdense_static)
bogie_add_test(test_sweep stability/test_sweep.cpp stability/test_grid_sweep.cpp)
bogie_add_test(test_periodic_orbit stability/test_periodic_orbit.cpp)
# The bogie's bifurcation diagrams (2-3 minutes): label 'long', so that the sanitizer pass of
# .ci/run (label 'unit', built with BOGIE_BUILD_LONG_TESTS=OFF) leaves them out; the README's test
# command runs them.
if(BOGIE_BUILD_LONG_TESTS)
  add_executable(test_bifurcation stability/test_bifurcation.cpp)
  target_link_libraries(test_bifurcation PRIVATE bogie_jobs bogie_warnings GTest::gtest_main
                                                 GTest::gmock)
  target_include_directories(test_bifurcation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(test_bifurcation PRIVATE
    BOGIE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    BOGIE_TEST_DIR="${PROJECT_SOURCE_DIR}/tests"
    BOGIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BOGIE_EXE="$<TARGET_FILE:bogie>")
  gtest_discover_tests(test_bifurcation DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 900)
  add_dependencies(test_bifurcation bogie)
endif()
add_dependencies(test_sweep bogie)
bogie_add_test(test_io io/test_crash_safety.cpp io/test_gnuplot.cpp io/test_significant_digits.cpp)
bogie_add_test(test_bad_inputs bad_inputs/test_bad_inputs.cpp)
bogie_add_test(test_fuzz_regressions fuzz_regressions/test_fuzz_regressions.cpp)
add_dependencies(test_bad_inputs bogie)
add_dependencies(test_io bogie)
bogie_add_test(test_profiles profiles/test_profiles.cpp)
bogie_add_test(test_contact_geometry contact_geometry/test_hertz_kalker.cpp
  contact_geometry/test_wheelset_contact.cpp contact_geometry/test_conicity.cpp)
bogie_add_test(test_cli cli/test_cli_table.cpp cli/test_cli_contact.cpp)
add_dependencies(test_cli bogie)

# Multibody (Simbody) model tests: link bogie_multibody (the only library that includes Simbody).
function(bogie_add_multibody_test name)
  bogie_add_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bogie_multibody)
endfunction()
bogie_add_multibody_test(test_multibody_model_file multibody/test_model_file.cpp)
bogie_add_multibody_test(test_multibody_suspension multibody/test_suspension.cpp)
bogie_add_multibody_test(test_multibody_contact multibody/test_contact.cpp)
# the output contact quantities against the force element's (internal header of src/)
target_include_directories(test_multibody_contact PRIVATE ${PROJECT_SOURCE_DIR}/src)
# Simbody's headers and ABI flag only: linking SimTK here would put it before the SUNDIALS archives
target_include_directories(test_multibody_contact SYSTEM PRIVATE
  $<TARGET_PROPERTY:SimTKsimbody,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(test_multibody_contact PRIVATE -UNDEBUG)
bogie_add_multibody_test(test_multibody_cli multibody/test_cli_simbody.cpp)
bogie_add_multibody_test(test_compare multibody/test_compare.cpp)
bogie_add_multibody_test(test_full_car multibody/test_full_car.cpp)
bogie_add_multibody_test(test_model_variants multibody/test_model_variants.cpp)
bogie_add_multibody_test(test_track track/test_track.cpp)
add_dependencies(test_track bogie)
add_dependencies(test_multibody_cli bogie)

if(BOGIE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
