# examples/dem2d
