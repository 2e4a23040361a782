# The checks: the closed-form design measured by Simbody and CVODE, equation by equation.
# The fuzz tree (DYNLIFT_FUZZ) builds this room alone.
add_library(dynlift_verify STATIC verification.cc)
target_include_directories(dynlift_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_verify PUBLIC dynlift_model dynlift_impact dynlift_cvode)
if(DYNLIFT_FUZZ)
  return()
endif()
add_subdirectory(io)
add_subdirectory(output)
add_subdirectory(studies)
add_subdirectory(report)
add_subdirectory(serve)
add_subdirectory(cli)
