# dem2d, the reference 2D integrator, is added by the top level (the tests use it too).
add_subdirectory(apps/contact_path)  # one contact driven along a displacement path
add_subdirectory(apps/biaxial)       # the paper's biaxial test, end to end
