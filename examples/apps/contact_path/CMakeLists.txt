# contact_path: one contact driven along a prescribed displacement path (docs/contact_path.md).
add_executable(contact_path main.cpp)
target_link_libraries(contact_path PRIVATE formats microcontact::microcontact microcontact_strict)
