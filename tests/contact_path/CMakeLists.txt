# tests/contact_path
