# Simulation: the Simbody models, the impact, the isolated CVODE pendulum, the whole lift.
# The fuzz tree (DYNLIFT_FUZZ) needs only what `verify` reaches.
add_subdirectory(models)
add_subdirectory(cvode)
add_subdirectory(impact)
if(NOT DYNLIFT_FUZZ)
  add_subdirectory(motion)
  add_subdirectory(forward)
endif()
