# tests/integrator
