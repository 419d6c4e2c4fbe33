include(GoogleTest)

# Where tests find the repository's models/ and suites/.
set(CROSSDYN_SOURCE_DIR_DEFINE CROSSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Engine-specific tests, one folder per adapter, built with their adapter.
foreach(engine mujoco bullet ode)
  if(TARGET crossdyn-${engine} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/engines/${engine}/CMakeLists.txt)
    add_subdirectory(engines/${engine})
  endif()
endforeach()
