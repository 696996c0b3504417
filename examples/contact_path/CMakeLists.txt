# examples/contact_path
