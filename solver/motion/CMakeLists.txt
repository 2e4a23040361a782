# The whole lift on the articulated model: prescribed motion, impact, pendulum, inverse dynamics.
add_library(dynlift_motion STATIC whole_motion.cc)
target_include_directories(dynlift_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_motion PUBLIC dynlift_impact dynlift_cvode dynlift_model)
