# The tool version carries the git revision. It is regenerated at every build (cheaply: the file
# is rewritten only when the revision changes), so a binary never reports a stale revision.
set(ROSE_VERSION_CPP "${CMAKE_BINARY_DIR}/generated/rose_version.cpp")
add_custom_target(rose_version_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${ROSE_VERSION_CPP}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_LIST_DIR}/WriteVersion.cmake
  BYPRODUCTS ${ROSE_VERSION_CPP}
  COMMENT "Stamping the git revision")
