# The I/O room: files written atomically, results staged beside their target and moved into
# place whole, processes identified across PID reuse. Nothing here knows the model;
# InputError (model/input_error.h) is a header of its own.
add_library(dynlift_io STATIC
  atomic_file.cc
  process_identity.cc
  staging_folder.cc)
target_include_directories(dynlift_io PUBLIC ${PROJECT_SOURCE_DIR})
