# tests/biaxial
