# Everything that calls SUNDIALS is in this one shared library. It links SUNDIALS' static
# archives and hides their symbols, so Simbody's libSimTKmath (which exports an older copy of
# SUNDIALS' N_V*/dense symbols) and CVODE can share one process.
add_library(dynlift_cvode SHARED pendulum_cvode.cc)
target_include_directories(dynlift_cvode PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(dynlift_cvode PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(dynlift_cvode PRIVATE DYNLIFT_CVODE_BUILDING)
target_link_libraries(dynlift_cvode PRIVATE
  SUNDIALS::cvode_static SUNDIALS::nvecserial_static
  SUNDIALS::sunmatrixdense_static SUNDIALS::sunlinsoldense_static
  SUNDIALS::generic_static)
# Debian's SUNDIALSTargets.cmake lists SUNDIALS::sunmatrixdense_shared as an interface
# dependency of sunlinsoldense_static, so the shared libsundials_sunmatrixdense.so.4 (which
# exports N_V*/SUNContext_*) lands on this link line. Nothing references it; --as-needed
# keeps it out of DT_NEEDED even when -fsanitize (which passes --no-as-needed) is on.
target_link_options(dynlift_cvode PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic -Wl,--as-needed)

# Impact solving on the Simbody models.
add_library(dynlift_solver STATIC impact.cc plastic_impact.cc whole_motion.cc)
target_include_directories(dynlift_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_solver PUBLIC dynlift_simbody_models dynlift_cvode Eigen3::Eigen)
add_subdirectory(forward)
