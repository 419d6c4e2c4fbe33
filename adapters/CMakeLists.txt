# One folder per engine; each is built only when its engine library is found,
# and the configure summary says which were left out and why.
add_subdirectory(analytic)
add_subdirectory(mujoco)
add_subdirectory(bullet)
add_subdirectory(ode)
add_subdirectory(dart)
add_subdirectory(simbody)
