# The Python module `bogie` (pybind11, Debian's pybind11-dev): build/python/bogie/ holds the
# package (__init__.py, _errors.py, _build_info.py) and the extension _bogie; use it with
#   PYTHONPATH=build/python python3 -c "import bogie"
pybind11_add_module(_bogie MODULE NO_EXTRAS bogie_module.cpp)
target_link_libraries(_bogie PRIVATE bogie_jobs bogie_warnings)
set_target_properties(_bogie PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/bogie)

# Where the build's Python finds NumPy (Debian: /usr/lib/python3/dist-packages): an interpreter of
# the same version that lacks NumPy (pyenv's python3 earlier on PATH) is pointed there on import.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c "import numpy, os; print(os.path.dirname(os.path.dirname(numpy.__file__)))"
  OUTPUT_VARIABLE BOGIE_NUMPY_SITE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
configure_file(bogie/_build_info.py.in ${CMAKE_BINARY_DIR}/python/bogie/_build_info.py @ONLY)
foreach(f __init__.py _errors.py)
  configure_file(bogie/${f} ${CMAKE_BINARY_DIR}/python/bogie/${f} COPYONLY)
endforeach()

if(BOGIE_BUILD_TESTS)
  # pytest (Debian's python3-pytest) through ctest: label 'python' (not 'unit': the sanitizer
  # build has no module).
  add_test(NAME python_bogie
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_bogie PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BOGIE_EXE=$<TARGET_FILE:bogie>;BOGIE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The example scripts (examples/python/) run as tests too (label 'example'), from the source tree.
if(BOGIE_BUILD_TESTS)
  foreach(script parameter_study fig5_21)
    add_test(NAME example_python_${script}
             COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${script}.py
                     ${CMAKE_BINARY_DIR}/example-output/python_${script}.png
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(example_python_${script} PROPERTIES LABELS example TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  endforeach()
endif()
