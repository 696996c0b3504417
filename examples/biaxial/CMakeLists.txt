# examples/biaxial
