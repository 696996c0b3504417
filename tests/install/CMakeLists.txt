# tests/install
