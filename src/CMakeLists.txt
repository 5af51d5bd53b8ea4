# bogie_core: the physics and I/O without Simbody (plain C++/Eigen).
add_library(bogie_core
  common/atomic_file.cpp
  common/paths.cpp
  rsgeo/rsgeo_table.cpp
  rsgeo/table_summary.cpp
  profiles/profile.cpp
  profiles/smoothing_spline.cpp
  profiles/s1002.cpp
  profiles/rail_60e1.cpp
  profiles/profile_io.cpp
  contact_geometry/hertz.cpp
  contact_geometry/kalker.cpp
  contact_geometry/wheelset_contact.cpp
  contact_geometry/conicity.cpp
  contact_geometry/contact_plots.cpp
)
target_include_directories(bogie_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
target_link_libraries(bogie_core
  PUBLIC Eigen3::Eigen
  PRIVATE bogie_warnings nlohmann_json::nlohmann_json)

add_executable(bogie
  cli/main.cpp
  cli/cmd_table.cpp
  cli/cmd_simulate.cpp
)
target_link_libraries(bogie PRIVATE bogie_core bogie_warnings CLI11::CLI11)
set_target_properties(bogie PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
