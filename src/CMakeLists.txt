# bogie_core: the physics and I/O without Simbody (plain C++/Eigen).
add_library(bogie_core
  common/atomic_file.cpp
  common/paths.cpp
  rsgeo/rsgeo_table.cpp
  rsgeo/table_summary.cpp
  parameters/bogie_parameters.cpp
  scenario/scenario.cpp
  wheel_rail/contact_law.cpp
  models/bogie_model.cpp
  models/reference/reference_model.cpp
  analysis/sundials_integrator.cpp
  analysis/simulation.cpp
  analysis/signal.cpp
  analysis/model_factory.cpp
  io/csv_writer.cpp
  io/result_writer.cpp
)
target_include_directories(bogie_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
target_link_libraries(bogie_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE bogie_warnings yaml-cpp
    SUNDIALS::arkode_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)

# bogie_multibody: the Simbody model (the only library that includes Simbody; see
# ../shared notes: -UNDEBUG via bogie_simbody).
add_library(bogie_multibody
  models/multibody/model_file.cpp
  models/multibody/multibody_model.cpp
  models/multibody/simbody_integrator.cpp
)
target_link_libraries(bogie_multibody
  PUBLIC bogie_core
  PRIVATE bogie_simbody urdfdom::urdfdom_model bogie_warnings)

add_executable(bogie
  cli/main.cpp
  cli/cmd_table.cpp
  cli/cmd_simulate.cpp
)
target_link_libraries(bogie PRIVATE bogie_multibody bogie_core bogie_warnings CLI11::CLI11)
set_target_properties(bogie PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
