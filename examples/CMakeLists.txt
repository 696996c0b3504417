add_subdirectory(dem2d)         # the reference 2D integrator (a header-only library of its own)
add_subdirectory(contact_path)  # one contact driven along a displacement path
add_subdirectory(biaxial)       # the paper's biaxial test, end to end
