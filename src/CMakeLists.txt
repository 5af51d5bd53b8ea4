# The layers of bogie, each a library that links only the ones before it (the link order enforces
# the direction of the data flow, ../shared/design/architecture.md):
#   bogie_common    errors, paths, ranges, names, parameter sets
#   bogie_contact   profiles, contact geometry, RSGEO tables, the wheel/rail contact law
#   bogie_track     the track as laid along s (layout of segments)
#   bogie_models    the model interface, the reference model, integrators (SUNDIALS)
#   bogie_multibody the Simbody model (the only library that includes Simbody)
#   bogie_analysis  simulation, equilibria, eigenvalues, critical speeds, spectra (plain settings in,
#                   results out; no files, no YAML)
#   bogie_io        CSV/JSON writers, plots (gnuplot), scenario files (YAML)
#   bogie_jobs      the model registry and the jobs of the command line (stability jobs writing
#                   their files, sweeps, the model comparison)
#   bogie           the command line
function(bogie_library name)
  add_library(${name} ${ARGN})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
  target_link_libraries(${name} PRIVATE bogie_warnings)
endfunction()

bogie_library(bogie_common
  common/atomic_file.cpp
  common/names.cpp
  common/paths.cpp
  common/range.cpp
  parameters/bogie_parameters.cpp)
target_link_libraries(bogie_common PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)

bogie_library(bogie_contact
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
  contact_geometry/en15302.cpp)
target_link_libraries(bogie_contact PUBLIC bogie_common nlohmann_json::nlohmann_json)

bogie_library(bogie_track
  track/track_layout.cpp
  track/track_irregularity.cpp)
target_link_libraries(bogie_track PUBLIC bogie_common)

bogie_library(bogie_models
  models/bogie_model.cpp
  models/reference/reference_model.cpp
  models/dense_solver_ops.cpp
  models/serial_vector_ops.cpp
  models/stability_step.cpp
  models/sundials_integrator.cpp)
target_link_libraries(bogie_models PUBLIC bogie_contact bogie_track
  PRIVATE SUNDIALS::arkode_static SUNDIALS::cvodes_static SUNDIALS::nvecserial_static
    SUNDIALS::sunlinsoldense_static SUNDIALS::sunmatrixdense_static)
# serial_vector_ops.cpp and dense_solver_ops.cpp promise SUNDIALS' arithmetic bit for bit: no fused multiply-add
# contraction even where a target has FMA.
set_source_files_properties(models/serial_vector_ops.cpp models/dense_solver_ops.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# SUNDIALS is linked statically and its symbols are kept out of every executable's dynamic symbol
# table: Simbody's libSimTKmath bundles an older CPodes/N_Vector with the same N_V* names, and a
# shared SUNDIALS 6 in the same process would capture CPodes' calls (CPodeInit aborts). Static
# archives come before libSimTK* on the link line, so our own calls bind to SUNDIALS 6.
# Only SUNDIALS' archives: hiding everything (ALL) would also hide the static sanitizer runtimes'
# malloc/operator new, which shared libraries must see (clang's ASan then reports bad-free).
# Link order: the SUNDIALS archives must come before Simbody's libraries on every link line, or the
# linker binds our calls (N_VNew_Serial ...) to libSimTKmath's older copies. Executables link the
# multibody library (and Simbody) before the layers that need bogie_models, so Simbody is made a
# link-only dependency of bogie_models too, after SUNDIALS: CMake then puts it after both.
target_link_libraries(bogie_models INTERFACE "$<LINK_ONLY:SimTKsimbody>")
target_link_options(bogie_models INTERFACE
  "LINKER:--exclude-libs,libsundials_arkode.a:libsundials_cvodes.a:libsundials_nvecserial.a:libsundials_sunlinsoldense.a:libsundials_sunmatrixdense.a")

# bogie_multibody: the Simbody model (the only library that includes Simbody; see
# ../shared notes: -UNDEBUG via bogie_simbody).
bogie_library(bogie_multibody
  models/multibody/model_file.cpp
  models/multibody/multibody_model.cpp
  models/multibody/simbody_integrator.cpp)
target_link_libraries(bogie_multibody PUBLIC bogie_models PRIVATE bogie_simbody urdfdom::urdfdom_model)

bogie_library(bogie_analysis
  analysis/simulation.cpp
  analysis/signal.cpp
  analysis/equilibrium.cpp
  analysis/eigen_analysis.cpp
  analysis/nonlinear_critical.cpp
  analysis/spectrum.cpp
  analysis/safety.cpp
  analysis/periodic_orbit.cpp
  analysis/bifurcation.cpp)
find_package(Threads REQUIRED)
target_link_libraries(bogie_analysis PUBLIC bogie_models PRIVATE PkgConfig::FFTW3 Threads::Threads)

bogie_library(bogie_io
  io/csv_writer.cpp
  io/significant_digits.cpp
  io/csv_reader.cpp
  io/animation.cpp
  io/gnuplot.cpp
  io/result_writer.cpp
  io/result_plots.cpp
  io/contact_plots.cpp
  scenario/scenario.cpp)
target_link_libraries(bogie_io PUBLIC bogie_analysis PRIVATE yaml-cpp)

bogie_library(bogie_jobs
  jobs/model_registry.cpp
  jobs/stability_jobs.cpp
  jobs/sweep.cpp
  jobs/compare.cpp
  jobs/bifurcation_job.cpp
  jobs/grid_sweep.cpp
  jobs/safety_report.cpp)
target_link_libraries(bogie_jobs PUBLIC bogie_io bogie_multibody Threads::Threads)

add_executable(bogie
  cli/main.cpp
  cli/cmd_table.cpp
  cli/cmd_simulate.cpp
  cli/cmd_stability.cpp
  cli/cmd_sweep_plot.cpp
  cli/cmd_compare.cpp
  cli/cmd_safety.cpp
)
target_link_libraries(bogie PRIVATE bogie_jobs bogie_warnings CLI11::CLI11)
set_target_properties(bogie PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
