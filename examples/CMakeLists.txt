# dem2d, the reference 2D integrator, is added by the top level (the tests use it too).
add_subdirectory(contact_path)  # one contact driven along a displacement path
add_subdirectory(biaxial)       # the paper's biaxial test, end to end
